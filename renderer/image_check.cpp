#include "renderer/image_check.h"

#include <filesystem>
#include <vector>

#include <OpenImageIO/imageio.h>

namespace hashire::render {

ImageCheck checkImage(const std::string& path, const std::string& stringAttribute) {
  ImageCheck check;
  std::error_code ec;
  check.exists = std::filesystem::exists(path, ec);
  if (!check.exists) return check;
  if (std::filesystem::file_size(path, ec) == 0 || ec) {
    check.problem = "empty (a placeholder)";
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
