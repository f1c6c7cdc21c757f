#include "renderer/image_check.h"

#include <array>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include <OpenImageIO/imageio.h>

namespace hashire::render {

namespace {

// Walks a PNG's chunks to IEND without decoding. A truncated PNG handed to OIIO makes libpng print
// "libpng error: ..." straight to stderr (not through OIIO's error), a stray line in hashire's
// one-line output; most truncations are caught here first, quietly.
bool pngChunksReachTheEnd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  constexpr std::array<unsigned char, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::array<unsigned char, 8> bytes{};
  if (!in.read(reinterpret_cast<char*>(bytes.data()), bytes.size()) || bytes != kSignature) return false;
  const auto size = static_cast<std::uint64_t>(std::filesystem::file_size(path));
  std::uint64_t at = bytes.size();
  while (in.read(reinterpret_cast<char*>(bytes.data()), bytes.size())) {  // length (big-endian) and type
    const std::uint64_t length = (std::uint64_t{bytes[0]} << 24) | (bytes[1] << 16) | (bytes[2] << 8) | bytes[3];
    at += 8 + length + 4;  // the chunk's header, data and CRC
    if (at > size) return false;
    if (bytes[4] == 'I' && bytes[5] == 'E' && bytes[6] == 'N' && bytes[7] == 'D') return true;
    in.seekg(static_cast<std::streamoff>(at));
  }
  return false;
}

bool isPng(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png";
}

}  // namespace

ImageCheck checkImage(const std::string& path, const std::string& stringAttribute) {
  ImageCheck check;
  std::error_code ec;
  check.exists = std::filesystem::exists(path, ec);
  if (!check.exists) return check;
  if (std::filesystem::file_size(path, ec) == 0 || ec) {
    check.problem = "empty (a placeholder)";
    return check;
  }
  if (isPng(path) && !pngChunksReachTheEnd(path)) {
    check.problem = "truncated or corrupt";
    return check;
  }
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    OIIO::geterror();  // consume it, so that it does not surface in a later, unrelated error
    check.problem = "not a readable image";
    return check;
  }
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> pixels(spec.image_pixels() * static_cast<std::size_t>(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data())) {
    in->geterror();
    check.problem = "truncated or corrupt";
    return check;
  }
  check.attribute = spec.get_string_attribute(stringAttribute);
  check.complete = true;
  return check;
}

}  // namespace hashire::render
