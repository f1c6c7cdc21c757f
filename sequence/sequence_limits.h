#pragma once
// Limits on a whole sequence, checked before any work, with estimates in the message: a script of an
// hour at 240 fps and 1080p with thousands of samples is almost surely a typo, and finding out after
// the first day of rendering is too late. Frame-level limits (resolution, samples, memory) are the
// renderer's (renderer/render_settings.h).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "renderer/render_settings.h"

namespace hashire::sequence {

// Only used to turn a sample count into hours in messages.
constexpr double kNominalSamplesPerSecond = render::RenderLimits::kNominalSamplesPerSecond;
// About 165 days of this machine: more than any farm queue should get from one command.
constexpr double kMaxSequenceSamples = 1.0e14;

struct SequenceEstimate {
  double samples = 0.0;    // camera samples over every frame
  double hours = 0.0;      // at kNominalSamplesPerSecond
  double diskBytes = 0.0;  // every output file, at typical compression
};

SequenceEstimate estimateSequence(const render::RenderSettings& settings, int frames, const std::vector<std::string>& patterns);

// Throws UserError (naming the frame count, the estimate and what to change) beyond the limit.
// Returns a warning ("" if none) when the estimate does not fit the free space of the first
// pattern's folder.
std::string checkSequenceLimits(const render::RenderSettings& settings, int frames, const std::vector<std::string>& patterns);

// The warning for `bytes` of frames in `folder` with `space` (std::filesystem::space of it), or "".
// A pseudo file system (/proc, /sys) reports no capacity at all: its free space means nothing.
std::string freeSpaceWarning(int frames, double bytes, const std::string& folder, const std::filesystem::space_info& space);

}  // namespace hashire::sequence
