#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "render/image.h"

namespace rehab::render {

// A small figure model drawn with cairo, to PNG and SVG: a grid of panels,
// each with lines, shaded bands, reference lines or grouped bars, axes with
// ticks, unit-labelled axis titles and a legend above the plot area.

struct LineSeries {
  std::string label;           // empty: not in the legend
  std::vector<double> x, y;
  Rgb colour;
  double width_pt = 1.1;
  bool dashed = false;
};

// A shaded region between two curves over the same x.
struct BandSeries {
  std::string label;
  std::vector<double> x, lower, upper;
  Rgb colour;
  double alpha = 0.25;
};

struct ReferenceLine {
  std::string label;
  double y = 0.0;
  Rgb colour{0.4, 0.4, 0.4};
  bool dashed = true;
};

// Grouped bars: one group per category along x, one bar per series in each
// group; a bar is value[series][category], with an optional whisker from
// low to high (e.g. the range over repeated runs). NaN: no bar.
struct BarGroups {
  std::vector<std::string> categories;
  std::vector<std::string> series;
  std::vector<Rgb> colours;
  std::vector<std::vector<double>> value, low, high;
};

struct Panel {
  std::string title;
  std::string x_label;  // with unit, e.g. "time [s]"
  std::string y_label;
  std::vector<BandSeries> bands;
  std::vector<LineSeries> lines;
  std::vector<ReferenceLine> reference_lines;
  BarGroups bars;       // used when it has categories (then x is categorical)
  bool y_from_zero = false;  // include 0 in the y range
  bool bar_legend = true;    // list the bar series in the legend
};

struct Figure {
  double width_pt = 468.0;   // 6.5 in: a paper's text width
  double height_pt = 300.0;
  int rows = 1;
  int columns = 1;
  std::vector<Panel> panels;  // row by row
};

// PNG at `scale` device pixels per point (2: about 144 dpi).
std::vector<std::uint8_t> figurePng(const Figure& figure, double scale = 2.0);
std::string figureSvg(const Figure& figure);

}  // namespace rehab::render
