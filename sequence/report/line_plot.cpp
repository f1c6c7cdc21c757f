#include "sequence/report/line_plot.h"

#include <cairo-ft.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/check.h"
#include "renderer/image_output.h"
#include "sequence/report/report_fonts.h"

// Drawn with cairo: the same drawing goes to a PNG (an image surface) and to an SVG beside it. Cairo
// antialiases, clips, dashes and lays out the text, in DejaVu Sans (fonts-dejavu-core) loaded with
// FreeType: cairo's toy font API would go through fontconfig, which keeps memory it never frees.

namespace hashire::sequence {
namespace {

constexpr double kFigureTitleSize = 18, kPanelTitleSize = 13, kLabelSize = 12, kTickSize = 11, kLegendSize = 11;
constexpr double kTickLength = 4, kLineWidth = 2.0, kMarkerRadius = 2.3, kDashOn = 7.0, kDashOff = 4.0;
constexpr double kPixelsPerXTick = 80.0, kPixelsPerYTick = 45.0;
constexpr double kFigureTitleHeight = 34;
// The plot area inside a panel.
constexpr double kMarginLeft = 62, kMarginRight = 18, kMarginTop = 30, kMarginBottom = 44;
constexpr int kMinPanelWidth = 160, kMinPanelHeight = 120;

// The two faces, loaded once and kept for the process (cairo's caches may hold them to the end).
struct PlotFonts {
  FT_Library library = nullptr;
  cairo_font_face_t* regular = nullptr;
  cairo_font_face_t* bold = nullptr;
  PlotFonts() {
    if (FT_Init_FreeType(&library) != 0) throw std::runtime_error("cannot start FreeType for the plot's text");
    regular = load(kReportFont), bold = load(kReportBoldFont);
  }
  cairo_font_face_t* load(const char* path) const {
    FT_Face face = nullptr;
    if (FT_New_Face(library, path, 0, &face) != 0)
      throw std::runtime_error(fmt::format("cannot read the plot font {} ({})", path, kReportFontPackage));
    return cairo_ft_font_face_create_for_ft_face(face, 0);
  }
};
const PlotFonts& fonts() {
  static const PlotFonts loaded;
  return loaded;
}

struct Axis {
  double lo = 0.0, hi = 1.0, step = 0.2;
  std::vector<double> ticks;
  double fraction(double v) const { return (v - lo) / (hi - lo); }
};

// The 1, 2 or 5 × 10^n step nearest `raw`.
double niceStep(double raw) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double best = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (std::abs(std::log(m * magnitude / raw)) < std::abs(std::log(best / raw))) best = m * magnitude;
  return best;
}

// `lo`/`hi`: the finite data extremes (lo > hi when there is none), widened by `margin` each side;
// ticks about one per `pixelsPerTick`.
Axis makeAxis(double lo, double hi, double margin, double lengthPixels, double pixelsPerTick) {
  Axis axis;
  if (!(lo <= hi) || !std::isfinite(hi - lo)) {
    lo = 0.0, hi = 1.0;
  } else if (hi - lo <= 1e-12 * std::max({1.0, std::abs(lo), std::abs(hi)})) {
    const double pad = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
    lo -= pad, hi += pad;
  } else {
    const double m = (hi - lo) * margin;
    lo -= m, hi += m;
  }
  axis.lo = lo, axis.hi = hi;
  axis.step = niceStep((hi - lo) / std::clamp(lengthPixels / pixelsPerTick, 2.0, 10.0));
  for (double k = std::ceil(lo / axis.step - 1e-9); k <= std::floor(hi / axis.step + 1e-9) && axis.ticks.size() < 50; k += 1.0)
    axis.ticks.push_back(std::abs(k * axis.step) < 1e-9 * axis.step ? 0.0 : k * axis.step);
  return axis;
}

// Fixed point with as many decimals as the step needs; very large or small values as "1.5e+08".
std::string tickLabel(double v, double step) {
  const int exponent = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  if (std::abs(v) >= 1e6 || (exponent < -5 && v != 0.0)) return fmt::format("{:.3g}", v);
  return fmt::format("{:.{}f}", v, std::max(0, -exponent));
}

bool finite(double x, double y) { return std::isfinite(x) && std::isfinite(y); }

// Linear RGB as the sRGB the surfaces hold (the one display encoder, renderer/image_output.h).
void setColour(cairo_t* cr, const std::array<float, 3>& linear) {
  auto c = [&](int i) { return render::encodeDisplay(linear[static_cast<std::size_t>(i)], 1.0f) / 255.0; };
  cairo_set_source_rgb(cr, c(0), c(1), c(2));
}
void grey(cairo_t* cr, double v) { cairo_set_source_rgb(cr, v, v, v); }

enum class Align { kLeft, kCentre, kRight };
void text(cairo_t* cr, const std::string& s, double x, double y, double size, Align align, bool bold = false) {
  cairo_set_font_face(cr, bold ? fonts().bold : fonts().regular);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  const double dx = align == Align::kLeft ? 0.0 : align == Align::kCentre ? -0.5 * e.x_advance : -e.x_advance;
  cairo_move_to(cr, x + dx, y);
  cairo_show_text(cr, s.c_str());
}

void drawPanel(cairo_t* cr, const PlotPanel& panel, double x0, double y0, double width, double height) {
  const double px = x0 + kMarginLeft, py = y0 + kMarginTop, pw = width - kMarginLeft - kMarginRight, ph = height - kMarginTop - kMarginBottom;
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  for (const PlotSeries& s : panel.series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (finite(s.x[i], s.y[i])) xlo = std::min(xlo, s.x[i]), xhi = std::max(xhi, s.x[i]), ylo = std::min(ylo, s.y[i]), yhi = std::max(yhi, s.y[i]);
  const Axis ax = makeAxis(xlo, xhi, 0.0, pw, kPixelsPerXTick), ay = makeAxis(ylo, yhi, 0.06, ph, kPixelsPerYTick);
  auto X = [&](double v) { return px + ax.fraction(v) * pw; };
  auto Y = [&](double v) { return py + (1.0 - ay.fraction(v)) * ph; };

  // Grid and ticks.
  cairo_set_line_width(cr, 1.0);
  for (double t : ax.ticks) {
    grey(cr, 0.9), cairo_move_to(cr, X(t), py), cairo_line_to(cr, X(t), py + ph), cairo_stroke(cr);
    grey(cr, 0.2), cairo_move_to(cr, X(t), py + ph), cairo_line_to(cr, X(t), py + ph + kTickLength), cairo_stroke(cr);
    text(cr, tickLabel(t, ax.step), X(t), py + ph + kTickLength + kTickSize + 2, kTickSize, Align::kCentre);
  }
  for (double t : ay.ticks) {
    grey(cr, 0.9), cairo_move_to(cr, px, Y(t)), cairo_line_to(cr, px + pw, Y(t)), cairo_stroke(cr);
    grey(cr, 0.2), cairo_move_to(cr, px - kTickLength, Y(t)), cairo_line_to(cr, px, Y(t)), cairo_stroke(cr);
    text(cr, tickLabel(t, ay.step), px - kTickLength - 3, Y(t) + 0.35 * kTickSize, kTickSize, Align::kRight);
  }
  grey(cr, 0.2), cairo_rectangle(cr, px, py, pw, ph), cairo_stroke(cr);

  // The series, clipped to the plot area; a point that is not finite breaks the line.
  cairo_save(cr);
  cairo_rectangle(cr, px, py, pw, ph);
  cairo_clip(cr);
  for (const PlotSeries& s : panel.series) {
    setColour(cr, s.colour);
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.markers) {
      for (std::size_t i = 0; i < n; ++i)
        if (finite(s.x[i], s.y[i])) cairo_new_sub_path(cr), cairo_arc(cr, X(s.x[i]), Y(s.y[i]), kMarkerRadius, 0.0, 2.0 * std::numbers::pi);
      cairo_fill(cr);
      continue;
    }
    const double dash[] = {kDashOn, kDashOff};
    cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0.0);
    cairo_set_line_width(cr, kLineWidth);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    bool pen = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!finite(s.x[i], s.y[i])) {
        pen = false;
        continue;
      }
      (pen ? cairo_line_to : cairo_move_to)(cr, X(s.x[i]), Y(s.y[i]));
      pen = true;
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  cairo_restore(cr);

