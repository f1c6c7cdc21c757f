#pragma once
// Line plots for reports (`fit`, `sweep`, `analyze`): a grid of panels, each with axes, "nice" ticks,
// a title, axis labels and a legend, drawn with cairo as a PNG and, beside it, the same as an SVG.

#include <array>
#include <string>
#include <vector>

namespace hashire::sequence {

struct PlotSeries {
  std::vector<double> x, y;                       // same length; NaN y values break the line
  std::array<float, 3> colour{0.1f, 0.3f, 0.8f};  // linear 0..1 RGB
  bool dashed = false;
  bool markers = false;  // small dots at each point (for measured samples)
  std::string label;     // shown in the legend when not empty
};
// A series with `markers` is drawn as dots only (no connecting line, `dashed` is ignored); to get a
// line through the dots as well, add the same data a second time without markers and without a label.
// Points whose x or y is not finite are skipped and break the line; extra values in the longer of x and
// y are ignored.

struct PlotPanel {
  std::string title, xLabel, yLabel;
  std::vector<PlotSeries> series;
};

// Writes a grid of panels (`columns` per row) with a title on top to `path` (PNG) and to the same
// name with .svg: each panel has axes with "nice" tick values (1, 2, 5 × 10^n steps) and labelled
// ticks, its title, axis labels and a legend. Each file is written whole or not at all (AtomicFile).
// Throws std::runtime_error (with the path) if a file cannot be written, and std::invalid_argument
// for columns < 1 or panels smaller than 160 × 120 pixels. Colours are linear, written as sRGB.
void writeLinePlots(const std::string& path, const std::string& title, const std::vector<PlotPanel>& panels, int columns, int panelWidth = 480,
                    int panelHeight = 300);

}  // namespace hashire::sequence
