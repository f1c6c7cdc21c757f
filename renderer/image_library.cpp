#include "renderer/image_library.h"

#include <dlfcn.h>

#include <filesystem>
#include <future>
#include <mutex>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

namespace hashire::render {

namespace fs = std::filesystem;

namespace {

// Where the library may be: beside the executable (build/tools/, as for hashire itself), then where
// the build made it (HASHIRE_IMAGE_LIBRARY_BUILD_PATH, set by renderer/CMakeLists.txt) for the test
// binaries elsewhere in the build tree.
std::vector<fs::path> candidates() {
  std::vector<fs::path> places;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) places.push_back(self.parent_path() / kImageLibraryFile);
#ifdef HASHIRE_IMAGE_LIBRARY_BUILD_PATH
  const fs::path built(HASHIRE_IMAGE_LIBRARY_BUILD_PATH);
  if (places.empty() || built != places.front()) places.push_back(built);
#endif
  return places;
}

std::runtime_error notFound(const std::vector<fs::path>& places) {
  std::string looked;
  for (const fs::path& place : places) looked += (looked.empty() ? "" : ", ") + place.string();
  return std::runtime_error(
      fmt::format("cannot find the image library {}, which reads images and writes PNG, JPEG and TIFF (looked for {})", kImageLibraryFile, looked));
}

const ImageLibrary* load() {
  const std::vector<fs::path> places = candidates();
  for (const fs::path& place : places) {
    std::error_code ec;
    if (!fs::exists(place, ec)) continue;
    // RTLD_LAZY: OIIO's dependencies that allow it bind a function on its first call, so the
    // ones an image never calls (GDAL's, OpenCV's, ...) are never resolved. RTLD_LOCAL: nothing
    // of it is visible to the code loaded after it.
    void* handle = dlopen(place.c_str(), RTLD_LAZY | RTLD_LOCAL);
    if (!handle) throw std::runtime_error(fmt::format("cannot load the image library {}: {}", place.string(), dlerror()));
    // Never closed: OIIO keeps threads and static state for the life of the process.
    using Entry = const ImageLibrary* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(handle, kImageLibraryEntry));
    if (!entry)
      throw std::runtime_error(
          fmt::format("the image library {} is not this build's (it has no {}): rebuild hashire", place.string(), kImageLibraryEntry));
    return entry();
  }
  throw notFound(places);
}

}  // namespace

namespace {

// The load, once it has been asked for: a failed one is forgotten, so that the next call tries again.
struct Loading {
  std::mutex mutex;
  std::shared_future<const ImageLibrary*> library;
};
Loading& loading() {
  static Loading state;
  return state;
}

std::shared_future<const ImageLibrary*> started(std::launch how) {
  Loading& state = loading();
  std::lock_guard lock(state.mutex);
  if (!state.library.valid()) state.library = std::async(how, load).share();
  return state.library;
}

}  // namespace

const ImageLibrary& imageLibrary() {
  std::shared_future<const ImageLibrary*> library = started(std::launch::deferred);
  try {
    return *library.get();
  } catch (...) {
    Loading& state = loading();
    std::lock_guard lock(state.mutex);
    state.library = {};
    throw;
  }
}

// async | deferred: should no thread be had, the load waits for imageLibrary() instead of failing.
void preloadImageLibrary() { started(std::launch::async | std::launch::deferred); }

void requireImageLibraryFile() {
  const std::vector<fs::path> places = candidates();
  std::error_code ec;
  for (const fs::path& place : places)
    if (fs::exists(place, ec)) return;
  throw notFound(places);
}

}  // namespace hashire::render
