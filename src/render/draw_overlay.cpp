// The overlay, legend and caption sections of the draw list (draw_list.hpp), as plain items:
//  - overlay: title (scene, seed, condition), simulated time and the real speed factor, bars
//    with their values for E, E_P, D and the motivations, a history plot of E, E_P and D with
//    its value range and time span, the executed act and the motor command;
//  - legend: one swatch per colour and symbol the frame can show (render::palette, draw_list.hpp);
//  - caption: the scene's teaching caption in a band of its own, wrapped.
#include <tuple>

#include "render/draw_builder.hpp"

namespace animat::render::detail {

namespace {

void value_bar(Builder& b, float y, const std::string& name, double v, Color c, float label_w, Box col) {
  const float s = b.s, h = b.px(12);
  const float x0 = col.x0 + label_w, value_w = b.px(12) * 3.2f, x1 = col.x1 - value_w;
  b.text({col.x0, y}, name, 12, Align::Left, palette::kText, Tag::Bar);
  b.rect({x0, y + 1 * s, x1, y + h}, palette::kBarTrack, kZPanel, Tag::Bar);
  const double f = clamp01(v);
  if (f > 0) b.rect({x0, y + 1 * s, static_cast<float>(x0 + f * (x1 - x0)), y + h}, c, kZData, Tag::Bar);
  b.text({col.x1, y}, std::isfinite(v) ? fmt("%.3f", v) : "?", 12, Align::Right, palette::kText, Tag::Bar);
}

// E, E_P and D over the last history_span_s on 0..1, with the range and the span printed.
void history_plot(Builder& b, const OverlayValues& v, Box area) {
  const float s = b.s;
  b.rect(area, palette::kPlotArea, kZPanel, Tag::History);
  for (double y : {0.0, 0.5, 1.0}) {
    const float py = static_cast<float>(area.y1 - y * area.h());
    b.line({area.x0, py}, {area.x1, py}, 1, palette::kGrid, kZPanel, Tag::Axis);
  }
  b.text({area.x0 - 3 * s, area.y0 - b.px(11) / 2}, "1", 11, Align::Right, palette::kDimText, Tag::Axis);
  b.text({area.x0 - 3 * s, area.y1 - b.px(11) / 2}, "0", 11, Align::Right, palette::kDimText, Tag::Axis);
  const std::string span = v.history_span_s > 0 ? fmt("-%.0f s", v.history_span_s) : std::string("oldest");
  b.text({area.x0, area.y1 + 1 * s}, span, 11, Align::Left, palette::kDimText, Tag::Axis);
  b.text({area.x1, area.y1 + 1 * s}, "now", 11, Align::Right, palette::kDimText, Tag::Axis);
  auto plot = [&](const std::vector<float>& h, Color c, int index) {
    const size_t n = h.size();
    for (size_t i = 1; i < n; ++i) {
      auto at = [&](size_t j) {
        return P2{area.x0 + area.w() * static_cast<float>(j) / static_cast<float>(n - 1),
                  static_cast<float>(area.y1 - clamp01(h[j]) * area.h())};
      };
      b.line(at(i - 1), at(i), 1.5f * s, c, kZData, Tag::History, index);
    }
  };
  plot(v.E_history, palette::kE, 0);
  plot(v.Ep_history, palette::kEp, 1);
  plot(v.D_history, palette::kD, 2);
}

}  // namespace

void build_overlay(Builder& b, const OverlayValues& v, bool animat, Box box) {
  const float s = b.s;
  float y = b.begin_panel(box, v.title.empty() ? std::string("state") : v.title);
  const float r = b.row(12);
  // The real speed: simulated seconds per video (or window) second; 0 for a still.
  const std::string speed = v.speed_factor > 0 ? fmt("speed x%.3g (simulated s per video s)", v.speed_factor) : std::string("still frame");
  b.text({box.x0 + 8 * s, y}, fmt("t = %.1f s    ", v.t_s) + speed, 12);
  y += r;
  const Box left{box.x0 + 8 * s, y, box.x0 + box.w() * 0.55f, box.y1};
  std::vector<std::tuple<std::string, double, Color>> bars;
  if (v.E) bars.emplace_back("E", *v.E, palette::kE);
  if (v.Ep) bars.emplace_back("E_P", *v.Ep, palette::kEp);
  if (v.D) bars.emplace_back("D", *v.D, palette::kD);
  for (const auto& [name, m] : v.motivations) bars.emplace_back(name, m, palette::kMotivation);
  size_t longest = 3;
  for (const auto& bar : bars) longest = std::max(longest, std::get<0>(bar).size());
  const float label_w = b.text_w(12, longest) + 6 * s;
  for (const auto& [name, val, col] : bars) {
    value_bar(b, y, name, val, col, label_w, left);
    y += r;
  }
  // Right: the history plot, then the executed act and the motor command (why it stands).
  const float rx0 = left.x1 + 14 * s + b.px(11), rx1 = box.x1 - 8 * s;
  const int rows = v.heading_rad || !animat ? 2 : 3;
  const float text_y = box.y1 - rows * r - 3 * s;
  const bool hist = !v.E_history.empty() || !v.Ep_history.empty() || !v.D_history.empty();
  if (hist) history_plot(b, v, {rx0, left.y0 + b.px(11) / 2, rx1, text_y - b.row(11) - 2 * s});
  b.text({rx0, text_y}, "act: " + (v.selected_act.empty() ? std::string("none") : v.selected_act), 12, Align::Left,
         v.selected_act.empty() ? palette::kText : palette::kDisinhibited);
  // Without an animat (a BG trace) the heading is the ventral readout, not a motor command.
  const char* name = animat ? "motor" : "heading";
  b.text({rx0, text_y + r}, v.heading_rad ? fmt("%s: %.0f deg", name, deg360(*v.heading_rad)) : fmt("%s: %s", name, animat ? "stands" : "none"),
         12, Align::Left, animat ? palette::kMotor : palette::kVentralChoice, animat ? Tag::MotorHeading : Tag::VentralHeading, 2);
  if (!v.heading_rad && animat) b.text({rx0, text_y + 2 * r}, v.stand_reason, 11, Align::Left, palette::kDimText, Tag::MotorHeading, 2);
}

void build_legend(Builder& b, const FrameState& st, std::uint32_t layers, Box box) {
  const float s = b.s;
  float y = b.begin_panel(box, "legend");
  const float r = b.row(11), sw = b.px(11);
  const float x = box.x0 + 8 * s, tx = x + sw + 6 * s;
  enum Shape { Square, Line, Ring, Dot, Arrow };
  auto entry = [&](Shape shape, Color c, const std::string& text) {
    if (y + r > box.y1) return;
    const Box sq{x, y + 2 * s, x + sw, y + sw};
    const P2 mid{x + sw / 2, (sq.y0 + sq.y1) / 2};
    switch (shape) {
      case Square: b.rect(sq, c, kZData, Tag::Legend); break;
      case Line: b.line({sq.x0, mid.y}, {sq.x1, mid.y}, 2.5f * s, c, kZData, Tag::Legend); break;
      case Ring: b.circle(mid, sw / 2, sw / 2 - 2 * s, c, kZData, Tag::Legend); break;
      case Dot: b.circle(mid, sw / 3, 0, c, kZData, Tag::Legend); break;
      case Arrow: b.arrow({sq.x0, mid.y}, 0, sw, 2 * s, c, kZData, Tag::Legend); break;
    }
    b.text({tx, y}, text, 11, Align::Left, palette::kText, Tag::Legend);
    y += r;
  };
  auto heading = [&](const char* t) {
    y += 3 * s;
    if (y + r <= box.y1) b.text({x, y}, t, 11, Align::Left, palette::kDimText, Tag::Legend);
    y += r;
  };
  const bool world = st.has_world();
  if (world) {
    heading("world");
    entry(Square, palette::kE, "E resource");
    entry(Square, palette::kEp, "E_P resource");
    entry(Square, palette::kDA, "DA (danger)");
    if (layers & kLayerTrajectories) {
      entry(Line, palette::kTruePath, "true path");
      entry(Line, palette::kEstimatedPath, "estimated path");
    }
    if (layers & kLayerMap) {
      entry(Dot, ramp(1.0), "likely node");
      entry(Dot, ramp(0.2), "unlikely node");
      entry(Ring, palette::kEp, "ring: resource");
    }
    if (layers & kLayerSonar) entry(Line, palette::kSonar, "sonar");
    entry(Ring, palette::kReflex, "reflex (avoid)");
  }
  heading("headings");
  if (world && (layers & kLayerMap)) entry(Arrow, palette::kPlan, "plan (map)");
  entry(Arrow, palette::kVentralChoice, "ventral choice");
  if (world) entry(Arrow, palette::kMotor, "motor command");
  heading("BG salience, output");
  entry(Square, palette::kDrive, "drive");
  entry(Square, palette::kPersistence, "persistence");
  entry(Square, palette::kEpOut, "EP/SNr output");
  entry(Line, palette::kThreshold, "threshold T");
  entry(Square, palette::kDisinhibited, "selected (< T)");
}

void build_caption(Builder& b, const std::string& text, Box box) {
  b.panel = box;
  b.rect(box, palette::kCaptionBand, kZPanel, Tag::Caption);
  TextItem t{{box.x0 + 10 * b.s, box.y0 + 5 * b.s}, text, palette::kText, b.px(16), Align::Left, Tag::Caption, -1, box,
             box.w() - 20 * b.s};
  b.d.texts.push_back(std::move(t));
}

}  // namespace animat::render::detail
