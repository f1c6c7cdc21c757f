#pragma once
// Reads a whole user-named file, or throws UserError naming it.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "base/user_error.h"

namespace hashire {

inline std::string readTextFile(const std::string& path) {
  std::error_code ec;
  // An ifstream opens a folder without complaint and reads nothing from it.
  if (std::filesystem::is_directory(path, ec)) throw UserError(SourceLocation{path, 0, 0, {}}, "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(SourceLocation{path, 0, 0, {}}, "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw UserError(SourceLocation{path, 0, 0, {}}, "cannot read file");
  return text.str();
}

}  // namespace hashire