  // Titles and the legend (top right, one row per labelled series).
  grey(cr, 0.1);
  text(cr, panel.title, px + 0.5 * pw, y0 + 0.7 * kMarginTop, kPanelTitleSize, Align::kCentre, true);
  text(cr, panel.xLabel, px + 0.5 * pw, y0 + height - 8, kLabelSize, Align::kCentre);
  cairo_save(cr);
  cairo_translate(cr, x0 + 14, py + 0.5 * ph);
  cairo_rotate(cr, -std::numbers::pi / 2);
  text(cr, panel.yLabel, 0.0, 0.0, kLabelSize, Align::kCentre);
  cairo_restore(cr);
  std::vector<const PlotSeries*> labelled;
  for (const PlotSeries& s : panel.series)
    if (!s.label.empty()) labelled.push_back(&s);
  if (labelled.empty()) return;
  double widest = 0.0;
  cairo_set_font_face(cr, fonts().regular);
  cairo_set_font_size(cr, kLegendSize);
  for (const PlotSeries* s : labelled) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, s->label.c_str(), &e);
    widest = std::max(widest, e.x_advance);
  }
  const double row = kLegendSize + 5, bw = widest + 36, bh = row * static_cast<double>(labelled.size()) + 6;
  const double bx = px + pw - bw - 6, by = py + 6;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85), cairo_rectangle(cr, bx, by, bw, bh), cairo_fill(cr);
  grey(cr, 0.6), cairo_set_line_width(cr, 1.0), cairo_rectangle(cr, bx, by, bw, bh), cairo_stroke(cr);
  for (std::size_t k = 0; k < labelled.size(); ++k) {
    const PlotSeries& s = *labelled[k];
    const double y = by + 3 + row * (static_cast<double>(k) + 0.5);
    setColour(cr, s.colour);
    if (s.markers) {
      cairo_arc(cr, bx + 14, y, kMarkerRadius, 0.0, 2.0 * std::numbers::pi), cairo_fill(cr);
    } else {
      const double dash[] = {kDashOn, kDashOff};
      cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0.0);
      cairo_set_line_width(cr, kLineWidth);
      cairo_move_to(cr, bx + 5, y), cairo_line_to(cr, bx + 23, y), cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0.0);
    }
    grey(cr, 0.1);
    text(cr, s.label, bx + 29, y + 0.35 * kLegendSize, kLegendSize, Align::kLeft);
  }
}

