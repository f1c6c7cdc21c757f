#pragma once
// Every call into OpenImageIO, as a table of functions in a library of its own, libhashire_images.so,
// which the process loads (dlopen) the first time it reads an image or writes a display one (EXR is
// written through OpenEXR itself, exr_writer.h). OIIO 2.4 on Debian brings about 250 shared
// libraries (GDAL, OpenCV, libheif, ...) whose loading and relocation were half a second of every
// hashire process, images or not (BENCHMARKS.md, "Process start"): a command that writes no image
// (plan, export, analyze, --version), or only EXR, now never maps them.
//
// Only renderer/image_output.cpp, renderer/image_check.cpp and sequence/report/contact_sheet.cpp call
// the table; the rest of hashire calls their functions as before. Both sides are built from the same tree in the same
// build, so the table passes C++ types; the entry point's name carries a version (v1), bumped when
// the table changes, so that a stale library is refused instead of called wrongly.
//
// Failures come back as messages, not exceptions: the caller turns them into the UserError it always
// threw, naming the file the user knows (only a broken promise, HASHIRE_CHECK's InternalError, is
// thrown through).

#include <optional>
#include <string>
#include <vector>

#include "renderer/film.h"
#include "renderer/image_output.h"

namespace hashire::render {

inline constexpr const char* kImageLibraryFile = "libhashire_images.so";
inline constexpr const char* kImageLibraryEntry = "hashire_image_library_v1";

// A grid of labelled tiles (the sweep's contact sheet): each tile an image file resized, or a dark
// tile when there is none, its lines in a dark band across its top.
struct TileSheet {
  struct Tile {
    std::vector<std::string> lines;
    std::optional<std::string> image;
  };
  std::vector<Tile> tiles;
  int columns = 1;
  int tileWidth = 0;  // 0 = the first image's width, at most 480
  std::string font;   // a TrueType file, for the labels
  std::string fontPackage;
};

struct ImageLibrary {
  // Whether there is a writer for the file's extension.
  bool (*canWrite)(const std::string& path);
  // Writes the film to exactly `file` (the caller's temporary; its extension picks the format), as
  // renderer/image_output.h says. "" when done, else why not; `unknownFormat` when no writer takes it.
  std::string (*write)(const Film& film, const std::string& file, const OutputOptions& options, const ImageMetadata& metadata, bool& unknownFormat);
  // render::encodeImagesOnTheWritingThread.
  void (*encodeOnTheWritingThread)();
  // The film's colour as a JPEG in `bytes`; "" when done, else why not.
  std::string (*encodeJpeg)(const Film& film, float exposureEv, int quality, std::vector<unsigned char>& bytes);
  // Opens `path` and reads every pixel: "" when that worked (then `attribute` holds the string
  // attribute asked for, "" when absent), else the problem ("not a readable image", ...).
  std::string (*readWhole)(const std::string& path, const std::string& stringAttribute, std::string& attribute);
  // The sheet in a Film's R, G, B (linear). "" when done, else why not; `unreadable` names the tile's
  // file when that is the reason.
  std::string (*composeTileSheet)(const TileSheet& sheet, Film& out, std::string& unreadable);
};

// Loads the library on first use (thread-safe; later calls return the same table). It is looked for
// next to the executable (/proc/self/exe), then where this build made it (for the test binaries,
// which live elsewhere in the build tree, as CMake's build RPATH would). Throws std::runtime_error,
// one line naming the places looked in, when it is missing or refuses to load.
const ImageLibrary& imageLibrary();

// Starts loading the library on a thread of its own, if it is not loaded or loading, and returns at
// once; imageLibrary() then waits for it (and throws what it threw). A command that will write
// images calls it once Embree and oneTBB are up and before the render, so that the loader's 0.3 s
// run beside the render. Not earlier: the dynamic loader takes one lock for a whole dlopen, and
// oneTBB's and Embree's start-up load libraries of their own (BENCHMARKS.md, "Process start").
void preloadImageLibrary();

// Throws what imageLibrary() would when the library's file is nowhere to be found, without loading
// it: the output check calls it, so that a missing library still fails before the render.
void requireImageLibraryFile();

}  // namespace hashire::render
