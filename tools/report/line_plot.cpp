#include "tools/report/line_plot.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <fmt/format.h>

// How a figure is made: each panel's lines, markers, grid, frame and legend box are drawn with
// render_line/render_box into a linear RGB buffer at kSuper times the output resolution, box-filtered
// down (that is the antialiasing: render_line itself is aliased) and encoded to sRGB into the figure;
// the text is then drawn at output resolution on the sRGB figure, so FreeType's antialiasing is used
// as is. The y-axis label is drawn into a coverage buffer, turned with rotate270 and composited.

namespace hashire::tools {
namespace {

namespace fs = std::filesystem;
namespace IBA = OIIO::ImageBufAlgo;
using Colour = std::array<float, 3>;

constexpr int kSuper = 2;  // supersampling of the geometry

// Sizes in output pixels.
constexpr int kFigureTitleSize = 18;
constexpr int kPanelTitleSize = 13;
constexpr int kLabelSize = 12;
constexpr int kTickSize = 11;
constexpr int kLegendSize = 11;
constexpr int kTickLength = 4;
constexpr int kRightMargin = 18;
constexpr double kLineWidth = 2.0;
constexpr double kMarkerRadius = 2.3;
constexpr double kDashOn = 7.0;
constexpr double kDashOff = 4.0;
constexpr double kPixelsPerXTick = 80.0;
constexpr double kPixelsPerYTick = 45.0;
constexpr int kMinPanelWidth = 160;
constexpr int kMinPanelHeight = 120;

float srgbToLinear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

float linearToSrgb(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

Colour linearFromSrgb(float grey) {
  const float l = srgbToLinear(grey);
  return {l, l, l};
}

Colour sanitised(const Colour& c) {
  Colour out{};
  for (std::size_t i = 0; i < 3; ++i) out[i] = std::isfinite(c[i]) ? std::clamp(c[i], 0.0f, 1.0f) : 0.0f;
  return out;
}

OIIO::cspan<float> span(const Colour& c) { return OIIO::cspan<float>(c.data(), 3); }

// Offset of pixel (x, y)'s first channel in a contiguous buffer; callers keep x, y in range.
std::size_t pixelIndex(int x, int y, int width, int channels) {
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
         static_cast<std::size_t>(channels);
}

// Geometry colours are linear (drawn before encoding); text colours are sRGB (drawn after).
const Colour kWhite{1.0f, 1.0f, 1.0f};
const Colour kGridColour = linearFromSrgb(0.91f);
const Colour kFrameColour = linearFromSrgb(0.22f);
const Colour kLegendBorder = linearFromSrgb(0.78f);
constexpr Colour kTitleText{0.05f, 0.05f, 0.05f};
constexpr Colour kLabelText{0.12f, 0.12f, 0.12f};
constexpr Colour kTickText{0.22f, 0.22f, 0.22f};

// ---------------------------------------------------------------------------------------------- fonts

struct Fonts {
  std::string regular, bold;
};

bool fontWorks(const std::string& name) {
  const bool ok = IBA::text_size("0", 12, name).defined();
  if (!ok) (void)OIIO::geterror();  // do not leave the failed look-up in OIIO's global error
  return ok;
}

std::optional<std::string> firstWorkingFont(std::initializer_list<const char*> candidates) {
  for (const char* name : candidates)
    if (fontWorks(name)) return std::string(name);
  return std::nullopt;
}

// OIIO 2.4's default font is "DroidSans", which Debian does not ship under that name, so DejaVu Sans
// (package fonts-dejavu-core) is asked for first, by path and then by name (OIIO searches
// $OPENIMAGEIO_FONTS and the usual font folders); OIIO's own default is the last resort.
const Fonts& fonts(const std::string& path) {
  static const std::optional<Fonts> found = []() -> std::optional<Fonts> {
    const auto regular = firstWorkingFont({"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "DejaVuSans", ""});
    if (!regular) return std::nullopt;
    const auto bold = firstWorkingFont({"/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf", "DejaVuSans-Bold"});
    return Fonts{*regular, bold.value_or(*regular)};
  }();
  if (!found)
    throw std::runtime_error(path + ": cannot draw plot text: no TrueType font found "
                                    "(install Debian's fonts-dejavu-core, or point $OPENIMAGEIO_FONTS at a folder with DejaVuSans.ttf)");
  return *found;
}

struct TextStyle {
  int size = kTickSize;
  const std::string* font = nullptr;
  Colour colour = kTickText;
};

struct TextBounds {
  int xbegin = 0, xend = 0;  // relative to the pen position
};

TextBounds textBounds(const std::string& text, const TextStyle& style) {
  if (text.empty()) return {};
  const OIIO::ROI r = IBA::text_size(text, style.size, *style.font);
  if (!r.defined()) return {};
  return {r.xbegin, r.xend};
}

int textWidth(const std::string& text, const TextStyle& style) {
  const TextBounds b = textBounds(text, style);
  return b.xend - b.xbegin;
}

struct FontMetrics {
  int ascent = 0, descent = 0, capHeight = 0;
};

FontMetrics fontMetrics(const TextStyle& style) {
  const OIIO::ROI all = IBA::text_size("Mgjy|", style.size, *style.font);
  const OIIO::ROI caps = IBA::text_size("M0", style.size, *style.font);
  FontMetrics m;
  if (all.defined()) m = {-all.ybegin, all.yend, 0};
  if (caps.defined()) m.capHeight = -caps.ybegin;
  return m;
}

enum class Align { Left, Centre, Right };

// A piece of text to draw on the encoded figure once the geometry is in.
struct TextItem {
  std::string text;
  TextStyle style;
  int x = 0, baseline = 0;  // anchor in figure pixels
  Align align = Align::Left;
  bool rotated = false;     // y-axis label: reads upwards, `x` is its left edge and `baseline` its centre
  OIIO::ROI clip;
};

// ----------------------------------------------------------------------------------------------- axes

struct Axis {
  double lo = 0.0, hi = 1.0, step = 0.2;
  std::vector<double> ticks;

  double fraction(double v) const { return (v - lo) / (hi - lo); }
};

double niceStep(double raw) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double best = magnitude, bestDistance = std::numeric_limits<double>::infinity();
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    const double distance = std::abs(std::log(m * magnitude / raw));
    if (distance < bestDistance) {
      bestDistance = distance;
      best = m * magnitude;
    }
  }
  return best;
}

// `lo`/`hi` are the finite data extremes (lo > hi when there is no data); `margin` is the fraction of
// the range added on each side; ticks are multiples of a 1/2/5 step, about one per `pixelsPerTick`.
Axis makeAxis(double lo, double hi, double margin, double lengthPixels, double pixelsPerTick) {
  Axis axis;
  if (!(lo <= hi) || !std::isfinite(hi - lo)) {
    lo = 0.0;
    hi = 1.0;
  } else if (hi - lo <= 1e-12 * std::max({1.0, std::abs(lo), std::abs(hi)})) {
    const double pad = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
    lo -= pad;
    hi += pad;
  } else {
    const double m = (hi - lo) * margin;
    lo -= m;
    hi += m;
  }
  axis.lo = lo;
  axis.hi = hi;
  const double intervals = std::clamp(lengthPixels / pixelsPerTick, 2.0, 10.0);
  axis.step = niceStep((hi - lo) / intervals);
  const double first = std::ceil(lo / axis.step - 1e-9);
  const double last = std::floor(hi / axis.step + 1e-9);
  for (double k = first; k <= last && axis.ticks.size() < 50; k += 1.0) {
    double v = k * axis.step;
    if (std::abs(v) < 1e-9 * axis.step) v = 0.0;
    axis.ticks.push_back(v);
  }
  return axis;
}

// Fixed point with as many decimals as the step needs; very large or small values as "1.5e8", "-2e-7".
std::string tickLabel(double v, double step) {
  const int exponent = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  if (!(std::abs(v) >= 1e6 || (exponent < -5 && v != 0.0))) return fmt::format("{:.{}f}", v, std::max(0, -exponent));
  std::string s = fmt::format("{:.3g}", v);
  const std::size_t e = s.find('e');
  if (e == std::string::npos) return s;
  std::string mantissa = s.substr(0, e), power = s.substr(e + 1);
  const bool negative = !power.empty() && power[0] == '-';
  if (!power.empty() && (power[0] == '+' || power[0] == '-')) power.erase(0, 1);
  power.erase(0, std::min(power.find_first_not_of('0'), power.size() - 1));
  return mantissa + "e" + (negative ? "-" : "") + power;
}

struct DataRange {
  double xlo = std::numeric_limits<double>::infinity(), xhi = -std::numeric_limits<double>::infinity();
  double ylo = xlo, yhi = xhi;
  bool anyMarkers = false;
};

std::size_t pointCount(const PlotSeries& s) { return std::min(s.x.size(), s.y.size()); }

DataRange dataRange(const PlotPanel& panel) {
  DataRange r;
  for (const PlotSeries& s : panel.series) {
    const std::size_t n = pointCount(s);
    std::size_t finite = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      ++finite;
      r.xlo = std::min(r.xlo, s.x[i]);
      r.xhi = std::max(r.xhi, s.x[i]);
      r.ylo = std::min(r.ylo, s.y[i]);
      r.yhi = std::max(r.yhi, s.y[i]);
    }
    r.anyMarkers = r.anyMarkers || (finite > 0 && s.markers) || finite == 1;  // a lone point is drawn as a dot
  }
  return r;
}

// ------------------------------------------------------------------------------- supersampled drawing

// Draws into one panel's supersampled linear buffer. Coordinates passed in are panel pixels with
// integers at pixel centres; `hi()` maps them to supersampled pixels (integers at their centres).
class Canvas {
 public:
  Canvas(int width, int height)
      : buf_(OIIO::ImageSpec(width * kSuper, height * kSuper, 3, OIIO::TypeDesc::FLOAT)) {
    IBA::fill(buf_, span(kWhite));
  }

