// Writing a film through OIIO, the format by the file's extension (renderer/image_output.h says what
// each format holds). render::writeImage does the checks, the temporary and the rename around this.

#include <algorithm>
#include <cmath>
#include <optional>

#include <OpenImageIO/imageio.h>

#include "base/check.h"
#include "renderer/exr_pixels.h"
#include "renderer/oiio/oiio_images.h"

namespace hashire::render::oiio {

namespace {

void addMetadata(OIIO::ImageSpec& spec, const ImageMetadata& metadata) {
  for (const auto& [k, v] : metadata.strings) spec.attribute(k, v);
  for (const auto& [k, v] : metadata.ints) spec.attribute(k, v);
  for (const auto& [k, v] : metadata.floats) spec.attribute(k, v);
}

// Every channel of the film, or its first four (R, G, B, A: `exr_channels = rgba`).
OIIO::ImageSpec linearSpec(const Film& film, const OutputOptions& options) {
  const OIIO::TypeDesc colour = options.floatExr ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF;
  const int channels = options.exrAllChannels() ? Film::kChannels : Film::kA + 1;
  OIIO::ImageSpec spec(film.width(), film.height(), channels, colour);
  spec.channelnames.assign(Film::kChannelNames.begin(), Film::kChannelNames.begin() + channels);
  spec.channelformats.assign(static_cast<std::size_t>(channels), colour);
  spec.alpha_channel = Film::kA;
  if (options.exrAllChannels()) {
    spec.channelformats[Film::kZ] = OIIO::TypeDesc::FLOAT;
    spec.channelformats[Film::kId] = OIIO::TypeDesc::FLOAT;
    spec.z_channel = Film::kZ;
  }
  spec.attribute("oiio:ColorSpace", "Linear");
  spec.attribute("compression", options.exrCompression);
  return spec;
}

// Rows [y0, y1) of the film in the file's own per-channel layout (renderer/exr_pixels.h).
void packLinearRows(const Film& film, int y0, int y1, std::vector<unsigned char>& out) {
  const std::size_t pixels = static_cast<std::size_t>(film.width()) * static_cast<std::size_t>(y1 - y0);
  out.resize(kExrPixelBytes * pixels);
  packExrPixels(film.pixel(0, y0), pixels, out.data());
}

// Writes the pixels in blocks of rows, each packed into one small buffer used again for the next:
// a whole frame packed at once is 25 MB of new pages at 1280x720, and faulting them in cost more
// than packing them. 16 rows is OpenEXR's largest zip block, so each call completes blocks.
bool writeRows(OIIO::ImageOutput& out, const Film& film, const OIIO::ImageSpec& spec, bool linear, const OutputOptions& options) {
  HASHIRE_CHECK(!linear || options.floatExr || !options.exrAllChannels() || spec.pixel_bytes(true) == kExrPixelBytes,
                "the EXR channel formats do not match renderer/exr_pixels.h");
  constexpr OIIO::stride_t kFilmPixel = Film::kChannels * sizeof(float);
  constexpr int kRows = 16;
  std::vector<unsigned char> rows;
  std::optional<DisplayEncoder> encode;  // its table costs about 8000 powf: for display formats only
  if (!linear) encode.emplace(std::exp2(options.exposureEv));
  for (int y0 = 0; y0 < film.height(); y0 += kRows) {
    const int y1 = std::min(film.height(), y0 + kRows);
    bool ok = false;
    if (linear && !options.exrAllChannels()) {
      // The first four floats of each film record; OIIO converts them to half when asked.
      ok = out.write_scanlines(y0, y1, 0, OIIO::TypeDesc::FLOAT, film.pixel(0, y0), kFilmPixel, kFilmPixel * film.width());
    } else if (linear && options.floatExr) {
      ok = out.write_scanlines(y0, y1, 0, OIIO::TypeDesc::FLOAT, film.pixel(0, y0));
    } else if (linear) {
      packLinearRows(film, y0, y1, rows);
      ok = out.write_scanlines(y0, y1, 0, OIIO::TypeDesc::UNKNOWN, rows.data());  // UNKNOWN: already in the file's formats
    } else {
      packDisplayRows(film, *encode, y0, y1, rows);
      ok = out.write_scanlines(y0, y1, 0, OIIO::TypeDesc::UINT8, rows.data());
    }
    if (!ok) return false;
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

  const bool linear = isLinearFormat(file);
  OIIO::ImageSpec spec = linear ? linearSpec(film, options) : OIIO::ImageSpec(film.width(), film.height(), 3, OIIO::TypeDesc::UINT8);
  if (!linear) {
    spec.attribute("oiio:ColorSpace", "sRGB");
    // zlib level 3 instead of 6: 14 % larger files in 40 % of the time (BENCHMARKS.md).
    spec.attribute("png:compressionLevel", 3);
  }
  addMetadata(spec, metadata);
  if (linear) spec.attribute("worldToCamera", OIIO::TypeMatrix44, &metadata.worldToCamera);
  // No wall-clock stamp: the same inputs must give bit-identical files (OIIO adds DateTime unless told).
  spec.attribute("DateTime", "");

  bool ok = out->open(file, spec) && writeRows(*out, film, spec, linear, options);
  ok = out->close() && ok;
  if (ok) return "";
  std::string why = out->geterror();
  return why.empty() ? std::string("unknown error") : why;
}

}  // namespace hashire::render::oiio
