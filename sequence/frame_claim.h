#pragma once
// What `render` does with a frame whose file already exists, after Blender's output options:
// overwrite it (the default), keep it (Blender's Overwrite off: `--no-overwrite`), or keep it only if
// it is a complete image made with the same settings (`--resume`, for a render that was killed).
// With `--placeholders` a frame is claimed by creating its empty file before tracing, so that several
// uncoordinated processes with `--no-overwrite` sharing a folder never render the same frame twice.

#include <string>
#include <vector>

namespace hashire::sequence {

enum class ExistingFrames { kOverwrite, kKeep, kResume };

// True when the frame at `paths` (one file per output format) needs no rendering under `policy`;
// `resume` accepts only complete images carrying `settingsHash` (sets `stale` for complete images
// from other settings, which are rendered again).
bool frameIsDone(const std::vector<std::string>& paths, ExistingFrames policy, const std::string& settingsHash, bool& stale);

// The attribute `render` stamps on every frame, and `--resume` checks.
inline constexpr const char* kSettingsHashAttribute = "hashire:settings_hash";

// An empty placeholder file under the frame's name, created exclusively (O_EXCL) and removed again
// unless the real image replaced it: when the render fails or is interrupted, nothing is left behind.
class Placeholder {
 public:
  Placeholder() = default;
  // Creates `path` if it does not exist. False when it exists (another process claimed or rendered it).
  bool claim(const std::string& path);
  ~Placeholder();
  Placeholder(Placeholder&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }
  Placeholder& operator=(Placeholder&&) = delete;
  Placeholder(const Placeholder&) = delete;

 private:
  std::string path_;  // ours while it is empty
};

}  // namespace hashire::sequence
