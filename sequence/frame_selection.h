#pragma once
// Which frames of a sequence this process renders: `--frames A-B` narrows the range, `--chunk I/N`
// takes the I-th of N contiguous parts of it (farm tasks: Slurm's SLURM_ARRAY_TASK_ID is I). Every
// frame's pixels depend only on its number, so any split gives the frames of a single full render.

#include <string>

namespace hashire::sequence {

struct FrameRange {
  int first = 0, last = -1;  // inclusive; empty when last < first
  int count() const { return last >= first ? last - first + 1 : 0; }
};

struct Chunk {
  int index = 0, count = 1;  // 0 <= index < count
};

// "A-B" within [0, lastFrame] (empty text: all of it). Throws UserError naming --frames.
FrameRange parseFrameRange(const std::string& text, int lastFrame);
// "I/N" with 0 <= I < N <= kMaxChunks (empty text: the whole, 0/1). Throws UserError naming --chunk.
Chunk parseChunk(const std::string& text);
constexpr int kMaxChunks = 100000;

// Part `chunk` of `range`: frames [first + ⌊I·n/N⌋, first + ⌊(I+1)·n/N⌋ − 1], so parts differ in size
// by at most one frame and a chunk may be empty when N exceeds the frame count.
FrameRange chunkOf(const FrameRange& range, const Chunk& chunk);

}  // namespace hashire::sequence
