// Small PNG charts for the reproduction report (no GL): a raster canvas with lines, filled
// rectangles and stb_easy_font text, and three chart kinds built on it. Written through
// AtomicFile (complete or absent).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace animat::sim {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

class Canvas {
 public:
  Canvas(int w, int h, Rgb background = {255, 255, 255});
  void fill_rect(double x0, double y0, double x1, double y1, Rgb c);
  void line(double x0, double y0, double x1, double y1, Rgb c, double width = 1.0);
  void text(double x, double y, const std::string& s, Rgb c, int scale = 1);  // top-left anchor
  static double text_width(const std::string& s, int scale = 1);
  void write_png(const std::string& path) const;
  int width() const { return w_; }
  int height() const { return h_; }
  Rgb at(int x, int y) const;

 private:
  void put(int x, int y, Rgb c);
  int w_, h_;
  std::vector<std::uint8_t> rgb_;
};

struct Series {
  std::string label;
  std::vector<double> x, y;
  Rgb color;
};

// Line chart of series over a common x axis, with axes, ticks, title and legend.
void line_chart(const std::string& path, const std::string& title, const std::string& xlabel,
                const std::string& ylabel, const std::vector<Series>& series, double ymin, double ymax);

// One column of points per group (a strip plot), with the group's median as a bar; `ref` are
// reference medians drawn as dashed marks (the paper's), NaN for none.
void strip_chart(const std::string& path, const std::string& title, const std::string& ylabel,
                 const std::vector<std::string>& groups, const std::vector<std::vector<double>>& values,
                 const std::vector<double>& ref_medians);

// Grouped bars: per category, one bar per series (e.g. paper, ours), values in [0, 1].
void bar_chart(const std::string& path, const std::string& title, const std::string& ylabel,
               const std::vector<std::string>& categories, const std::vector<Series>& series);

}  // namespace animat::sim
