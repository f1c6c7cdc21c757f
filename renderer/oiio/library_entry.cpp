// The one symbol libhashire_images.so exports (everything else is hidden: CMakeLists.txt): its table.

#include "renderer/oiio/oiio_images.h"

namespace {

const hashire::render::ImageLibrary kTable = {
    .canWrite = hashire::render::oiio::canWrite,
    .write = hashire::render::oiio::write,
    .encodeOnTheWritingThread = hashire::render::oiio::encodeOnTheWritingThread,
    .encodeJpeg = hashire::render::oiio::encodeJpeg,
    .readWhole = hashire::render::oiio::readWhole,
    .composeTileSheet = hashire::render::oiio::composeTileSheet,
};

}  // namespace

// Named by kImageLibraryEntry; the loader looks it up with dlsym.
extern "C" __attribute__((visibility("default"))) const hashire::render::ImageLibrary* hashire_image_library_v1() { return &kTable; }