  static double hi(double v) { return kSuper * v + 0.5 * (kSuper - 1); }

  const OIIO::ImageBuf& buffer() const { return buf_; }

  // All drawing is limited to `clip`, a rectangle of whole panel pixels (inclusive).
  void setClip(int x0, int y0, int x1, int y1) {
    clip_ = OIIO::ROI(x0 * kSuper, (x1 + 1) * kSuper, y0 * kSuper, (y1 + 1) * kSuper, 0, 1, 0, 3);
    clip_ = OIIO::roi_intersection(clip_, buf_.roi());
  }
  void clearClip() { clip_ = buf_.roi(); }

  // A rectangle of whole panel pixels (inclusive).
  void fillRect(int x0, int y0, int x1, int y1, const Colour& c) {
    fillHi(x0 * kSuper, y0 * kSuper, x1 * kSuper + kSuper - 1, y1 * kSuper + kSuper - 1, c);
  }

  void frameRect(int x0, int y0, int x1, int y1, const Colour& c) {
    fillRect(x0, y0, x1, y0, c);
    fillRect(x0, y1, x1, y1, c);
    fillRect(x0, y0, x0, y1, c);
    fillRect(x1, y0, x1, y1, c);
  }

  // A line `width` panel pixels wide, as parallel one-pixel render_line strokes offset across it.
  void line(double x0, double y0, double x1, double y1, double width, const Colour& c) {
    lineHi(hi(x0), hi(y0), hi(x1), hi(y1), width * kSuper, c);
  }

