// The live view's frames: a film's colour as a JPEG in memory.

#include <cmath>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "renderer/oiio/oiio_images.h"

namespace hashire::render::oiio {

std::string encodeJpeg(const Film& film, float exposureEv, int quality, std::vector<unsigned char>& bytes) {
  bytes.clear();
  OIIO::Filesystem::IOVecOutput memory(bytes);
  auto out = OIIO::ImageOutput::create("frame.jpg", &memory);
  if (!out) return fmt::format("OIIO has no JPEG writer: {}", OIIO::geterror());
  OIIO::ImageSpec spec(film.width(), film.height(), 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  spec.attribute("Compression", fmt::format("jpeg:{}", quality));
  std::vector<unsigned char> pixels;
  packDisplayRows(film, DisplayEncoder(std::exp2(exposureEv)), 0, film.height(), pixels);
  const bool ok = out->open("frame.jpg", spec) && out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) && out->close();
  if (!ok) return fmt::format("cannot encode a JPEG in memory: {}", out->geterror());
  return "";
}

}  // namespace hashire::render::oiio
