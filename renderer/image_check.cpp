#include "renderer/image_check.h"

#include <array>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include <zlib.h>

#include "renderer/image_library.h"

namespace hashire::render {

namespace {

// Walks a PNG's chunks to IEND, checking each chunk's CRC, without decoding. A truncated or
// corrupt PNG handed to OIIO makes libpng print "libpng error: ..." straight to stderr (not through
// OIIO's error), a stray line in hashire's one-line output; such files are caught here, quietly.
bool pngChunksAreWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  constexpr std::array<unsigned char, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::array<unsigned char, 8> header{};
  if (!in.read(reinterpret_cast<char*>(header.data()), header.size()) || header != kSignature) return false;
  const auto size = static_cast<std::uint64_t>(std::filesystem::file_size(path));
  std::uint64_t at = header.size();
  std::vector<unsigned char> data;
  while (in.read(reinterpret_cast<char*>(header.data()), header.size())) {  // length (big-endian) and type
    const std::uint64_t length = (std::uint64_t{header[0]} << 24) | (header[1] << 16) | (header[2] << 8) | header[3];
    at += 8 + length + 4;  // the chunk's header, data and CRC
    if (at > size) return false;
    data.resize(length + 4);
    if (!in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size()))) return false;
    uLong crc = crc32(0L, header.data() + 4, 4);  // the CRC covers the type and the data
    crc = crc32(crc, data.data(), static_cast<uInt>(length));
    const unsigned char* stored = data.data() + length;
    if (crc != ((uLong{stored[0]} << 24) | (uLong{stored[1]} << 16) | (uLong{stored[2]} << 8) | stored[3])) return false;
    if (header[4] == 'I' && header[5] == 'E' && header[6] == 'N' && header[7] == 'D') return true;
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
  if (isPng(path) && !pngChunksAreWhole(path)) {
    check.problem = "truncated or corrupt";
    return check;
  }
  // Decoding every pixel is OIIO's: in the image library, loaded by the first check.
  check.problem = imageLibrary().readWhole(path, stringAttribute, check.attribute);
  if (!check.problem.empty()) return check;
  check.complete = true;
  return check;
}

}  // namespace hashire::render
