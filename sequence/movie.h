#pragma once
// `render --movie out.mp4`: the sequence's PNG frames encoded by ffmpeg (H.264, yuv420p, CRF 18, the
// script's fps) when ffmpeg is installed. Everything is checked before the first frame is traced;
// the movie is encoded to a temporary name and renamed when ffmpeg succeeds.

#include <string>
#include <vector>

#include "sequence/frame_selection.h"

namespace hashire::sequence {

// The ffmpeg executable on PATH. Throws UserError (naming --movie) when there is none.
std::string findFfmpeg();
// The display-format pattern among the outputs (ffmpeg reads PNG, not our EXR AOVs). Throws
// UserError when every output is EXR.
std::string displayPattern(const std::vector<std::string>& patterns);
// Throws UserError unless the path ends in a movie extension (.mp4, .mov, .mkv) in a writable folder.
void checkMoviePath(const std::string& path);
// Runs ffmpeg over frames [range.first, range.last] of `pattern`. Throws UserError with ffmpeg's
// last message when it fails; nothing is left under `output` then.
void encodeMovie(const std::string& ffmpeg, const std::string& pattern, const FrameRange& range, double fps, const std::string& output);

}  // namespace hashire::sequence
