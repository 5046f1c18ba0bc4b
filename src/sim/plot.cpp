#include "sim/plot.hpp"

#include <stb_easy_font.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/csv.hpp"
#include "core/errors.hpp"

namespace animat::sim {

Canvas::Canvas(int w, int h, Rgb bg) : w_(w), h_(h), rgb_(static_cast<std::size_t>(w) * h * 3) {
  for (std::size_t i = 0; i < rgb_.size(); i += 3) rgb_[i] = bg.r, rgb_[i + 1] = bg.g, rgb_[i + 2] = bg.b;
}

void Canvas::put(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
  std::uint8_t* p = &rgb_[(static_cast<std::size_t>(y) * w_ + x) * 3];
  p[0] = c.r, p[1] = c.g, p[2] = c.b;
}

Rgb Canvas::at(int x, int y) const {
  const std::uint8_t* p = &rgb_[(static_cast<std::size_t>(y) * w_ + x) * 3];
  return {p[0], p[1], p[2]};
}

void Canvas::fill_rect(double x0, double y0, double x1, double y1, Rgb c) {
  const int a = static_cast<int>(std::floor(std::min(x0, x1))), b = static_cast<int>(std::ceil(std::max(x0, x1)));
  const int d = static_cast<int>(std::floor(std::min(y0, y1))), e = static_cast<int>(std::ceil(std::max(y0, y1)));
  for (int y = d; y < e; ++y)
    for (int x = a; x < b; ++x) put(x, y, c);
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb c, double width) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int n = std::max(1, static_cast<int>(std::ceil(len * 2)));
  const double r = width / 2;
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n, x = x0 + t * (x1 - x0), y = y0 + t * (y1 - y0);
    fill_rect(x - r, y - r, x + r, y + r, c);
  }
}

void Canvas::text(double x, double y, const std::string& s, Rgb c, int scale) {
  static char buffer[99999];
  std::string copy = s;
  const int quads = stb_easy_font_print(0, 0, copy.data(), nullptr, buffer, sizeof buffer);
  const float* v = reinterpret_cast<const float*>(buffer);  // 4 vertices x (x, y, z, color) per quad
  for (int q = 0; q < quads; ++q) {
    const float* qv = v + q * 16;
    fill_rect(x + qv[0] * scale, y + qv[1] * scale, x + qv[8] * scale, y + qv[9] * scale, c);
  }
}

double Canvas::text_width(const std::string& s, int scale) {
  std::string copy = s;
  return stb_easy_font_width(copy.data()) * scale;
}

void Canvas::write_png(const std::string& path) const {
  std::string bytes;
  auto sink = [](void* ctx, void* data, int size) { static_cast<std::string*>(ctx)->append(static_cast<char*>(data), size); };
  if (!stbi_write_png_to_func(sink, &bytes, w_, h_, 3, rgb_.data(), w_ * 3)) throw InputError(path, "PNG encoding failed");
  AtomicFile f(path);
  f.write(bytes);
  f.commit();
}

