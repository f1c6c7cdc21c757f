#pragma once
// The one way hashire writes a file (images, text, plots, BVH, movies): into a hidden temporary
// sibling, `.NAME.partial-PID.EXT` (the same extension, for writers that choose a format by it), then
// renamed over the target by commit(). A file that is never committed — an exception, an interrupted
// render — is removed when its AtomicFile goes, so nothing half-written is ever left under a real
// name. The target's folder is created when it does not exist (as Blender does for its outputs).

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "base/user_error.h"
#include "base/writable_folder.h"

namespace hashire {

// Makes sure files can be written in `folder`: creates it (and the folders above) when missing;
// refuses a file where a folder should be, or a folder that cannot be written. Throws UserError
// naming `named` (the path the user gave).
inline void ensureFolder(const std::filesystem::path& folder, const std::string& named) {
  namespace fs = std::filesystem;
  std::error_code status;
  for (fs::path up = folder; !up.empty(); up = up.parent_path()) {
    if (fs::exists(up, status) && !fs::is_directory(up, status))
      throw UserError(SourceLocation{named, 0, 0, {}},
                      up == fs::path(named) ? std::string("is a file, not a folder") : fmt::format("'{}' is a file, not a folder", up.string()));
    if (up == up.parent_path()) break;
  }
  if (!fs::is_directory(folder, status)) {
    fs::create_directories(folder, status);
    if (status)
      throw UserError(SourceLocation{named, 0, 0, {}}, fmt::format("cannot create output folder '{}': {}", folder.string(), status.message()));
  }
  if (const std::string why = whyFolderIsNotWritable(folder); !why.empty())
    throw UserError(SourceLocation{named, 0, 0, {}}, fmt::format("output folder '{}' is not writable: {}", folder.string(), why));
}

// Makes sure a file can be written at `path` (its folder as ensureFolder; a folder is not a file).
inline void ensureOutputFolder(const std::string& path) {
  const std::filesystem::path target(path);
  std::error_code status;
  if (!target.has_filename() || std::filesystem::is_directory(target, status))
    throw UserError(SourceLocation{path, 0, 0, {}}, "is a folder: give a file name");
  ensureFolder(target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path(), path);
}

class AtomicFile {
 public:
  // Makes a missing folder (checked as ensureOutputFolder does); nothing is written yet. An existing
  // folder is not probed again: AtomicFile runs once per frame, and the commands check their output
  // folders with ensureOutputFolder before the first frame.
  explicit AtomicFile(const std::string& target) : target_(target) {
    std::error_code status;
    const std::filesystem::path folder = target_.parent_path().empty() ? std::filesystem::path(".") : target_.parent_path();
    if (!std::filesystem::is_directory(folder, status)) ensureOutputFolder(target);
    temporary_ =
        target_.parent_path() / fmt::format(".{}.partial-{}{}", target_.stem().string(), static_cast<long>(::getpid()), target_.extension().string());
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    if (committed_) return;
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }

  const std::filesystem::path& target() const { return target_; }
  // Where to write the contents before commit().
  const std::filesystem::path& temporary() const { return temporary_; }

  // Moves the finished temporary over the target. Throws UserError naming the target.
  void commit() {
    std::error_code ec;
    std::filesystem::rename(temporary_, target_, ec);
    if (ec) throw UserError(SourceLocation{target_.string(), 0, 0, {}}, "cannot move the finished file into place: " + ec.message());
    committed_ = true;
  }

 private:
  std::filesystem::path target_, temporary_;
  bool committed_ = false;
};

// Writes `bytes` to `path` whole or not at all. Throws UserError naming the path.
inline void writeFileAtomically(const std::string& path, const std::string& bytes) {
  ensureOutputFolder(path);  // a whole file at once: its folder is checked each time
  AtomicFile file(path);
  {
    errno = 0;
    std::ofstream out(file.temporary(), std::ios::binary | std::ios::trunc);
    out << bytes;
    out.flush();
    if (!out) {
      const int why = errno;
      throw UserError(SourceLocation{path, 0, 0, {}}, why != 0 ? fmt::format("cannot write file: {}", std::strerror(why)) : "cannot write file");
    }
  }
  file.commit();
}

}  // namespace hashire
