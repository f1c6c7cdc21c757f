// Writing a film to a display format through OIIO, the format by the file's extension (renderer/image_output.h says what
// each format holds). render::writeImage does the checks, the temporary and the rename around this.

#include <algorithm>
#include <cmath>

#include <OpenImageIO/imageio.h>

#include "base/check.h"
#include "renderer/display_encoder.h"
#include "renderer/image_format.h"
#include "renderer/oiio/oiio_images.h"

namespace hashire::render::oiio {

namespace {

void addMetadata(OIIO::ImageSpec& spec, const ImageMetadata& metadata) {
  for (const auto& [k, v] : metadata.strings) spec.attribute(k, v);
  for (const auto& [k, v] : metadata.ints) spec.attribute(k, v);
  for (const auto& [k, v] : metadata.floats) spec.attribute(k, v);
}

// Writes the pixels in blocks of rows, each packed into one small buffer used again for the next.
bool writeRows(OIIO::ImageOutput& out, const Film& film, const OutputOptions& options) {
  constexpr int kRows = 16;
  std::vector<unsigned char> rows;
  const DisplayEncoder encode(std::exp2(options.exposureEv));
  for (int y0 = 0; y0 < film.height(); y0 += kRows) {
    const int y1 = std::min(film.height(), y0 + kRows);
    packDisplayRows(film, encode, y0, y1, rows);
    if (!out.write_scanlines(y0, y1, 0, OIIO::TypeDesc::UINT8, rows.data())) return false;
  }
  return true;
}

}  // namespace

void packDisplayRows(const Film& film, const DisplayEncoder& encode, int y0, int y1, std::vector<unsigned char>& out) {
  out.resize(static_cast<std::size_t>(film.width()) * static_cast<std::size_t>(y1 - y0) * 3);
  unsigned char* q = out.data();
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < film.width(); ++x, q += 3) {
      const float* p = film.pixel(x, y);
      for (int c = 0; c < 3; ++c) q[c] = encode(p[Film::kR + c]);
    }
}

bool canWrite(const std::string& path) { return OIIO::ImageOutput::create(path) != nullptr; }

void encodeOnTheWritingThread() { OIIO::attribute("exr_threads", -1); }

std::string write(const Film& film, const std::string& file, const OutputOptions& options, const ImageMetadata& metadata, bool& unknownFormat) {
  unknownFormat = false;
  auto out = OIIO::ImageOutput::create(file);
  if (!out) {
    OIIO::geterror();  // consumed: the caller's message says it
    unknownFormat = true;
    return "no writer";
  }

  // EXR is written by hashire through OpenEXR (renderer/exr_writer.h); here the display formats.
  HASHIRE_CHECK(!isLinearFormat(file), "{}: EXR is written by renderer/exr_writer.cpp, not the image library", file);
  OIIO::ImageSpec spec(film.width(), film.height(), 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  // zlib level 3 instead of 6: 14 % larger files in 40 % of the time (BENCHMARKS.md).
  spec.attribute("png:compressionLevel", 3);
  addMetadata(spec, metadata);
  // No wall-clock stamp: the same inputs must give bit-identical files (OIIO adds DateTime unless told).
  spec.attribute("DateTime", "");

  bool ok = out->open(file, spec) && writeRows(*out, film, options);
  ok = out->close() && ok;
  if (ok) return "";
  std::string why = out->geterror();
  return why.empty() ? std::string("unknown error") : why;
}

}  // namespace hashire::render::oiio
