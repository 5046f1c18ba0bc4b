#include "report/chart.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <sstream>

#include "core/angles.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"

namespace animat::report {
namespace {

constexpr double kPad = 14, kTitleSize = 18, kLabelSize = 14, kTickSize = 12;
const Rgb kInk{0.15, 0.15, 0.15}, kGrid{0.88, 0.88, 0.88};

// Measured text on a cairo context; every string drawn is recorded as a box.
class Painter {
 public:
  Painter(cairo_t* cr, std::vector<TextBox>* boxes) : cr_(cr), boxes_(boxes) {}
  cairo_t* cr() const { return cr_; }
  void font(double size, bool bold = false) {
    cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, size);
  }
  double width(const std::string& s) const {
    cairo_text_extents_t e;
    cairo_text_extents(cr_, s.c_str(), &e);
    return e.x_advance;
  }
  double line_height() const {
    cairo_font_extents_t f;
    cairo_font_extents(cr_, &f);
    return f.ascent + f.descent;
  }
  // Draws s with its top at y; align -1 left of x, 0 centred on x, +1 right of x.
  void text(const std::string& s, double x, double y, int align, const Rgb& c = kInk) {
    cairo_font_extents_t f;
    cairo_font_extents(cr_, &f);
    const double w = width(s), x0 = x - (align + 1) * w / 2;
    set(c);
    cairo_move_to(cr_, x0, y + f.ascent);
    cairo_show_text(cr_, s.c_str());
    boxes_->push_back({s, x0, y, x0 + w, y + f.ascent + f.descent});
  }
  // Draws s turned 90 degrees anticlockwise, centred on (cx, cy).
  void text_up(const std::string& s, double cx, double cy) {
    cairo_font_extents_t f;
    cairo_font_extents(cr_, &f);
    const double w = width(s), h = f.ascent + f.descent;
    set(kInk);
    cairo_save(cr_);
    cairo_translate(cr_, cx - h / 2 + f.ascent, cy + w / 2);
    cairo_rotate(cr_, -kPi / 2);
    cairo_move_to(cr_, 0, 0);
    cairo_show_text(cr_, s.c_str());
    cairo_restore(cr_);
    boxes_->push_back({s, cx - h / 2, cy - w / 2, cx + h / 2, cy + w / 2});
  }
  void set(const Rgb& c, double alpha = 1) const { cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha); }

 private:
  cairo_t* cr_;
  std::vector<TextBox>* boxes_;
};

