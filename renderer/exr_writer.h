#pragma once
// EXR files written through OpenEXR itself, not through the image library (image_library.h): a frame
// to EXR then maps OpenEXR's four libraries instead of OpenImageIO's 250, whose loading was 0.3 s of
// CPU in every single-image render (BENCHMARKS.md, "Against Cycles"). The files are as the library
// wrote them: the same channels, types, compression and attributes (ImageOutput.* and ExrWriter.*
// tests read them back through OpenImageIO).

#include <string>

#include "renderer/film.h"
#include "renderer/image_output.h"

namespace hashire::render {

// Writes `film` to `file` (an .exr path): "" on success, else OpenEXR's message.
std::string writeExr(const Film& film, const std::string& file, const OutputOptions& options, const ImageMetadata& metadata);

// OpenEXR compresses on a pool of all cores unless this is called: a sequence writes beside its
// rendering threads, and compresses on its writing thread alone.
void exrCompressOnTheCallingThread();

}  // namespace hashire::render
