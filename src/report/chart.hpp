// Figures of the reproduction report, drawn with Cairo: one drawing goes to a PNG (image
// surface, anti-aliased) and to an SVG (vector), and the numbers it draws go to a CSV beside
// them, so a reader can re-plot them in any tool. Text is DejaVu Sans through Cairo's toy font
// API (fontconfig); every string is measured (cairo_text_extents) before it is placed, and the
// layout sizes the margins from those measures: the title and category labels wrap at word
// boundaries, the legend sits under the x axis in as many rows as it needs. Every drawn string's
// box is returned so that a test can check that all text lies inside the image.
//
// Two kinds of chart:
//   DotChart   categories on x; per category, each layer draws either its points (a strip of
//              individual values, e.g. survival times or one value per seed) or one estimate
//              with its 95 % interval (ours filled, the paper's hollow);
//   LineChart  series of (x, y) over a common x axis (E and E_P of a run).
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace animat::report {

struct Rgb {
  double r = 0, g = 0, b = 0;  // 0..1
};

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

struct Mark {
  int group = 0;
  double value = 0;
  double lo = kNone, hi = kNone;  // interval (NaN: none)
};

struct Layer {
  enum class Style { Points, Estimate, Reference };
  std::string label;  // legend text
  Style style = Style::Estimate;
  Rgb color;
  std::vector<Mark> marks;
};

struct DotChart {
  std::string title, ylabel;
  std::vector<std::string> groups;
  std::vector<Layer> layers;
  double ymin = kNone, ymax = kNone;  // NaN: from the data
};

struct Line {
  std::string label;
  Rgb color;
  std::vector<double> x, y;
};

struct LineChart {
  std::string title, xlabel, ylabel;
  std::vector<Line> lines;
  double ymin = kNone, ymax = kNone;
};

struct TextBox {
  std::string text;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // image pixels, y down
};

constexpr int kWidth = 900, kHeight = 540;

// Draws into a PNG-sized image and returns every string's box (for tests and for the layout).
std::vector<TextBox> layout_text(const DotChart& c);
std::vector<TextBox> layout_text(const LineChart& c);

// The CSV of exactly what the chart draws: DotChart "group,layer,style,value,lo,hi" (one line
// per mark); LineChart "series,x,y".
std::string chart_csv(const DotChart& c);
std::string chart_csv(const LineChart& c);

// Writes dir/stem.png, dir/stem.svg and dir/stem.csv (each complete or absent).
void write_figure(const std::string& dir, const std::string& stem, const DotChart& c);
void write_figure(const std::string& dir, const std::string& stem, const LineChart& c);

}  // namespace animat::report
