#include "tools/text_output.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "base/user_error.h"

namespace hashire::tools {

void writeTextAtomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(folder)) throw UserError(SourceLocation{path, 0, 0, {}}, fmt::format("folder '{}' does not exist", folder.string()));
  const fs::path temporary = folder / fmt::format(".{}.partial-{}", target.filename().string(), static_cast<long>(::getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(temporary, ec);
      throw UserError(SourceLocation{path, 0, 0, {}}, "cannot write file");
    }
  }
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw UserError(SourceLocation{path, 0, 0, {}}, "cannot move the finished file into place: " + ec.message());
  }
}

}  // namespace hashire::tools