namespace {

const Rgb kAxis{40, 40, 40}, kGrid{225, 225, 225};

std::string tick_label(double v) {
  std::ostringstream s;
  if (std::abs(v) >= 1000 || v == std::floor(v)) s << static_cast<long>(std::lround(v));
  else s.precision(2), s << v;
  return s.str();
}

// A "nice" tick step for a range.
double nice_step(double range, int target) {
  const double raw = range / target, mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

struct Frame {
  double l = 80, r = 30, t = 50, b = 60;
  int w = 900, h = 500;
  double xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  double px(double x) const { return l + (x - xmin) / (xmax - xmin) * (w - l - r); }
  double py(double y) const { return h - b - (y - ymin) / (ymax - ymin) * (h - t - b); }
};

void axes(Canvas& c, const Frame& f, const std::string& title, const std::string& xlabel, const std::string& ylabel,
          bool xticks) {
  const double ys = nice_step(f.ymax - f.ymin, 5);
  for (double y = std::ceil(f.ymin / ys) * ys; y <= f.ymax + 1e-9; y += ys) {
    c.line(f.l, f.py(y), f.w - f.r, f.py(y), kGrid);
    const std::string s = tick_label(y);
    c.text(f.l - 8 - Canvas::text_width(s, 2), f.py(y) - 7, s, kAxis, 2);
  }
  if (xticks) {
    const double xs = nice_step(f.xmax - f.xmin, 8);
    for (double x = std::ceil(f.xmin / xs) * xs; x <= f.xmax + 1e-9; x += xs) {
      c.line(f.px(x), f.h - f.b, f.px(x), f.h - f.b + 5, kAxis);
      const std::string s = tick_label(x);
      c.text(f.px(x) - Canvas::text_width(s, 2) / 2, f.h - f.b + 9, s, kAxis, 2);
    }
  }
  c.line(f.l, f.t, f.l, f.h - f.b, kAxis, 2);
  c.line(f.l, f.h - f.b, f.w - f.r, f.h - f.b, kAxis, 2);
  c.text(f.l, 14, title, kAxis, 2);
  if (!xlabel.empty()) c.text((f.l + f.w - f.r) / 2 - Canvas::text_width(xlabel, 2) / 2, f.h - 26, xlabel, kAxis, 2);
  c.text(8, f.t - 26, ylabel, kAxis, 2);
}

}  // namespace

void line_chart(const std::string& path, const std::string& title, const std::string& xlabel, const std::string& ylabel,
                const std::vector<Series>& series, double ymin, double ymax) {
  Frame f;
  f.ymin = ymin, f.ymax = ymax, f.xmin = 0, f.xmax = 1;
  for (const auto& s : series)
    if (!s.x.empty()) f.xmax = std::max(f.xmax, *std::max_element(s.x.begin(), s.x.end()));
  Canvas c(f.w, f.h);
  axes(c, f, title, xlabel, ylabel, true);
  double lx = f.w - f.r - 200;
  for (const auto& s : series) {
    for (std::size_t i = 1; i < s.x.size(); ++i) c.line(f.px(s.x[i - 1]), f.py(s.y[i - 1]), f.px(s.x[i]), f.py(s.y[i]), s.color, 2);
    c.fill_rect(lx, f.t + 4, lx + 20, f.t + 14, s.color);
    c.text(lx + 26, f.t + 2, s.label, kAxis, 2);
    lx -= 40 + Canvas::text_width(s.label, 2);
  }
  c.write_png(path);
}

void strip_chart(const std::string& path, const std::string& title, const std::string& ylabel,
                 const std::vector<std::string>& groups, const std::vector<std::vector<double>>& values,
                 const std::vector<double>& ref) {
  Frame f;
  f.xmin = 0, f.xmax = static_cast<double>(groups.size());
  f.ymin = 0, f.ymax = 1;
  for (const auto& v : values)
    for (double x : v) f.ymax = std::max(f.ymax, x * 1.05);
  for (double r : ref)
    if (std::isfinite(r)) f.ymax = std::max(f.ymax, r * 1.05);
  Canvas c(f.w, f.h);
  axes(c, f, title, "", ylabel, false);
  const Rgb dot{31, 119, 180}, med{214, 39, 40}, paper{80, 80, 80};
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const double cx = f.px(g + 0.5);
    std::vector<double> v = values[g];
    std::sort(v.begin(), v.end());
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double jitter = (static_cast<double>(i % 7) - 3) * 6;
      c.fill_rect(cx + jitter - 4, f.py(v[i]) - 4, cx + jitter + 4, f.py(v[i]) + 4, dot);
    }
    if (!v.empty()) {
      const double m = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
      c.line(cx - 60, f.py(m), cx + 60, f.py(m), med, 3);
    }
    if (g < ref.size() && std::isfinite(ref[g]))
      for (double x = cx - 60; x < cx + 60; x += 12) c.line(x, f.py(ref[g]), x + 6, f.py(ref[g]), paper, 3);
    c.text(cx - Canvas::text_width(groups[g], 2) / 2, f.h - f.b + 12, groups[g], kAxis, 2);
  }
  c.text(f.w - 360, f.t + 2, "red: our median  grey dashes: paper's", kAxis, 2);
  c.write_png(path);
}

void bar_chart(const std::string& path, const std::string& title, const std::string& ylabel,
               const std::vector<std::string>& categories, const std::vector<Series>& series) {
  Frame f;
  f.xmin = 0, f.xmax = static_cast<double>(categories.size());
  f.ymin = 0, f.ymax = 1;
  Canvas c(f.w, f.h);
  axes(c, f, title, "", ylabel, false);
  const double group_w = f.px(1) - f.px(0), bar_w = group_w * 0.7 / std::max<std::size_t>(1, series.size());
  for (std::size_t k = 0; k < categories.size(); ++k) {
    const double x0 = f.px(static_cast<double>(k)) + group_w * 0.15;
    for (std::size_t s = 0; s < series.size(); ++s) {
      if (k >= series[s].y.size() || !std::isfinite(series[s].y[k])) continue;
      c.fill_rect(x0 + s * bar_w, f.py(series[s].y[k]), x0 + (s + 1) * bar_w - 2, f.py(0), series[s].color);
    }
    const double cx = f.px(k + 0.5);
    c.text(cx - Canvas::text_width(categories[k], 2) / 2, f.h - f.b + 12, categories[k], kAxis, 2);
  }
  double lx = f.w - f.r - 120;
  for (const auto& s : series) {
    c.fill_rect(lx, f.t + 4, lx + 20, f.t + 14, s.color);
    c.text(lx + 26, f.t + 2, s.label, kAxis, 2);
    lx -= 50 + Canvas::text_width(s.label, 2);
  }
  c.write_png(path);
}

}  // namespace animat::sim