  void disc(double cx, double cy, double radius, const Colour& c) { discHi(hi(cx), hi(cy), radius * kSuper, c); }

  // A polyline, solid or dashed (the dash pattern runs on across the vertices), with round joints.
  // A lone point (one sample, or one between NaNs) is shown as a dot.
  void polyline(const std::vector<std::pair<double, double>>& points, double width, bool dashed, const Colour& c) {
    if (points.empty()) return;
    if (points.size() == 1) {
      disc(points[0].first, points[0].second, std::max(0.5 * width, kMarkerRadius), c);
      return;
    }
    const double on = kDashOn * kSuper, off = kDashOff * kSuper, w = width * kSuper;
    bool drawing = true;
    double left = on;
    for (std::size_t i = 1; i < points.size(); ++i) {
      const double ax = hi(points[i - 1].first), ay = hi(points[i - 1].second);
      const double bx = hi(points[i].first), by = hi(points[i].second);
      const double length = std::hypot(bx - ax, by - ay);
      if (i > 1 && drawing) discHi(ax, ay, 0.5 * w, c);
      if (!dashed) {
        lineHi(ax, ay, bx, by, w, c);
        continue;
      }
      if (!(length < 1e5)) continue;  // cannot happen for points inside the panel; keeps the loop bounded
      for (double t = 0.0; t < length;) {
        const double step = std::min(left, length - t);
        if (drawing) {
          const double s0 = t / length, s1 = (t + step) / length;
          lineHi(ax + s0 * (bx - ax), ay + s0 * (by - ay), ax + s1 * (bx - ax), ay + s1 * (by - ay), w, c);
        }
        t += step;
        left -= step;
        if (left <= 1e-9) {
          drawing = !drawing;
          left = drawing ? on : off;
        }
      }
    }
  }

