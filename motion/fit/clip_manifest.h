#pragma once
// The list of captures `hashire fit` reads: MOCAP_DIR/clips.json names each BVH file and whether it
// is a run or a jump, with the capture's units and the frames to skip (motion/mocap/cmu/clips.json).

#include <string>
#include <vector>

namespace hashire::motion {

enum class ClipKind { kRun, kJump };

struct ClipEntry {
  std::string file;  // relative to the manifest's folder
  ClipKind kind = ClipKind::kRun;
};

struct ClipManifest {
  std::string folder;
  double metresPerUnit = 1.0;
  int skipFrames = 0;
  std::vector<ClipEntry> clips;
};

// Throws UserError naming clips.json and the field on anything missing or malformed.
ClipManifest loadManifest(const std::string& folder);

}  // namespace hashire::motion
