#pragma once
// Whether files can be created in a folder, found out by creating one. access(W_OK) is not enough:
// root passes it everywhere, also in /proc and on pseudo file systems where creating a file then
// fails after all the work is done (docs/bad-input.md).

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

namespace hashire {

// Empty when a file can be created (and removed) in `folder`, else why not ("Permission denied").
inline std::string whyFolderIsNotWritable(const std::filesystem::path& folder) {
  if (::access(folder.c_str(), W_OK) != 0) return std::strerror(errno);
  static std::atomic<long> probes{0};  // threads of one process (a writer and the frame loop) never share a name
  const std::filesystem::path probe = folder / (".hashire-probe-" + std::to_string(static_cast<long>(::getpid())) + "-" + std::to_string(probes++));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) return std::strerror(errno);
  ::close(fd);
  ::unlink(probe.c_str());
  return "";
}

}  // namespace hashire
