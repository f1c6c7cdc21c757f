// Any bytes as each JSON file hashire reads (a scene, a running or jumping model): a value or a
// UserError. base/json_document.cpp's own scanner (positions, keys given twice, nesting) walks every
// document nlohmann accepts, so it is fuzzed through all of them.
#include <cstddef>
#include <cstdint>
#include <string>

#include "base/json_document.h"
#include "base/user_error.h"
#include "geometry/scene_json.h"
#include "motion/models/model_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const hashire::JsonDocument doc(text, "fuzz.json");
    (void)doc.locate("a.b[3].c");
  } catch (const hashire::UserError&) {
    return 0;  // not JSON: the readers below would refuse it the same way
  }
  try {
    (void)hashire::sceneFromJson(text, "fuzz.json");
  } catch (const hashire::UserError&) {
  }
  try {
    (void)hashire::motion::runningModelFromJson(text, "fuzz.json");
  } catch (const hashire::UserError&) {
  }
  try {
    (void)hashire::motion::jumpingModelFromJson(text, "fuzz.json");
  } catch (const hashire::UserError&) {
  }
  return 0;
}
