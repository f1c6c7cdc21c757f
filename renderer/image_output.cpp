#include "renderer/image_output.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <memory>
#include <optional>
#include <stdexcept>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/check.h"
#include "base/user_error.h"
#include "renderer/exr_pixels.h"

namespace hashire::render {

namespace fs = std::filesystem;

namespace {

std::string extensionOf(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

[[noreturn]] void fail(const std::string& path, const std::string& message) { throw UserError(SourceLocation{path, 0, 0, {}}, message); }

void addMetadata(OIIO::ImageSpec& spec, const ImageMetadata& metadata) {
  for (const auto& [k, v] : metadata.strings) spec.attribute(k, v);
  for (const auto& [k, v] : metadata.ints) spec.attribute(k, v);
  for (const auto& [k, v] : metadata.floats) spec.attribute(k, v);
}

OIIO::ImageSpec linearSpec(const Film& film, const OutputOptions& options) {
  const OIIO::TypeDesc colour = options.floatExr ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF;
  OIIO::ImageSpec spec(film.width(), film.height(), Film::kChannels, colour);
  spec.channelnames.assign(Film::kChannelNames.begin(), Film::kChannelNames.end());
  spec.channelformats.assign(Film::kChannels, colour);
  spec.channelformats[Film::kZ] = OIIO::TypeDesc::FLOAT;
  spec.channelformats[Film::kId] = OIIO::TypeDesc::FLOAT;
  spec.alpha_channel = Film::kA;
  spec.z_channel = Film::kZ;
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

// Rows [y0, y1) as 8-bit display RGB.
void packDisplayRows(const Film& film, const DisplayEncoder& encode, int y0, int y1, std::vector<unsigned char>& out) {
  out.resize(static_cast<std::size_t>(film.width()) * static_cast<std::size_t>(y1 - y0) * 3);
  unsigned char* q = out.data();
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < film.width(); ++x, q += 3) {
      const float* p = film.pixel(x, y);
      for (int c = 0; c < 3; ++c) q[c] = encode(p[Film::kR + c]);
    }
}

// Writes the pixels in blocks of rows, each packed into one small buffer used again for the next:
// a whole frame packed at once is 25 MB of new pages at 1280x720, and faulting them in cost more
// than packing them. 16 rows is OpenEXR's largest zip block, so each call completes blocks.
bool writeRows(OIIO::ImageOutput& out, const Film& film, const OIIO::ImageSpec& spec, bool linear, const OutputOptions& options) {
  HASHIRE_CHECK(!linear || options.floatExr || spec.pixel_bytes(true) == kExrPixelBytes,
                "the EXR channel formats do not match renderer/exr_pixels.h");
  constexpr int kRows = 16;
  std::vector<unsigned char> rows;
  std::optional<DisplayEncoder> encode;  // its table costs about 8000 powf: for display formats only
  if (!linear) encode.emplace(std::exp2(options.exposureEv));
  for (int y0 = 0; y0 < film.height(); y0 += kRows) {
    const int y1 = std::min(film.height(), y0 + kRows);
    bool ok = false;
    if (linear && options.floatExr) {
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

unsigned char encodeDisplay(float linear, float exposureScale) {
  const float v = std::clamp(linear * exposureScale, 0.0f, 1.0f);  // NaN-free inputs by construction
  const float encoded = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
  return static_cast<unsigned char>(std::lround(encoded * 255.0f));
}

DisplayEncoder::DisplayEncoder(float exposureScale) {
  // encodeDisplay never decreases with its input, so each step is where it first exceeds k. Floats
  // >= 0 are ordered as their bit patterns, which the bisection runs on; the largest finite float
  // already codes 255 (clamped to 1).
  for (unsigned k = 0; k < steps_.size(); ++k) {
    std::uint32_t lo = 0, hi = 0x7f7fffffu;  // encodeDisplay(lo) <= k < encodeDisplay(hi)
    auto at = [](std::uint32_t bits) {
      float v;
      std::memcpy(&v, &bits, sizeof v);
      return v;
    };
    while (hi - lo > 1) {
      const std::uint32_t mid = lo + (hi - lo) / 2;
      (encodeDisplay(at(mid), exposureScale) > k ? hi : lo) = mid;
    }
    steps_[k] = at(hi);
  }
}

bool isLinearFormat(const std::string& path) { return extensionOf(path) == ".exr"; }

void validate(const OutputOptions& options) {
  if (!(std::abs(options.exposureEv) <= 20.0f))  // NaN fails too
    throw UserError(SourceLocation{{}, 0, 0, "exposure"}, fmt::format("must be a finite number of stops in [-20, 20] (got {})", options.exposureEv));
  const std::string& codec = options.exrCompression;
  const auto colon = codec.find(':');
  const std::string name = codec.substr(0, colon), level = colon == std::string::npos ? "" : codec.substr(colon + 1);
  const SourceLocation where{{}, 0, 0, "exr-compression"};
  static const char* const kCodecs[] = {"none", "rle", "zip", "zips", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"};
  if (std::find(std::begin(kCodecs), std::end(kCodecs), name) == std::end(kCodecs))
    throw UserError(where, fmt::format("unknown EXR codec '{}' (none, rle, zip, zips, piz, pxr24, b44, b44a, dwaa, dwab)", name));
  if (colon == std::string::npos) return;
  // OIIO reads the level with atoi/atof and would take "zip:x" as level 0 without a word.
  char* end = nullptr;
  const double value = level.empty() ? 0.0 : std::strtod(level.c_str(), &end);
  if (name == "zip" || name == "zips") {
    if (level.size() != 1 || level[0] < '1' || level[0] > '9')
      throw UserError(where, fmt::format("the zlib level of '{}' must be a whole number from 1 to 9 (got '{}')", name, level));
  } else if (name == "dwaa" || name == "dwab") {
    if (level.empty() || *end != '\0' || !(value > 0.0 && value <= 1000.0))
      throw UserError(where, fmt::format("the quality of '{}' must be a number in (0, 1000] (got '{}')", name, level));
  } else {
    throw UserError(where, fmt::format("the EXR codec '{}' takes no level (got '{}')", name, codec));
  }
}

namespace {

// What writeImage checks of every frame: cheap, no file made. A missing folder is created (as
// Blender does); the format is checked once, up front, by checkOutputPath; a folder that turns
// unwritable later fails the write itself, naming the frame.
void checkTarget(const std::string& path) {
  const fs::path target(path);
  std::error_code ec;
  if (fs::is_directory(target, ec)) fail(path, "output path is a folder");
  if (target.filename().empty() || target.extension().empty())
    fail(path, "output needs a file name with an image extension (.exr, .png, .jpg, .tif)");
}

std::string unknownFormat(const fs::path& target) { return fmt::format("no image format writes '{}' files", target.extension().string()); }

}  // namespace

void checkOutputPath(const std::string& path) {
  checkTarget(path);
  if (!OIIO::ImageOutput::create(path)) fail(path, unknownFormat(fs::path(path)));
  ensureOutputFolder(path);
}

void encodeImagesOnTheWritingThread() { OIIO::attribute("exr_threads", -1); }

void writeImage(const Film& film, const std::string& path, const OutputOptions& options, const ImageMetadata& metadata) {
  checkTarget(path);
  const fs::path target(path);
  AtomicFile file(path);  // the temporary keeps the extension: OIIO picks the same format
  const fs::path& temporary = file.temporary();
  auto out = OIIO::ImageOutput::create(temporary.string());
  if (!out) {
    OIIO::geterror();  // consumed: our message says it
    fail(path, unknownFormat(target));
  }

  const bool linear = isLinearFormat(path);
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

  bool ok = out->open(temporary.string(), spec) && writeRows(*out, film, spec, linear, options);
  ok = out->close() && ok;
  if (!ok) {
    std::string why = out->geterror();
    // OIIO names the file it was writing, our temporary: name the frame instead, which the user knows
    // and which does not change with the process id.
    for (auto at = why.find(temporary.string()); at != std::string::npos; at = why.find(temporary.string(), at + path.size()))
      why.replace(at, temporary.string().size(), path);
    fail(path, "cannot write image: " + (why.empty() ? std::string("unknown error") : why));
  }
  file.commit();
}

std::vector<unsigned char> encodeJpeg(const Film& film, float exposureEv, int quality) {
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput memory(bytes);
  auto out = OIIO::ImageOutput::create("frame.jpg", &memory);
  HASHIRE_CHECK(out != nullptr, "OIIO has no JPEG writer: {}", OIIO::geterror());
  OIIO::ImageSpec spec(film.width(), film.height(), 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  spec.attribute("Compression", fmt::format("jpeg:{}", quality));
  std::vector<unsigned char> pixels;
  packDisplayRows(film, DisplayEncoder(std::exp2(exposureEv)), 0, film.height(), pixels);
  const bool ok = out->open("frame.jpg", spec) && out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) && out->close();
  HASHIRE_CHECK(ok, "cannot encode a JPEG in memory: {}", out->geterror());
  return bytes;
}

}  // namespace hashire::render