void drawFigure(cairo_t* cr, const std::string& title, const std::vector<PlotPanel>& panels, int columns, int pw, int ph, int width, int height) {
  cairo_set_source_rgb(cr, 1, 1, 1), cairo_rectangle(cr, 0, 0, width, height), cairo_fill(cr);
  grey(cr, 0.05);
  text(cr, title, 0.5 * width, 0.7 * kFigureTitleHeight, kFigureTitleSize, Align::kCentre, true);
  for (std::size_t i = 0; i < panels.size(); ++i)
    drawPanel(cr, panels[i], static_cast<double>(i % static_cast<std::size_t>(columns)) * pw,
              kFigureTitleHeight + static_cast<double>(i / static_cast<std::size_t>(columns)) * ph, pw, ph);
}

// Draws into a cairo surface made for the temporary file, and moves it into place when complete.
void writeSurface(const std::string& path, const std::function<cairo_surface_t*(const std::string&)>& make, const std::function<void(cairo_t*)>& draw,
                  bool png) {
  AtomicFile file(path);
  cairo_surface_t* surface = make(file.temporary().string());
  cairo_t* cr = cairo_create(surface);
  draw(cr);
  cairo_destroy(cr);
  cairo_status_t status = png ? cairo_surface_write_to_png(surface, file.temporary().c_str()) : CAIRO_STATUS_SUCCESS;
  cairo_surface_finish(surface);
  if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error(path + ": cannot write plot: " + cairo_status_to_string(status));
  file.commit();
}

}  // namespace

void writeLinePlots(const std::string& path, const std::string& title, const std::vector<PlotPanel>& panels, int columns, int panelWidth,
                    int panelHeight) {
  HASHIRE_CHECK(columns >= 1, "{}: a plot grid needs at least one column (got {})", path, columns);
  HASHIRE_CHECK(panelWidth >= kMinPanelWidth && panelHeight >= kMinPanelHeight, "{}: plot panels must be at least {}x{} pixels (got {}x{})", path,
                kMinPanelWidth, kMinPanelHeight, panelWidth, panelHeight);
  const int used = std::max(1, std::min(columns, static_cast<int>(panels.size())));
  const int rows = std::max(1, (static_cast<int>(panels.size()) + columns - 1) / columns);
  const int width = used * panelWidth, height = static_cast<int>(kFigureTitleHeight) + rows * panelHeight;
  const auto draw = [&](cairo_t* cr) { drawFigure(cr, title, panels, columns, panelWidth, panelHeight, width, height); };
  writeSurface(
      path, [&](const std::string&) { return cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height); }, draw, true);
  const std::string svg = std::filesystem::path(path).replace_extension(".svg").string();
  writeSurface(
      svg, [&](const std::string& temporary) { return cairo_svg_surface_create(temporary.c_str(), width, height); }, draw, false);
}

}  // namespace hashire::sequence
