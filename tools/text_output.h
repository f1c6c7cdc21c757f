#pragma once
// Writes a text file whole or not at all: to a temporary sibling, then renamed (like images).

#include <string>

namespace hashire::tools {

// Throws UserError naming the path when the folder is missing or the write fails.
void writeTextAtomically(const std::string& path, const std::string& text);

}  // namespace hashire::tools
