#pragma once
// Whether an image file on disk is a finished frame: what `render --resume` relies on to skip work.
// A file counts as complete only when OIIO opens it and reads every pixel, so an empty placeholder, a
// truncated file or a foreign file under the frame's name is rendered again.

#include <string>

namespace hashire::render {

struct ImageCheck {
  bool exists = false;
  bool complete = false;  // opened and read to the last pixel
  std::string attribute;  // the value of the requested string attribute ("" when absent)
  std::string problem;    // why it is not complete, for messages
};

ImageCheck checkImage(const std::string& path, const std::string& stringAttribute);

}  // namespace hashire::render
