#pragma once
// Film-style frame file names: out/run.####.exr (one # per digit) or out/run.%04d.exr.

#include <string>

namespace hashire::sequence {

// Throws UserError when the pattern has no frame number field (or more than one).
void checkFramePattern(const std::string& pattern);
std::string expandFramePattern(const std::string& pattern, int frame);
// A file beside the sequence: the pattern without its frame field (and the separator before it), its
// extension replaced: out/run.####.exr + ".settings.json" → out/run.settings.json.
std::string sequenceSidecar(const std::string& pattern, const std::string& suffix);

}  // namespace hashire::sequence
