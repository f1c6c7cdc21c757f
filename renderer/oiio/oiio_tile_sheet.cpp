// The contact sheet's pixels (sequence/report/contact_sheet.cpp writes them), with OIIO's
// ImageBufAlgo in linear RGB: each frame resized and pasted into its cell, a failed variant's cell
// filled dark, each label in a dark band across the top of its tile (the burn-in's look:
// renderer/burn_in.h) drawn by render_text in the given typeface.

#include <algorithm>
#include <cmath>
#include <limits>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <fmt/format.h>

#include "renderer/oiio/oiio_images.h"

namespace hashire::render::oiio {

namespace IBA = OIIO::ImageBufAlgo;

namespace {

constexpr int kGap = 4;                // black between the tiles
constexpr float kFailedLevel = 0.02f;  // a failed variant's tile
// The labels, in ems: the em a fraction of the tile's height (at least 9 pixels, below which DejaVu
// Sans is not legible), a line 1.3 em high, 0.4 em of band around the text, the band hiding 60 % of
// the frame under it; the baseline 1 em below a line's top (DejaVu's ascender, 0.93 em, and
// descender, 0.24 em, centred in the line).
constexpr float kLabelEm = 0.075f, kMinLabelPixels = 9.0f, kLineSpacing = 1.3f, kPadding = 0.4f, kBandOpacity = 0.6f, kBaselineInLine = 1.0f;

// A failure on the way, as the message composeTileSheet returns.
struct Failure {
  std::string message;
  std::string file;  // the tile's image when it is the one that could not be read
};

// The image at `path` as linear RGB, resized to w × h.
OIIO::ImageBuf linearRgb(const std::string& path, int w, int h) {
  OIIO::ImageBuf source(path);
  if (!source.read(0, 0, true, OIIO::TypeDesc::FLOAT)) throw Failure{"cannot read the frame for the contact sheet: " + source.geterror(), path};
  OIIO::ImageBuf rgb = IBA::channels(source, 3, {0, 1, 2});
  if (!isLinearFormat(path)) rgb = IBA::colorconvert(rgb, "sRGB", "linear");
  return IBA::resize(rgb, "", 0.0f, OIIO::ROI(0, w, 0, h, 0, 1, 0, 3));
}

void check(bool ok, const OIIO::ImageBuf& sheet, const char* what) {
  if (!ok) throw Failure{fmt::format("contact sheet: cannot {}: {}", what, sheet.geterror()), {}};
}

// The lines in a band across the top of `tile`: under it the frame is clamped to display white and
// darkened (so that the band stays dark over radiance above white), the text white over that.
void label(OIIO::ImageBuf& sheet, const OIIO::ROI& tile, const std::vector<std::string>& lines, const TileSheet& spec) {
  const float em = std::max(kMinLabelPixels, std::round(kLabelEm * static_cast<float>(tile.height())));
  const int bandRows = static_cast<int>(std::lround(em * (static_cast<float>(lines.size()) * kLineSpacing + 2.0f * kPadding)));
  const OIIO::ROI band(tile.xbegin, tile.xend, tile.ybegin, std::min(tile.yend, tile.ybegin + bandRows), 0, 1, 0, 3);
  constexpr float kInf = std::numeric_limits<float>::infinity(), kKeep = 1.0f - kBandOpacity;
  const float low[] = {-kInf, -kInf, -kInf}, white[] = {1.0f, 1.0f, 1.0f}, keep[] = {kKeep, kKeep, kKeep};
  check(IBA::clamp(sheet, sheet, low, white, false, band), sheet, "clamp the label band");
  check(IBA::mul(sheet, sheet, keep, band), sheet, "darken the label band");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int x = band.xbegin + static_cast<int>(std::lround(em * kPadding));
    const int baseline = band.ybegin + static_cast<int>(std::lround(em * (kPadding + static_cast<float>(i) * kLineSpacing + kBaselineInLine)));
    if (!IBA::render_text(sheet, x, baseline, lines[i], static_cast<int>(em), spec.font, white, IBA::TextAlignX::Left, IBA::TextAlignY::Baseline, 0,
                          band))
      throw Failure{fmt::format("contact sheet: cannot draw the label '{}' in {} ({}): {}", lines[i], spec.font, spec.fontPackage, sheet.geterror()),
                    {}};
  }
}

void compose(const TileSheet& spec, Film& out) {
  // Tile size from the first readable image, keeping its aspect.
  int sourceW = 480, sourceH = 270;
  for (const auto& t : spec.tiles)
    if (t.image) {
      const OIIO::ImageBuf probe(*t.image);
      if (probe.spec().width > 0) sourceW = probe.spec().width, sourceH = probe.spec().height;
      break;
    }
  const auto& tiles = spec.tiles;
  const int w = spec.tileWidth > 0 ? spec.tileWidth : std::min(sourceW, 480);
  const int h = std::max(1, static_cast<int>(std::lround(static_cast<double>(w) * sourceH / sourceW)));
  const int cols = std::max(1, std::min(spec.columns, static_cast<int>(tiles.size())));
  const int rows = static_cast<int>((tiles.size() + static_cast<std::size_t>(cols) - 1) / static_cast<std::size_t>(cols));
  const int width = cols * w + (cols - 1) * kGap, height = std::max(1, rows * h + (rows - 1) * kGap);
  OIIO::ImageBuf sheet(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
  check(IBA::zero(sheet), sheet, "clear the sheet");
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const int x = static_cast<int>(i % static_cast<std::size_t>(cols)) * (w + kGap);
    const int y = static_cast<int>(i / static_cast<std::size_t>(cols)) * (h + kGap);
    const OIIO::ROI cell(x, x + w, y, y + h, 0, 1, 0, 3);
    if (tiles[i].image) {
      check(IBA::paste(sheet, x, y, 0, 0, linearRgb(*tiles[i].image, w, h)), sheet, "place a frame");
    } else {
      const float dark[] = {kFailedLevel, kFailedLevel, kFailedLevel};
      check(IBA::fill(sheet, dark, cell), sheet, "fill a failed variant's tile");
    }
    label(sheet, cell, tiles[i].lines, spec);
  }
  // Into a Film's R, G, B (A and the AOVs stay 0: a PNG holds only colour), one strided copy.
  out = Film(width, height);
  check(sheet.get_pixels(OIIO::ROI(0, width, 0, height, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT, out.pixel(0, 0) + Film::kR, Film::bytesPerPixel(),
                         Film::bytesPerPixel() * static_cast<OIIO::stride_t>(width)),
        sheet, "copy the sheet out");
}

}  // namespace

std::string composeTileSheet(const TileSheet& sheet, Film& out, std::string& unreadable) {
  unreadable.clear();
  try {
    compose(sheet, out);
  } catch (const Failure& f) {
    unreadable = f.file;
    return f.message;
  }
  return "";
}

}  // namespace hashire::render::oiio
