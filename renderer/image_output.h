#pragma once
// Writes a Film through OpenImageIO, the format chosen by the file's extension (OIIO is called in
// libhashire_images.so, loaded on the first image: renderer/image_library.h):
// - .exr: linear scene radiance with every AOV (half floats by default, 32-bit with `floatExr`;
//   Z and id are always 32-bit, as half would quantise depth to centimetres at 10 m);
// - anything else OIIO writes (.png, .jpg, .tif, ...): 8-bit display RGB, tone-mapped as
//   display = sRGB_OETF(clamp(radiance · 2^exposure, 0, 1)), rounded to nearest.
// The file is written under a temporary name in the target folder and renamed when complete, so a
// failed or interrupted write never leaves a partial image under the real name.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/mat4x4.hpp>

#include "renderer/display_encoder.h"
#include "renderer/film.h"
#include "renderer/image_format.h"

namespace hashire::render {

// The EXR codecs by name, each with its number in OpenEXR's Imf::Compression (the file format's).
struct ExrCodec {
  const char* name;
  int openexr;
};
inline constexpr ExrCodec kExrCodecs[] = {{"none", 0},  {"rle", 1}, {"zip", 3},  {"zips", 2}, {"piz", 4},
                                          {"pxr24", 5}, {"b44", 6}, {"b44a", 7}, {"dwaa", 8}, {"dwab", 9}};
inline const ExrCodec* exrCodec(std::string_view name) {
  for (const ExrCodec& c : kExrCodecs)
    if (name == c.name) return &c;
  return nullptr;
}

struct OutputOptions {
  bool floatExr = false;
  float exposureEv = 0.0f;  // display formats only
  // OpenEXR's codec, as OIIO names it: none, rle, zip, zips, piz, pxr24, b44, b44a, dwaa, dwab; zip
  // and zips take a zlib level (zips:1), dwaa and dwab a quality (dwaa:45). The lossless codecs
  // give the same pixels back; pxr24 rounds 32-bit channels (Z, id) to 24 bits and b44/dwa are lossy.
  std::string exrCompression = "zips:1";
  // The EXR's channels: "all" (every AOV, the table in docs/renderer.md) or "rgba" (the beauty image
  // and its coverage alone: a third of the data, for a caller who wants no AOVs).
  std::string exrChannels = "all";
  bool exrAllChannels() const { return exrChannels != "rgba"; }
};

struct ImageMetadata {
  std::vector<std::pair<std::string, std::string>> strings;  // e.g. {"Software", "hashire 0.1.0"}
  std::vector<std::pair<std::string, int>> ints;
  std::vector<std::pair<std::string, float>> floats;
  glm::mat4 worldToCamera{1.0f};
};

// Throws UserError when an option is out of range (exposure must be finite, within ±20 stops) or the
// EXR codec is not one of the above.
void validate(const OutputOptions& options);

// Refuses, before any rendering, a path OIIO cannot write (unknown extension) or whose folder is
// missing or not writable (found out by creating a file in it). Throws UserError naming the path.
// writeImage repeats only the cheap part of this for every frame.
void checkOutputPath(const std::string& path);

// Whether writing `path` needs the image library (image_library.h): every format but EXR, which
// hashire writes through OpenEXR itself (exr_writer.h).
bool needsImageLibrary(const std::string& path);

void writeImage(const Film& film, const std::string& path, const OutputOptions& options, const ImageMetadata& metadata);

// For a process whose images are written by a background thread while others trace: OpenEXR then
// compresses on the writing thread itself instead of fanning out to a pool of its own, which on a
// machine whose cores the tracing already fills only adds threads to preempt it (and 10 % more CPU
// for the same file). Files are byte-identical either way. Process-wide (OpenEXR's thread count, and
// an OIIO attribute once the image library is loaded).
void encodeImagesOnTheWritingThread();

// The film's colour as a JPEG in memory (the live view's frames), with the display transfer of
// renderer/display_encoder.h.
std::vector<unsigned char> encodeJpeg(const Film& film, float exposureEv, int quality);

}  // namespace hashire::render
