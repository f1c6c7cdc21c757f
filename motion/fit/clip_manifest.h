#pragma once
// The list of captures `hashire fit` reads: MOCAP_DIR/clips.json names each BVH file, what it shows
// and who, with the capture's units and the frames to skip (motion/mocap/cmu/clips.json):
// - kind "run": steady running; "jump": a standing jump; "start": from standing into a run (its
//   steady end also fits the running model); "running_jump": a jump out of a run;
// - subject: who was captured (held-out errors leave one subject out); defaults to the file name up
//   to its first '_' (CMU's subject number);
// - frame_time: seconds per frame when the file's own is wrong (CMU 75_03 says 120 fps, was 60).

#include <string>
#include <vector>

namespace hashire::motion {

enum class ClipKind { kRun, kJump, kStart, kRunningJump };

struct ClipEntry {
  std::string file;  // relative to the manifest's folder
  ClipKind kind = ClipKind::kRun;
  std::string subject;
  double frameTime = 0.0;  // > 0 overrides the file's
};

struct ClipManifest {
  std::string folder;
  double metresPerUnit = 1.0;
  int skipFrames = 0;
  std::vector<ClipEntry> clips;
};

// Throws UserError naming clips.json and the field on anything missing or malformed.
ClipManifest loadManifest(const std::string& folder);

// The entry for `file` (a name in the folder), or nullptr.
const ClipEntry* findClip(const ClipManifest& manifest, const std::string& file);

}  // namespace hashire::motion
