#include "tools/text_output.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "base/user_error.h"
#include "base/writable_folder.h"

namespace hashire::tools {

void writeTextAtomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code status;
  if (fs::exists(folder, status) && !fs::is_directory(folder, status))
    throw UserError(SourceLocation{path, 0, 0, {}}, fmt::format("'{}' is a file, not a folder", folder.string()));
  if (!fs::is_directory(folder, status)) throw UserError(SourceLocation{path, 0, 0, {}}, fmt::format("folder '{}' does not exist", folder.string()));
  if (const std::string why = whyFolderIsNotWritable(folder); !why.empty())
    throw UserError(SourceLocation{path, 0, 0, {}}, fmt::format("folder '{}' is not writable: {}", folder.string(), why));
  const fs::path temporary = folder / fmt::format(".{}.partial-{}", target.filename().string(), static_cast<long>(::getpid()));
  {
    errno = 0;
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      const int why = errno;
      std::error_code ec;
      fs::remove(temporary, ec);
      throw UserError(SourceLocation{path, 0, 0, {}}, why != 0 ? fmt::format("cannot write file: {}", std::strerror(why)) : "cannot write file");
    }
  }
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw UserError(SourceLocation{path, 0, 0, {}}, "cannot move the finished file into place: " + ec.message());
  }
}

}  // namespace hashire::tools