// Greedy word wrap to max_w at the current font; a word longer than a line stands alone.
std::vector<std::string> wrap(const Painter& p, const std::string& s, double max_w) {
  std::vector<std::string> lines;
  std::istringstream in(s);
  std::string word, line;
  while (in >> word) {
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && p.width(candidate) > max_w) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

struct Axis {
  double lo = 0, hi = 1;
  std::vector<double> ticks;
  double step = 0.2;
};

// Ticks at 1, 2 or 5 x 10^k covering [lo, hi], about six of them.
Axis nice_axis(double lo, double hi) {
  if (!(hi > lo)) hi = lo + 1;
  const double raw = (hi - lo) / 6, mag = std::pow(10, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  Axis a;
  a.step = step;
  a.lo = std::floor(lo / step + 1e-9) * step;
  a.hi = std::ceil(hi / step - 1e-9) * step;
  for (double t = a.lo; t <= a.hi + step * 1e-6; t += step) a.ticks.push_back(std::abs(t) < step * 1e-9 ? 0 : t);
  return a;
}

std::string tick_label(double v, double step) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  s << v;
  return s.str();
}

// Data range of y values with a little headroom; fixed bounds win.
Axis y_axis(double lo, double hi, double fixed_lo, double fixed_hi) {
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  const double margin = (hi - lo) * 0.05;
  return nice_axis(std::isnan(fixed_lo) ? lo - margin : fixed_lo, std::isnan(fixed_hi) ? hi + margin : fixed_hi);
}

struct LegendItem {
  std::string label;
  Rgb color;
  int symbol;  // 0 line, 1 point, 2 estimate, 3 reference
};

void draw_symbol(cairo_t* cr, int symbol, double x, double y, const Rgb& c);

// The legend in rows under everything else; returns its height (dry = measure only).
double legend(Painter& p, const std::vector<LegendItem>& items, double top, bool dry) {
  p.font(kLabelSize);
  const double avail = kWidth - 2 * kPad, h = p.line_height() + 6;
  double x = kPad, y = top;
  for (const auto& it : items) {
    const double w = 26 + p.width(it.label) + 18;
    if (x > kPad && x + w > kPad + avail) x = kPad, y += h;
    if (!dry) {
      draw_symbol(p.cr(), it.symbol, x + 10, y + h / 2 - 3, it.color);
      p.text(it.label, x + 26, y, -1);
    }
    x += w;
  }
  return items.empty() ? 0 : y - top + h;
}

// Title, y axis with ticks and grid, legend: the frame common to both charts. `xlabels` sizes the
// space under the plot (its height in pixels, given the plot's left and right edges).
struct Plot {
  double l = 0, t = 0, r = 0, b = 0;
  Axis y;
  double py(double v) const { return b - (v - y.lo) / (y.hi - y.lo) * (b - t); }
};

Plot frame(Painter& p, const std::string& title, const std::string& ylabel, const Axis& y,
           const std::vector<LegendItem>& items, const std::function<double(double, double)>& xlabels_height) {
  cairo_set_source_rgb(p.cr(), 1, 1, 1);
  cairo_paint(p.cr());
  Plot f;
  f.y = y;
  p.font(kTitleSize, true);
  double top = kPad;
  for (const auto& line : wrap(p, title, kWidth - 2 * kPad)) {
    p.text(line, kWidth / 2.0, top, 0);
    top += p.line_height() + 2;
  }
  f.t = top + 10;
  p.font(kTickSize);
  double tick_w = 0;
  for (double v : y.ticks) tick_w = std::max(tick_w, p.width(tick_label(v, y.step)));
  p.font(kLabelSize);
  const double ylabel_w = ylabel.empty() ? 0 : p.line_height() + 8;
  f.l = kPad + ylabel_w + tick_w + 8;
  f.r = kWidth - kPad - 10;
  const double legend_h = legend(p, items, 0, true);
  f.b = kHeight - kPad - legend_h - xlabels_height(f.l, f.r) - 8;
  legend(p, items, f.b + xlabels_height(f.l, f.r) + 8, false);
  // Grid and ticks.
  p.font(kTickSize);
  cairo_set_line_width(p.cr(), 1);
  for (double v : y.ticks) {
    const double yy = f.py(v);
    p.set(kGrid);
    cairo_move_to(p.cr(), f.l, yy);
    cairo_line_to(p.cr(), f.r, yy);
    cairo_stroke(p.cr());
    p.text(tick_label(v, y.step), f.l - 6, yy - p.line_height() / 2, 1);
  }
  p.set(kInk);
  cairo_rectangle(p.cr(), f.l, f.t, f.r - f.l, f.b - f.t);
  cairo_stroke(p.cr());
  if (!ylabel.empty()) {
    p.font(kLabelSize);
    p.text_up(ylabel, kPad + p.line_height() / 2, (f.t + f.b) / 2);
  }
  return f;
}

void draw_symbol(cairo_t* cr, int symbol, double x, double y, const Rgb& c) {
  cairo_save(cr);
  cairo_set_source_rgba(cr, c.r, c.g, c.b, symbol == 1 ? 0.6 : 1.0);
  cairo_set_line_width(cr, symbol == 0 ? 2.5 : 1.6);
  if (symbol == 0) {
    cairo_move_to(cr, x - 9, y);
    cairo_line_to(cr, x + 9, y);
    cairo_stroke(cr);
  } else if (symbol == 3) {  // hollow diamond
    cairo_move_to(cr, x, y - 6);
    cairo_line_to(cr, x + 6, y);
    cairo_line_to(cr, x, y + 6);
    cairo_line_to(cr, x - 6, y);
    cairo_close_path(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_stroke(cr);
  } else {
    cairo_arc(cr, x, y, symbol == 1 ? 3.5 : 5.5, 0, kTwoPi);
    cairo_fill(cr);
  }
  cairo_restore(cr);
}

void error_bar(cairo_t* cr, double x, double y0, double y1, const Rgb& c, bool dashed) {
  cairo_save(cr);
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
  cairo_set_line_width(cr, 1.6);
  if (dashed) {
    const double d[] = {4, 3};
    cairo_set_dash(cr, d, 2, 0);
  }
  cairo_move_to(cr, x, y0);
  cairo_line_to(cr, x, y1);
  for (double y : {y0, y1}) {
    cairo_move_to(cr, x - 5, y);
    cairo_line_to(cr, x + 5, y);
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

// Marks and lines are clipped to the plot, widened by a marker's radius so that a share of 0
// or 1 shows its whole marker.
void clip_to(cairo_t* cr, const Plot& f) {
  cairo_save(cr);
  cairo_rectangle(cr, f.l - 8, f.t - 8, f.r - f.l + 16, f.b - f.t + 16);
  cairo_clip(cr);
}

int symbol_of(Layer::Style s) { return s == Layer::Style::Points ? 1 : s == Layer::Style::Estimate ? 2 : 3; }

std::vector<TextBox> draw(cairo_t* cr, const DotChart& c) {
  std::vector<TextBox> boxes;
  Painter p(cr, &boxes);
  double lo = INFINITY, hi = -INFINITY;
  std::vector<LegendItem> items;
  for (const auto& l : c.layers) {
    items.push_back({l.label, l.color, symbol_of(l.style)});
    for (const auto& m : l.marks)
      for (double v : {m.value, m.lo, m.hi})
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  const int n = std::max<int>(1, static_cast<int>(c.groups.size()));
  std::vector<std::vector<std::string>> wrapped;
  auto xlabels = [&](double l, double r) {
    p.font(kLabelSize);
    wrapped.clear();
    std::size_t lines = 1;
    for (const auto& g : c.groups) {
      wrapped.push_back(wrap(p, g, (r - l) / n - 8));
      lines = std::max(lines, wrapped.back().size());
    }
    return lines * (p.line_height() + 1) + 8;
  };
  const Plot f = frame(p, c.title, c.ylabel, y_axis(lo, hi, c.ymin, c.ymax), items, xlabels);
  xlabels(f.l, f.r);
  const double slot = (f.r - f.l) / n;
  p.font(kLabelSize);
  for (int g = 0; g < static_cast<int>(wrapped.size()); ++g) {
    double y = f.b + 6;
    for (const auto& line : wrapped[g]) {
      const double cx = std::clamp(f.l + slot * (g + 0.5), kPad + p.width(line) / 2, kWidth - kPad - p.width(line) / 2);
      p.text(line, cx, y, 0);
      y += p.line_height() + 1;
    }
  }
  clip_to(cr, f);
  const int L = static_cast<int>(c.layers.size());
  const double step = std::min(slot * 0.8 / std::max(1, L), 48.0);
  for (int i = 0; i < L; ++i) {
    const Layer& layer = c.layers[i];
    std::vector<int> seen(n, 0);
    for (const auto& m : layer.marks) {
      if (m.group < 0 || m.group >= n || !std::isfinite(m.value)) continue;
      double x = f.l + slot * (m.group + 0.5) + (i - (L - 1) / 2.0) * step;
      if (layer.style == Layer::Style::Points) {  // deterministic jitter (golden-ratio sequence)
        const double u = std::fmod(0.618034 * seen[m.group]++, 1.0) - 0.5;
        x += u * step * 0.7;
      }
      if (std::isfinite(m.lo) && std::isfinite(m.hi))
        error_bar(cr, x, f.py(m.lo), f.py(m.hi), layer.color, layer.style == Layer::Style::Reference);
      draw_symbol(cr, symbol_of(layer.style), x, f.py(m.value), layer.color);
    }
  }
  cairo_restore(cr);
  return boxes;
}

std::vector<TextBox> draw(cairo_t* cr, const LineChart& c) {
  std::vector<TextBox> boxes;
  Painter p(cr, &boxes);
  double lo = INFINITY, hi = -INFINITY, x0 = INFINITY, x1 = -INFINITY;
  std::vector<LegendItem> items;
  for (const auto& l : c.lines) {
    items.push_back({l.label, l.color, 0});
    for (double v : l.y) lo = std::min(lo, v), hi = std::max(hi, v);
    for (double v : l.x) x0 = std::min(x0, v), x1 = std::max(x1, v);
  }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1;
  const Axis x = nice_axis(x0, x1);
  auto xlabels = [&](double, double) {
    p.font(kTickSize);
    const double tick_h = p.line_height();
    p.font(kLabelSize);
    return tick_h + 6 + (c.xlabel.empty() ? 0 : p.line_height() + 6);
  };
  const Plot f = frame(p, c.title, c.ylabel, y_axis(lo, hi, c.ymin, c.ymax), items, xlabels);
  auto px = [&](double v) { return f.l + (v - x.lo) / (x.hi - x.lo) * (f.r - f.l); };
  p.font(kTickSize);
  for (double v : x.ticks) p.text(tick_label(v, x.step), std::clamp(px(v), f.l, kWidth - kPad - 20), f.b + 5, 0);
  const double tick_h = p.line_height();
  if (!c.xlabel.empty()) {
    p.font(kLabelSize);
    p.text(c.xlabel, (f.l + f.r) / 2, f.b + 5 + tick_h + 6, 0);
  }
  clip_to(cr, f);
  cairo_set_line_width(cr, 2);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const auto& l : c.lines) {
    p.set(l.color);
    for (std::size_t i = 0; i < l.x.size() && i < l.y.size(); ++i)
      (i == 0 ? cairo_move_to : cairo_line_to)(cr, px(l.x[i]), f.py(l.y[i]));
    cairo_stroke(cr);
  }
  cairo_restore(cr);
  return boxes;
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

template <class Chart>
std::vector<TextBox> on_image(const Chart& c, std::string* png) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, kWidth, kHeight);
  cairo_t* cr = cairo_create(s);
  auto boxes = draw(cr, c);
  cairo_destroy(cr);
  const cairo_status_t st = png ? cairo_surface_write_to_png_stream(s, append, png) : CAIRO_STATUS_SUCCESS;
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) throw InputError("figure", std::string("cairo cannot encode the PNG: ") + cairo_status_to_string(st));
  return boxes;
}

template <class Chart>
std::string svg(const Chart& c) {
  std::string out;
  cairo_surface_t* s = cairo_svg_surface_create_for_stream(append, &out, kWidth, kHeight);
  cairo_t* cr = cairo_create(s);
  draw(cr, c);
  cairo_destroy(cr);
  cairo_surface_finish(s);
  const cairo_status_t st = cairo_surface_status(s);
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) throw InputError("figure", std::string("cairo cannot write the SVG: ") + cairo_status_to_string(st));
  return out;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "";
  std::string s;
  append_double(s, v);
  return s;
}

std::string csv_field(std::string s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

template <class Chart>
void write_all(const std::string& dir, const std::string& stem, const Chart& c) {
  const std::filesystem::path base = std::filesystem::path(dir) / stem;
  std::error_code ec;
  std::filesystem::create_directories(base.parent_path(), ec);
  std::string png;
  on_image(c, &png);
  const std::string vector = svg(c), table = chart_csv(c);
  AtomicFile a(base.string() + ".png"), b(base.string() + ".svg"), d(base.string() + ".csv");
  a.write(png);
  b.write(vector);
  d.write(table);
  a.commit();
  b.commit();
  d.commit();
}

}  // namespace

std::vector<TextBox> layout_text(const DotChart& c) { return on_image(c, nullptr); }
std::vector<TextBox> layout_text(const LineChart& c) { return on_image(c, nullptr); }

std::string chart_csv(const DotChart& c) {
  std::string out = "group,layer,style,value,lo,hi\n";
  for (const auto& l : c.layers)
    for (const auto& m : l.marks) {
      if (m.group < 0 || m.group >= static_cast<int>(c.groups.size()) || !std::isfinite(m.value)) continue;
      const char* style = l.style == Layer::Style::Points ? "point" : l.style == Layer::Style::Estimate ? "estimate" : "reference";
      out += csv_field(c.groups[m.group]) + ',' + csv_field(l.label) + ',' + style + ',' + num(m.value) + ',' + num(m.lo) + ',' +
             num(m.hi) + '\n';
    }
  return out;
}

std::string chart_csv(const LineChart& c) {
  std::string out = "series,x,y\n";
  for (const auto& l : c.lines)
    for (std::size_t i = 0; i < l.x.size() && i < l.y.size(); ++i) out += csv_field(l.label) + ',' + num(l.x[i]) + ',' + num(l.y[i]) + '\n';
  return out;
}

void write_figure(const std::string& dir, const std::string& stem, const DotChart& c) { write_all(dir, stem, c); }
void write_figure(const std::string& dir, const std::string& stem, const LineChart& c) { write_all(dir, stem, c); }

}  // namespace animat::report
