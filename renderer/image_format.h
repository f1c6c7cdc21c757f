#pragma once
// Which kind of image a file name asks for, by its extension (case-insensitive).

#include <string>

namespace hashire::render {

bool isLinearFormat(const std::string& path);             // .exr: linear radiance with AOVs; the rest display RGB
std::string lowercaseExtension(const std::string& path);  // ".exr" for "a/B.EXR"

}  // namespace hashire::render
