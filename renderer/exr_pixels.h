#pragma once
// The film's pixels in the EXR file's own layout: per pixel, in channel order, R G B A as half, Z as
// float, N.X N.Y N.Z albedo.R albedo.G albedo.B as half, id as float (28 bytes): what exr_writer.cpp
// hands OpenEXR for a half EXR (OIIO, which wrote EXR before it, converted floats one value at a time
// through a generic path that cost more than the zip compression itself).

#include <cstddef>

namespace hashire::render {

constexpr std::size_t kExrPixelBytes = 10 * 2 + 2 * 4;

// `count` pixels of Film::kChannels floats each into count * kExrPixelBytes bytes. Halves are rounded
// to nearest, ties to even, as Imath does; on CPUs with F16C (x86-64 since 2012) four at a time.
void packExrPixels(const float* pixels, std::size_t count, unsigned char* out);

// The same, one value at a time through Imath: for CPUs without F16C, and to test the fast path.
void packExrPixelsPortable(const float* pixels, std::size_t count, unsigned char* out);

bool cpuHasF16c();  // and the OS saves the AVX registers it needs

}  // namespace hashire::render
