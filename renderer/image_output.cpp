#include "renderer/image_output.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <string_view>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/check.h"
#include "base/user_error.h"
#include "renderer/exr_writer.h"
#include "renderer/image_format.h"
#include "renderer/image_library.h"

namespace hashire::render {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& message) { throw UserError(SourceLocation{path, 0, 0, {}}, message); }

}  // namespace

void validate(const OutputOptions& options) {
  if (!(std::abs(options.exposureEv) <= 20.0f))  // NaN fails too
    throw UserError(SourceLocation{{}, 0, 0, "exposure"}, fmt::format("must be a finite number of stops in [-20, 20] (got {})", options.exposureEv));
  if (options.exrChannels != "all" && options.exrChannels != "rgba")
    throw UserError(SourceLocation{{}, 0, 0, "exr-channels"}, fmt::format("must be all or rgba (got '{}')", options.exrChannels));
  const std::string& codec = options.exrCompression;
  const auto colon = codec.find(':');
  const std::string name = codec.substr(0, colon), level = colon == std::string::npos ? "" : codec.substr(colon + 1);
  const SourceLocation where{{}, 0, 0, "exr-compression"};
  if (!exrCodec(name)) {
    std::string names;
    for (const ExrCodec& c : kExrCodecs) names += (names.empty() ? "" : ", ") + std::string(c.name);
    throw UserError(where, fmt::format("unknown EXR codec '{}' ({})", name, names));
  }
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
  // EXR needs no library (exr_writer.h). The display formats hashire documents are in every OIIO
  // build Debian ships: for them the library's file must exist, but it need not be loaded yet (the
  // command preloads it beside the render, image_library.h). Any other extension is asked of the
  // library now, so that an unknown one fails before the render.
  if (needsImageLibrary(path)) {
    requireImageLibraryFile();
    const std::string extension = lowercaseExtension(path);
    static constexpr std::string_view kDocumented[] = {".png", ".jpg", ".jpeg", ".tif", ".tiff"};
    if (std::find(std::begin(kDocumented), std::end(kDocumented), extension) == std::end(kDocumented) && !imageLibrary().canWrite(path))
      fail(path, unknownFormat(fs::path(path)));
  }
  ensureOutputFolder(path);
}

bool needsImageLibrary(const std::string& path) { return !isLinearFormat(path); }

namespace {
std::atomic<bool> encodeOnTheWritingThread{false};
}  // namespace

void encodeImagesOnTheWritingThread() {
  encodeOnTheWritingThread = true;
  exrCompressOnTheCallingThread();
}

void writeImage(const Film& film, const std::string& path, const OutputOptions& options, const ImageMetadata& metadata) {
  checkTarget(path);
  const fs::path target(path);
  const bool exr = !needsImageLibrary(path);
  // Before the temporary: a missing library leaves no file.
  const ImageLibrary* images = exr ? nullptr : &imageLibrary();
  if (images && encodeOnTheWritingThread) images->encodeOnTheWritingThread();
  AtomicFile file(path);  // the temporary keeps the extension, which picks the format
  const fs::path& temporary = file.temporary();
  bool unknown = false;
  std::string why = exr ? writeExr(film, temporary.string(), options, metadata) : images->write(film, temporary.string(), options, metadata, unknown);
  if (unknown) fail(path, unknownFormat(target));
  if (!why.empty()) {
    // OIIO names the file it was writing, our temporary: name the frame instead, which the user knows
    // and which does not change with the process id.
    for (auto at = why.find(temporary.string()); at != std::string::npos; at = why.find(temporary.string(), at + path.size()))
      why.replace(at, temporary.string().size(), path);
    fail(path, "cannot write image: " + why);
  }
  file.commit();
}

std::vector<unsigned char> encodeJpeg(const Film& film, float exposureEv, int quality) {
  std::vector<unsigned char> bytes;
  const std::string why = imageLibrary().encodeJpeg(film, exposureEv, quality, bytes);
  HASHIRE_CHECK(why.empty(), "{}", why);
  return bytes;
}

}  // namespace hashire::render
