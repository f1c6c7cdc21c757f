#include "renderer/image_format.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace hashire::render {

std::string lowercaseExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool isLinearFormat(const std::string& path) { return lowercaseExtension(path) == ".exr"; }

}  // namespace hashire::render