 private:
  static int pixel(double v) { return static_cast<int>(std::floor(v + 0.5)); }

  void fillHi(int x0, int y0, int x1, int y1, const Colour& c) {
    x0 = std::max(x0, clip_.xbegin);
    y0 = std::max(y0, clip_.ybegin);
    x1 = std::min(x1, clip_.xend - 1);
    y1 = std::min(y1, clip_.yend - 1);
    if (x0 > x1 || y0 > y1) return;
    IBA::fill(buf_, span(c), OIIO::ROI(x0, x1 + 1, y0, y1 + 1, 0, 1, 0, 3));
  }

  void discHi(double cx, double cy, double r, const Colour& c) {
    if (!std::isfinite(cx) || !std::isfinite(cy)) return;
    r = std::max(r, 0.5);
    for (int y = pixel(cy - r); y <= pixel(cy + r); ++y) {
      const double dy = y - cy;
      if (std::abs(dy) > r) continue;
      const double half = std::sqrt(r * r - dy * dy);
      fillHi(pixel(cx - half), y, pixel(cx + half), y, c);
    }
  }

  // Liang-Barsky against the clip rectangle (in supersampled pixel-centre coordinates).
  bool clipSegment(double& x0, double& y0, double& x1, double& y1) const {
    const double xmin = clip_.xbegin - 0.5, xmax = clip_.xend - 0.5;
    const double ymin = clip_.ybegin - 0.5, ymax = clip_.yend - 0.5;
    const double dx = x1 - x0, dy = y1 - y0;
    double t0 = 0.0, t1 = 1.0;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {x0 - xmin, xmax - x0, y0 - ymin, ymax - y0};
    for (int k = 0; k < 4; ++k) {
      if (p[k] == 0.0) {
        if (q[k] < 0.0) return false;
        continue;
      }
      const double t = q[k] / p[k];
      if (p[k] < 0.0)
        t0 = std::max(t0, t);
      else
        t1 = std::min(t1, t);
      if (t0 > t1) return false;
    }
    const double nx0 = x0 + t0 * dx, ny0 = y0 + t0 * dy;
    x1 = x0 + t1 * dx;
    y1 = y0 + t1 * dy;
    x0 = nx0;
    y0 = ny0;
    return true;
  }

  void lineHi(double x0, double y0, double x1, double y1, double width, const Colour& c) {
    if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
    if (!clipSegment(x0, y0, x1, y1)) return;
    const double dx = x1 - x0, dy = y1 - y0;
    const double major = std::max(std::abs(dx), std::abs(dy));
    if (major < 1e-9) return;
    // Offsetting along the minor axis thins a slanted stroke by cos(angle): use more strokes.
    const int strokes = std::max(1, static_cast<int>(std::lround(width * std::hypot(dx, dy) / major)));
    const bool xMajor = std::abs(dx) >= std::abs(dy);
    for (int k = 0; k < strokes; ++k) {
      const double offset = k - 0.5 * (strokes - 1);
      const double ox = xMajor ? 0.0 : offset, oy = xMajor ? offset : 0.0;
      IBA::render_line(buf_, pixel(x0 + ox), pixel(y0 + oy), pixel(x1 + ox), pixel(y1 + oy), span(c), false, clip_);
    }
  }

  OIIO::ImageBuf buf_;
  OIIO::ROI clip_ = buf_.roi();
};

// ------------------------------------------------------------------------------------------- figure

class Figure {
 public:
  Figure(int width, int height) : buf_(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT)) {
    IBA::fill(buf_, span(kWhite));
  }

  OIIO::ImageBuf& buffer() { return buf_; }

