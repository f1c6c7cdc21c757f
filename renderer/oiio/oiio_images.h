#pragma once
// The functions of libhashire_images.so's table (renderer/image_library.h), one file each; only
// library_entry.cpp, which puts them in the table, sees this.

#include "renderer/image_library.h"

namespace hashire::render::oiio {

bool canWrite(const std::string& path);
std::string write(const Film& film, const std::string& file, const OutputOptions& options, const ImageMetadata& metadata, bool& unknownFormat);
void encodeOnTheWritingThread();
std::string encodeJpeg(const Film& film, float exposureEv, int quality, std::vector<unsigned char>& bytes);
std::string readWhole(const std::string& path, const std::string& stringAttribute, std::string& attribute);
std::string composeTileSheet(const TileSheet& sheet, Film& out, std::string& unreadable);

// Rows [y0, y1) of the film as 8-bit display RGB (the PNG writer's and the JPEG encoder's pixels).
void packDisplayRows(const Film& film, const DisplayEncoder& encode, int y0, int y1, std::vector<unsigned char>& out);

}  // namespace hashire::render::oiio
