#include "renderer/exr_writer.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <thread>
#include <vector>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>

#include "renderer/exr_pixels.h"

namespace hashire::render {

namespace {

std::atomic<bool> callingThreadOnly{false};

// Once per process: the pool OpenEXR compresses on (its default is none).
void startPool() {
  static const bool started = [] {
    if (!callingThreadOnly.load()) Imf::setGlobalThreadCount(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
    return true;
  }();
  (void)started;
}

// validate() (image_output.cpp) has accepted the codec: name[:level].
void setCompression(Imf::Header& header, const std::string& codec) {
  const auto colon = codec.find(':');
  const std::string name = codec.substr(0, colon);
  const std::string level = colon == std::string::npos ? "" : codec.substr(colon + 1);
  static_assert(Imf::NO_COMPRESSION == 0 && Imf::RLE_COMPRESSION == 1 && Imf::ZIPS_COMPRESSION == 2 && Imf::ZIP_COMPRESSION == 3 &&
                    Imf::PIZ_COMPRESSION == 4 && Imf::PXR24_COMPRESSION == 5 && Imf::B44_COMPRESSION == 6 && Imf::B44A_COMPRESSION == 7 &&
                    Imf::DWAA_COMPRESSION == 8 && Imf::DWAB_COMPRESSION == 9,
                "kExrCodecs (image_output.h) numbers the codecs as OpenEXR does");
  if (const ExrCodec* c = exrCodec(name)) header.compression() = static_cast<Imf::Compression>(c->openexr);
  if (!level.empty() && (name == "zip" || name == "zips")) header.zipCompressionLevel() = std::atoi(level.c_str());
  if (!level.empty() && (name == "dwaa" || name == "dwab")) header.dwaCompressionLevel() = std::strtof(level.c_str(), nullptr);
}

Imf::Header header(const Film& film, const OutputOptions& options, const ImageMetadata& metadata) {
  Imf::Header h(film.width(), film.height());
  setCompression(h, options.exrCompression);
  const int channels = options.exrAllChannels() ? Film::kChannels : Film::kA + 1;
  for (int c = 0; c < channels; ++c) {
    const bool full = options.floatExr || c == Film::kZ || c == Film::kId;
    h.channels().insert(Film::kChannelNames[static_cast<std::size_t>(c)], Imf::Channel(full ? Imf::FLOAT : Imf::HALF));
  }
  for (const auto& [key, value] : metadata.strings) h.insert(key, Imf::StringAttribute(value));
  for (const auto& [key, value] : metadata.ints) h.insert(key, Imf::IntAttribute(value));
  for (const auto& [key, value] : metadata.floats) h.insert(key, Imf::FloatAttribute(value));
  Imath::M44f worldToCamera;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) worldToCamera[i][j] = metadata.worldToCamera[i][j];  // glm's memory order, as OIIO wrote it
  h.insert("worldToCamera", Imf::M44fAttribute(worldToCamera));
  h.insert("capDate", Imf::StringAttribute(""));  // no wall-clock stamp: the same inputs give the same file
  return h;
}

}  // namespace

void exrCompressOnTheCallingThread() {
  callingThreadOnly = true;
  Imf::setGlobalThreadCount(0);
}

std::string writeExr(const Film& film, const std::string& file, const OutputOptions& options, const ImageMetadata& metadata) {
  try {
    startPool();
    Imf::OutputFile out(file.c_str(), header(film, options, metadata));
    const int width = film.width();
    const int channels = options.exrAllChannels() ? Film::kChannels : Film::kA + 1;
    // 32-bit: straight from the film's records. Half: packed a block of rows at a time into the
    // file's own layout (exr_pixels.h; OpenEXR does not convert floats to half when it writes).
    if (options.floatExr) {
      constexpr std::size_t kStride = Film::kChannels * sizeof(float);
      Imf::FrameBuffer frame;
      auto* base = reinterpret_cast<char*>(const_cast<float*>(film.data().data()));
      for (int c = 0; c < channels; ++c)
        frame.insert(Film::kChannelNames[static_cast<std::size_t>(c)], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), kStride, kStride * width));
      out.setFrameBuffer(frame);
      out.writePixels(film.height());
      return "";
    }
    constexpr int kRows = 16;
    std::vector<unsigned char> rows(kExrPixelBytes * static_cast<std::size_t>(width) * kRows);
    for (int y0 = 0; y0 < film.height(); y0 += kRows) {
      const int y1 = std::min(film.height(), y0 + kRows);
      packExrPixels(film.pixel(0, y0), static_cast<std::size_t>(width) * (y1 - y0), rows.data());
      Imf::FrameBuffer frame;
      const Imath::Box2i block({0, y0}, {width - 1, y1 - 1});
      std::size_t offset = 0;
      for (int c = 0; c < channels; ++c) {
        const bool full = c == Film::kZ || c == Film::kId;
        frame.insert(Film::kChannelNames[static_cast<std::size_t>(c)],
                     Imf::Slice::Make(full ? Imf::FLOAT : Imf::HALF, rows.data() + offset, block, kExrPixelBytes, kExrPixelBytes * width));
        offset += full ? 4 : 2;
      }
      out.setFrameBuffer(frame);
      out.writePixels(y1 - y0);
    }
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

}  // namespace hashire::render