  // Box-filters a panel's supersampled linear buffer and encodes it to sRGB at (x, y).
  void place(const Canvas& canvas, int x, int y) {
    const OIIO::ImageBuf& src = canvas.buffer();
    const int w = src.spec().width / kSuper, h = src.spec().height / kSuper;
    const int srcWidth = src.spec().width;
    const auto* in = static_cast<const float*>(src.localpixels());
    auto* out = static_cast<float*>(buf_.localpixels());
    const int figWidth = buf_.spec().width, figHeight = buf_.spec().height;
    constexpr float norm = 1.0f / static_cast<float>(kSuper * kSuper);
    for (int j = 0; j < h && y + j < figHeight; ++j)
      for (int i = 0; i < w && x + i < figWidth; ++i)
        for (std::size_t c = 0; c < 3; ++c) {
          float sum = 0.0f;
          for (int sy = 0; sy < kSuper; ++sy)
            for (int sx = 0; sx < kSuper; ++sx)
              sum += in[pixelIndex(i * kSuper + sx, j * kSuper + sy, srcWidth, 3) + c];
          out[pixelIndex(x + i, y + j, figWidth, 3) + c] = linearToSrgb(sum * norm);
        }
  }

  void draw(const TextItem& item, const std::string& path) {
    if (item.text.empty()) return;
    if (item.rotated) {
      drawRotated(item, path);
      return;
    }
    const TextBounds b = textBounds(item.text, item.style);
    int penX = item.x - b.xbegin;
    if (item.align == Align::Centre) penX = item.x - (b.xbegin + b.xend) / 2;
    if (item.align == Align::Right) penX = item.x - b.xend;
    if (!IBA::render_text(buf_, penX, item.baseline, item.text, item.style.size, *item.style.font, span(item.style.colour),
                          IBA::TextAlignX::Left, IBA::TextAlignY::Baseline, 0, item.clip))
      throw std::runtime_error(path + ": cannot draw plot text: " + buf_.geterror());
  }

 private:
  void drawRotated(const TextItem& item, const std::string& path) {
    const TextBounds b = textBounds(item.text, item.style);
    const FontMetrics m = fontMetrics(item.style);
    const int left = std::min(0, b.xbegin);
    const int w = std::max(b.xend, 0) - left + 2, h = m.ascent + m.descent + 2;
    OIIO::ImageBuf coverage(OIIO::ImageSpec(w, h, 1, OIIO::TypeDesc::FLOAT));
    const float zero = 0.0f, one = 1.0f;
    IBA::fill(coverage, OIIO::cspan<float>(&zero, 1));
    if (!IBA::render_text(coverage, 1 - left, 1 + m.ascent, item.text, item.style.size, *item.style.font,
                          OIIO::cspan<float>(&one, 1)))
      throw std::runtime_error(path + ": cannot draw plot text: " + coverage.geterror());
    OIIO::ImageBuf turned = IBA::rotate270(coverage);
    const OIIO::ImageSpec& ts = turned.spec();
    std::vector<float> alpha(static_cast<std::size_t>(ts.width) * static_cast<std::size_t>(ts.height));
    turned.get_pixels(turned.roi(), OIIO::TypeDesc::FLOAT, alpha.data());
    // The text's top faces left: centre the turned line box on x..x+h, the text on `baseline`.
    const int x0 = item.x, y0 = item.baseline - ts.height / 2;
    const OIIO::ROI clip = OIIO::roi_intersection(item.clip, buf_.roi());
    auto* out = static_cast<float*>(buf_.localpixels());
    const int figWidth = buf_.spec().width;
    for (int j = 0; j < ts.height; ++j)
      for (int i = 0; i < ts.width; ++i) {
        const int fx = x0 + i, fy = y0 + j;
        if (fx < clip.xbegin || fx >= clip.xend || fy < clip.ybegin || fy >= clip.yend) continue;
        const float a = std::clamp(alpha[pixelIndex(i, j, ts.width, 1)], 0.0f, 1.0f);
        float* p = &out[pixelIndex(fx, fy, figWidth, 3)];
        for (std::size_t c = 0; c < 3; ++c) p[c] = p[c] * (1.0f - a) + item.style.colour[c] * a;
      }
  }

