// Reading a frame back whole, for render::checkImage (renderer/image_check.cpp, which does the cheap
// checks before this).

#include <vector>

#include <OpenImageIO/imageio.h>

#include "renderer/oiio/oiio_images.h"

namespace hashire::render::oiio {

std::string readWhole(const std::string& path, const std::string& stringAttribute, std::string& attribute) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    OIIO::geterror();  // consume it, so that it does not surface in a later, unrelated error
    return "not a readable image";
  }
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> pixels(spec.image_pixels() * static_cast<std::size_t>(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data())) {
    in->geterror();
    return "truncated or corrupt";
  }
  attribute = spec.get_string_attribute(stringAttribute);
  return "";
}

}  // namespace hashire::render::oiio
