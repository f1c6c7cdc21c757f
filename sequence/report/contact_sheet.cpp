#include "sequence/report/contact_sheet.h"

#include <algorithm>
#include <cmath>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <fmt/format.h>

#include "base/user_error.h"
#include "renderer/burn_in.h"
#include "renderer/film.h"
#include "renderer/image_output.h"

namespace hashire::sequence {

namespace {

// The image at `path` as linear RGB, resized to w × h.
OIIO::ImageBuf linearRgb(const std::string& path, int w, int h) {
  OIIO::ImageBuf source(path);
  if (!source.read(0, 0, true, OIIO::TypeDesc::FLOAT))
    throw UserError(SourceLocation{path, 0, 0, {}}, "cannot read the frame for the contact sheet: " + source.geterror());
  OIIO::ImageBuf rgb = OIIO::ImageBufAlgo::channels(source, 3, {0, 1, 2});
  if (!render::isLinearFormat(path)) rgb = OIIO::ImageBufAlgo::colorconvert(rgb, "sRGB", "linear");
  return OIIO::ImageBufAlgo::resize(rgb, "", 0.0f, OIIO::ROI(0, w, 0, h, 0, 1, 0, 3));
}

}  // namespace

void writeContactSheet(const std::string& path, const std::vector<SheetTile>& tiles, int columns, int tileWidth) {
  // Tile size from the first readable image, keeping its aspect.
  int sourceW = 480, sourceH = 270;
  for (const auto& t : tiles)
    if (t.image) {
      const OIIO::ImageBuf probe(*t.image);
      if (probe.spec().width > 0) sourceW = probe.spec().width, sourceH = probe.spec().height;
      break;
    }
  const int w = tileWidth > 0 ? tileWidth : std::min(sourceW, 480);
  const int h = std::max(1, static_cast<int>(std::lround(static_cast<double>(w) * sourceH / sourceW)));
  const int cols = std::max(1, std::min(columns, static_cast<int>(tiles.size())));
  const int rows = static_cast<int>((tiles.size() + static_cast<std::size_t>(cols) - 1) / static_cast<std::size_t>(cols));
  constexpr int kGap = 4;
  render::Film sheet(cols * w + (cols - 1) * kGap, std::max(1, rows * h + (rows - 1) * kGap));
  render::BurnInStyle style;
  style.textHeightFraction = 0.075f;
  const render::BurnIn labels(style);
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    render::Film tile(w, h);
    if (tiles[i].image) {
      const OIIO::ImageBuf scaled = linearRgb(*tiles[i].image, w, h);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          float* p = tile.pixel(x, y);
          scaled.getpixel(x, y, p + render::Film::kR, 3);
          p[render::Film::kA] = 1.0f;
        }
      labels.draw(tile, {tiles[i].label});
    } else {
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          tile.pixel(x, y)[render::Film::kR] = tile.pixel(x, y)[render::Film::kG] = tile.pixel(x, y)[render::Film::kB] = 0.02f;
      labels.draw(tile, {tiles[i].label, tiles[i].note});
    }
    const int ox = static_cast<int>(i % static_cast<std::size_t>(cols)) * (w + kGap);
    const int oy = static_cast<int>(i / static_cast<std::size_t>(cols)) * (h + kGap);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) std::copy_n(tile.pixel(x, y), render::Film::kChannels, sheet.pixel(ox + x, oy + y));
  }
  render::writeImage(sheet, path, {}, {});
}

}  // namespace hashire::sequence