  OIIO::ImageBuf buf_;
};

// ------------------------------------------------------------------------------------------- layout

struct PanelLayout {
  int x = 0, y = 0;                     // panel origin in the figure
  int left = 0, top = 0, right = 0, bottom = 0;  // plot frame, panel pixels (inclusive)
  Axis xAxis, yAxis;
};

struct Styles {
  TextStyle figureTitle, panelTitle, label, tick, legend;
  FontMetrics figureTitleM, panelTitleM, labelM, tickM, legendM;
};

Styles makeStyles(const Fonts& f) {
  Styles s;
  s.figureTitle = {kFigureTitleSize, &f.bold, kTitleText};
  s.panelTitle = {kPanelTitleSize, &f.bold, kTitleText};
  s.label = {kLabelSize, &f.regular, kLabelText};
  s.tick = {kTickSize, &f.regular, kTickText};
  s.legend = {kLegendSize, &f.regular, kLabelText};
  s.figureTitleM = fontMetrics(s.figureTitle);
  s.panelTitleM = fontMetrics(s.panelTitle);
  s.labelM = fontMetrics(s.label);
  s.tickM = fontMetrics(s.tick);
  s.legendM = fontMetrics(s.legend);
  return s;
}

// Maps data to panel pixels; NaN for points that cannot be drawn.
struct Mapping {
  const PanelLayout* layout;
  double px(double x) const { return layout->left + layout->xAxis.fraction(x) * (layout->right - layout->left); }
  double py(double y) const { return layout->bottom - layout->yAxis.fraction(y) * (layout->bottom - layout->top); }
};

// Runs of consecutive drawable points, in panel pixels.
std::vector<std::vector<std::pair<double, double>>> runsOf(const PlotSeries& s, const Mapping& map) {
  std::vector<std::vector<std::pair<double, double>>> runs(1);
  const std::size_t n = pointCount(s);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = map.px(s.x[i]), y = map.py(s.y[i]);
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(x) || !std::isfinite(y)) {
      if (!runs.back().empty()) runs.emplace_back();
      continue;
    }
    runs.back().emplace_back(x, y);
  }
  if (runs.back().empty()) runs.pop_back();
  return runs;
}

void drawLegend(Canvas& canvas, std::vector<TextItem>& texts, const PlotPanel& panel, const PanelLayout& L,
                const Mapping& map, const Styles& st, const OIIO::ROI& textClip) {
  std::vector<const PlotSeries*> entries;
  int textW = 0;
  for (const PlotSeries& s : panel.series)
    if (!s.label.empty()) {
      entries.push_back(&s);
      textW = std::max(textW, textWidth(s.label, st.legend));
    }
  if (entries.empty()) return;
  constexpr int pad = 6, sample = 24, gap = 6, inset = 6;
  const int rowH = std::max(st.legendM.ascent + st.legendM.descent + 2, 14);
  const int w = pad + sample + gap + textW + pad;
  const int h = pad + static_cast<int>(entries.size()) * rowH + pad - 2;

  // Pick the corner that hides the fewest points (ties: top right, top left, bottom right, bottom left).
  const int xs[2] = {L.right - inset - w, L.left + inset};
  const int ys[2] = {L.top + inset, L.bottom - inset - h};
  int bestX = xs[0], bestY = ys[0];
  std::size_t bestHidden = std::numeric_limits<std::size_t>::max();
  for (const int cy : ys)
    for (const int cx : xs) {
      std::size_t hidden = 0;
      for (const PlotSeries& s : panel.series)
        for (const auto& run : runsOf(s, map))
          for (std::size_t i = 0; i < run.size(); ++i) {
            auto inside = [&](double x, double y) { return x >= cx - 3 && x <= cx + w + 3 && y >= cy - 3 && y <= cy + h + 3; };
            hidden += inside(run[i].first, run[i].second) ? 1u : 0u;
            if (i > 0) hidden += inside(0.5 * (run[i].first + run[i - 1].first), 0.5 * (run[i].second + run[i - 1].second)) ? 1u : 0u;
          }
      if (hidden < bestHidden) {
        bestHidden = hidden;
        bestX = cx;
        bestY = cy;
      }
    }

  canvas.setClip(L.left + 1, L.top + 1, L.right - 1, L.bottom - 1);
  canvas.fillRect(bestX, bestY, bestX + w, bestY + h, kWhite);
  canvas.frameRect(bestX, bestY, bestX + w, bestY + h, kLegendBorder);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const PlotSeries& s = *entries[k];
    const int rowCentre = bestY + pad + static_cast<int>(k) * rowH + rowH / 2 - 1;
    const double x0 = bestX + pad, x1 = bestX + pad + sample;
    const Colour c = sanitised(s.colour);
    if (s.markers) {
      canvas.disc(0.5 * (x0 + x1) - 5.0, rowCentre, kMarkerRadius, c);
      canvas.disc(0.5 * (x0 + x1) + 5.0, rowCentre, kMarkerRadius, c);
    } else {
      canvas.polyline({{x0, rowCentre}, {x1, rowCentre}}, kLineWidth, s.dashed, c);
    }
    TextItem t{s.label, st.legend, L.x + bestX + pad + sample + gap, L.y + rowCentre + st.legendM.capHeight / 2,
               Align::Left, false, OIIO::ROI()};
    // Keep the label inside the legend box and the plot area.
    t.clip = OIIO::roi_intersection(textClip, OIIO::ROI(L.x + std::max(bestX, L.left + 1), L.x + std::min(bestX + w, L.right - 1),
                                                        L.y + std::max(bestY, L.top + 1), L.y + std::min(bestY + h, L.bottom - 1) + 1));
    texts.push_back(std::move(t));
  }
  canvas.clearClip();
}

