#include "sequence/frame_claim.h"

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>

#include "renderer/image_check.h"

namespace hashire::sequence {

bool frameIsDone(const std::vector<std::string>& paths, ExistingFrames policy, const std::string& settingsHash, bool& stale) {
  stale = false;
  switch (policy) {
    case ExistingFrames::kOverwrite: return false;
    case ExistingFrames::kKeep: return std::filesystem::exists(paths.front());
    case ExistingFrames::kResume:
      for (const auto& path : paths) {
        const render::ImageCheck check = render::checkImage(path, kSettingsHashAttribute);
        if (!check.complete) return false;
        if (check.attribute != settingsHash) {
          stale = true;
          return false;
        }
      }
      return true;
  }
  return false;
}

bool Placeholder::claim(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  ::close(fd);
  path_ = path;
  return true;
}

Placeholder::~Placeholder() {
  if (path_.empty()) return;
  // Still empty: the image never replaced it (the rename of a finished image swaps the inode).
  std::error_code ec;
  if (std::filesystem::file_size(path_, ec) == 0 && !ec) std::filesystem::remove(path_, ec);
}

}  // namespace hashire::sequence