fs::path temporaryPathFor(const fs::path& target) {
  return target.parent_path() /
         fmt::format(".{}.partial-{}{}", target.stem().string(), static_cast<long>(::getpid()), target.extension().string());
}

}  // namespace

void writeLinePlots(const std::string& path, const std::string& title, const std::vector<PlotPanel>& panels, int columns,
                    int panelWidth, int panelHeight) {
  if (columns < 1) throw std::invalid_argument(fmt::format("{}: plot grid needs at least one column (got {})", path, columns));
  if (panelWidth < kMinPanelWidth || panelHeight < kMinPanelHeight)
    throw std::invalid_argument(fmt::format("{}: plot panels must be at least {}x{} pixels (got {}x{})", path, kMinPanelWidth,
                                            kMinPanelHeight, panelWidth, panelHeight));
  if (path.empty()) throw std::runtime_error("cannot write a plot to an empty path");
  const Fonts& font = fonts(path);
  const Styles st = makeStyles(font);

  const int count = static_cast<int>(panels.size());
  const int cols = std::max(1, std::min(columns, count));
  const int rows = (count + cols - 1) / cols;
  const int titleBand = title.empty() ? 6 : 12 + st.figureTitleM.ascent + st.figureTitleM.descent + 6;
  const int width = cols * panelWidth, height = titleBand + rows * panelHeight;

  // Vertical layout is shared by all panels so that rows line up.
  bool anyTitle = false, anyXLabel = false;
  for (const PlotPanel& p : panels) {
    anyTitle = anyTitle || !p.title.empty();
    anyXLabel = anyXLabel || !p.xLabel.empty();
  }
  const int plotTop = anyTitle ? 8 + st.panelTitleM.ascent + st.panelTitleM.descent + 8 : 12;
  const int tickBaselineBelow = kTickLength + 3 + st.tickM.capHeight;  // below the plot's bottom edge
  const int xLabelBaselineBelow = tickBaselineBelow + st.tickM.descent + 6 + st.labelM.ascent;
  const int plotBottom = panelHeight - 1 - (anyXLabel ? xLabelBaselineBelow + st.labelM.descent : tickBaselineBelow + st.tickM.descent) - 8;

  std::vector<PanelLayout> layouts(panels.size());
  std::vector<DataRange> ranges(panels.size());
  for (std::size_t i = 0; i < panels.size(); ++i) {
    ranges[i] = dataRange(panels[i]);
    layouts[i].top = plotTop;
    layouts[i].bottom = plotBottom;
    layouts[i].yAxis = makeAxis(ranges[i].ylo, ranges[i].yhi, 0.05, plotBottom - plotTop, kPixelsPerYTick);
  }
  // The left margin fits the widest y tick label in the column, so that columns line up too.
  for (int c = 0; c < cols; ++c) {
    int tickW = 0;
    bool anyYLabel = false;
    for (std::size_t i = static_cast<std::size_t>(c); i < panels.size(); i += static_cast<std::size_t>(cols)) {
      anyYLabel = anyYLabel || !panels[i].yLabel.empty();
      for (const double t : layouts[i].yAxis.ticks) tickW = std::max(tickW, textWidth(tickLabel(t, layouts[i].yAxis.step), st.tick));
    }
    const int left = 6 + (anyYLabel ? st.labelM.ascent + st.labelM.descent + 6 : 0) + tickW + 4 + kTickLength;
    for (std::size_t i = static_cast<std::size_t>(c); i < panels.size(); i += static_cast<std::size_t>(cols)) {
      PanelLayout& L = layouts[i];
      L.x = c * panelWidth;
      L.y = titleBand + static_cast<int>(i / static_cast<std::size_t>(cols)) * panelHeight;
      L.left = left;
      L.right = panelWidth - 1 - kRightMargin;
      const double margin = ranges[i].anyMarkers ? 0.02 : 0.0;  // keep end dots off the frame
      L.xAxis = makeAxis(ranges[i].xlo, ranges[i].xhi, margin, L.right - L.left, kPixelsPerXTick);
    }
  }

  Figure figure(width, height);
  if (!title.empty())
    figure.draw(TextItem{title, st.figureTitle, width / 2, 12 + st.figureTitleM.ascent, Align::Centre, false, figure.buffer().roi()}, path);

  for (std::size_t i = 0; i < panels.size(); ++i) {
    const PlotPanel& panel = panels[i];
    const PanelLayout& L = layouts[i];
    const Mapping map{&L};
    const OIIO::ROI panelRoi(L.x, L.x + panelWidth, L.y, L.y + panelHeight, 0, 1, 0, 3);
    std::vector<TextItem> texts;
    Canvas canvas(panelWidth, panelHeight);

    // Grid and ticks.
    for (const double t : L.xAxis.ticks) {
      const int x = static_cast<int>(std::lround(map.px(t)));
      if (x < L.left || x > L.right) continue;
      canvas.fillRect(x, L.top + 1, x, L.bottom - 1, kGridColour);
      canvas.fillRect(x, L.bottom + 1, x, L.bottom + kTickLength, kFrameColour);
      texts.push_back({tickLabel(t, L.xAxis.step), st.tick, L.x + x, L.y + L.bottom + tickBaselineBelow, Align::Centre, false, panelRoi});
    }
    for (const double t : L.yAxis.ticks) {
      const int y = static_cast<int>(std::lround(map.py(t)));
      if (y < L.top || y > L.bottom) continue;
      canvas.fillRect(L.left + 1, y, L.right - 1, y, kGridColour);
      canvas.fillRect(L.left - kTickLength, y, L.left - 1, y, kFrameColour);
      texts.push_back({tickLabel(t, L.yAxis.step), st.tick, L.x + L.left - kTickLength - 4, L.y + y + (st.tickM.capHeight + 1) / 2,
                       Align::Right, false, panelRoi});
    }

    // Data, clipped to the inside of the frame.
    canvas.setClip(L.left + 1, L.top + 1, L.right - 1, L.bottom - 1);
    for (const PlotSeries& s : panel.series) {
      const Colour c = sanitised(s.colour);
      for (const auto& run : runsOf(s, map)) {
        if (s.markers) {
          for (const auto& [x, y] : run) canvas.disc(x, y, kMarkerRadius, c);
        } else {
          canvas.polyline(run, kLineWidth, s.dashed, c);
        }
      }
    }
    canvas.clearClip();
    canvas.frameRect(L.left, L.top, L.right, L.bottom, kFrameColour);
    drawLegend(canvas, texts, panel, L, map, st, panelRoi);

    // Titles and axis labels.
    const int plotCentreX = L.x + (L.left + L.right) / 2, plotCentreY = L.y + (L.top + L.bottom) / 2;
    if (!panel.title.empty())
      texts.push_back({panel.title, st.panelTitle, plotCentreX, L.y + 8 + st.panelTitleM.ascent, Align::Centre, false, panelRoi});
    if (!panel.xLabel.empty())
      texts.push_back({panel.xLabel, st.label, plotCentreX, L.y + L.bottom + xLabelBaselineBelow, Align::Centre, false, panelRoi});
    if (!panel.yLabel.empty()) texts.push_back({panel.yLabel, st.label, L.x + 6, plotCentreY, Align::Left, true, panelRoi});

    figure.place(canvas, L.x, L.y);
    for (const TextItem& t : texts) figure.draw(t, path);
  }

  // Write next to the target and move into place, so that readers never see a partial file.
  const fs::path target(path);
  const fs::path temporary = temporaryPathFor(target);
  OIIO::ImageBuf& buf = figure.buffer();
  buf.specmod().attribute("oiio:ColorSpace", "sRGB");
  std::error_code ec;
  if (!buf.write(temporary.string(), OIIO::TypeDesc::UINT8)) {
    std::string why = buf.geterror();
    if (why.empty()) why = OIIO::geterror();
    fs::remove(temporary, ec);
    throw std::runtime_error(path + ": cannot write plot image: " + (why.empty() ? std::string("unknown error") : why));
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(temporary, ec);
    throw std::runtime_error(path + ": cannot move the finished plot image into place: " + why);
  }
}

}  // namespace hashire::tools
