// Draw-list builder (see draw_list.hpp). Sections: helpers, layout, world, animat,
// trajectories, map, dorsal panel, ventral panel, overlay/caption, layer parsing.
#include "render/draw_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "core/errors.hpp"

namespace animat::render {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr Color kBackground{18, 20, 26, 255};
constexpr Color kPanelFill{28, 31, 40, 255};
constexpr Color kFloor{38, 56, 76, 255};
constexpr Color kTextColor{225, 228, 235, 255};
constexpr Color kSalienceColor{80, 150, 255, 255};
constexpr Color kEpColor{235, 90, 70, 255};
constexpr Color kDisinhibColor{90, 230, 120, 255};
constexpr Color kThresholdColor{255, 255, 255, 220};
constexpr Color kSelectedColor{255, 210, 60, 255};

std::uint8_t u8(double v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L)); }
Color gray(double g) { return {u8(g), u8(g), u8(g), 255}; }
Color with_alpha(Color c, double a) { c.a = u8(a * 255.0); return c; }
double clamp01(double v) { return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0; }

// Maps world metres into a box, preserving aspect ratio, y up -> y down.
struct WorldMap {
  double scale = 1, ox = 0, oy = 0;  // screen = (ox + (x - x0) s, oy - (y - y0) s)
  double x0 = 0, y0 = 0;
  P2 operator()(Vec2 p) const {
    return {static_cast<float>(ox + (p.x - x0) * scale), static_cast<float>(oy - (p.y - y0) * scale)};
  }
  float len(double m) const { return static_cast<float>(m * scale); }
};

// World angle (ccw, y up) to screen angle (y down).
float screen_angle(double world_rad) { return static_cast<float>(-world_rad); }
P2 polar(P2 c, double world_rad, double r) {
  return {static_cast<float>(c.x + r * std::cos(world_rad)), static_cast<float>(c.y - r * std::sin(world_rad))};
}

struct Builder {
  DrawList& d;
  float s;  // size scale: 1 at 720 px height

  void rect(Box b, Color c, std::uint8_t z, Tag t, int i = -1) { d.rects.push_back({{b.x0, b.y0}, {b.x1, b.y1}, c, z, t, i}); }
  void line(P2 a, P2 b, float w, Color c, std::uint8_t z, Tag t, int i = -1) { d.lines.push_back({a, b, w, c, z, t, i}); }
  void circle(P2 c, float ro, float ri, Color col, std::uint8_t z, Tag t, int i = -1) {
    d.circles.push_back({c, ro, ri, col, z, t, i});
  }
  void sector(P2 c, float ri, float ro, float a0, float a1, Color col, std::uint8_t z, Tag t, int i = -1) {
    if (a1 < a0) std::swap(a0, a1);
    d.sectors.push_back({c, ri, ro, a0, a1, col, z, t, i});
  }
  void text(P2 p, std::string str, float size, Align al = Align::Left, Color c = kTextColor, Tag t = Tag::Label, int i = -1) {
    d.texts.push_back({p, std::move(str), c, size, al, t, i});
  }
  void outline(Box b, float w, Color c, std::uint8_t z, Tag t, int i = -1) {
    line({b.x0, b.y0}, {b.x1, b.y0}, w, c, z, t, i);
    line({b.x1, b.y0}, {b.x1, b.y1}, w, c, z, t, i);
    line({b.x1, b.y1}, {b.x0, b.y1}, w, c, z, t, i);
    line({b.x0, b.y1}, {b.x0, b.y0}, w, c, z, t, i);
  }
  void arrow(P2 from, double world_rad, float length, float w, Color c, std::uint8_t z, Tag t) {
    const P2 tip = polar(from, world_rad, length);
    line(from, tip, w, c, z, t);
    const float head = std::max(6.0f * s, 3 * w);
    line(tip, polar(tip, world_rad + kPi * 0.82, head), w, c, z, t);
    line(tip, polar(tip, world_rad - kPi * 0.82, head), w, c, z, t);
  }
  void panel(Box b, const char* title) {
    rect(b, kPanelFill, kZPanel, Tag::Panel);
    text({b.x0 + 8 * s, b.y0 + 6 * s}, title, 15 * s);
  }
};

Box inset(Box b, float m) { return {b.x0 + m, b.y0 + m, b.x1 - m, b.y1 - m}; }

const char* type_name(ResourceType t) {
  switch (t) {
    case ResourceType::E: return "E";
    case ResourceType::Ep: return "E_P";
    case ResourceType::DA: return "DA";
  }
  return "?";
}

// ---- world ----------------------------------------------------------------------------------
void build_world(Builder& b, const FrameState& st, const RenderOptions& o, const WorldMap& wm) {
  const float s = b.s;
  if (o.layers & kLayerWorld) {
    const P2 lo = wm(st.arena_min_m), hi = wm(st.arena_max_m);
    b.rect({lo.x, hi.y, hi.x, lo.y}, kFloor, kZFloor, Tag::Floor);
    for (size_t i = 0; i < st.walls.size(); ++i) {
      const Wall& w = st.walls[i];
      const float width = std::max(3.0f * s, wm.len(0.05));
      // A light halo first, so that dark walls stay visible on the dark floor.
      b.line(wm(w.a_m), wm(w.b_m), width + 2.0f * s, {110, 130, 150, 255}, kZWorld, Tag::WallHalo, static_cast<int>(i));
      b.line(wm(w.a_m), wm(w.b_m), width, gray(w.gray), kZWorld, Tag::Wall, static_cast<int>(i));
    }
    for (size_t i = 0; i < st.resources.size(); ++i) {
      const Resource& r = st.resources[i];
      const P2 c = wm(r.centre_m);
      const float h = wm.len(r.size_m / 2);
      const Box box{c.x - h, c.y - h, c.x + h, c.y + h};
      const Color col = resource_color(r.type);
      const int idx = static_cast<int>(i);
      if (r.status == ResourceStatus::Present) {
        b.rect(box, col, kZWorld, Tag::Resource, idx);
      } else {
        // Exhausted: solid outline in the type colour; absent: faint outline.
        b.outline(box, 2.0f * s, with_alpha(col, r.status == ResourceStatus::Exhausted ? 1.0 : 0.45), kZWorld,
                  Tag::ResourceOutline, idx);
      }
      std::string label = r.label.empty() ? type_name(r.type) : r.label;
      if (r.status == ResourceStatus::Exhausted) label += " (exhausted)";
      if (r.status == ResourceStatus::Absent) label += " (absent)";
      b.text({c.x, c.y + h + 2 * s}, label, 14 * s, Align::Centre, kTextColor, Tag::Label, idx);
    }
  }
  // Trajectories: ground truth white, estimate magenta; alpha falls linearly with age to 0.15.
  if (o.layers & kLayerTrajectories) {
    const double now = st.overlay.t_s, fade = std::max(1e-9, o.trajectory_fade_s);
    auto traj = [&](const std::vector<TrajectoryPoint>& pts, Color c, Tag tag) {
      for (size_t i = 1; i < pts.size(); ++i) {
        const double age = now - pts[i].t_s;
        const double a = std::clamp(1.0 - age / fade, 0.15, 1.0);
        b.line(wm(pts[i - 1].p_m), wm(pts[i].p_m), 2.0f * s, with_alpha(c, a), kZTrajectory, tag, static_cast<int>(i));
      }
    };
    traj(st.true_trajectory, {245, 245, 245, 255}, Tag::TrueTrajectory);
    traj(st.estimated_trajectory, {230, 80, 230, 255}, Tag::EstimatedTrajectory);
  }
  if (o.layers & kLayerMap) {
    const auto& m = st.map;
    for (size_t i = 0; i < m.links.size(); ++i) {
      const MapLink& l = m.links[i];
      if (l.a < 0 || l.b < 0 || l.a >= static_cast<int>(m.nodes.size()) || l.b >= static_cast<int>(m.nodes.size())) continue;
      b.line(wm(m.nodes[l.a].p_m), wm(m.nodes[l.b].p_m), 1.2f * s, {150, 160, 175, 160}, kZMapLinks, Tag::MapLink, static_cast<int>(i));
    }
    const float r = std::max(3.0f * s, wm.len(0.06));
    for (size_t i = 0; i < m.nodes.size(); ++i) {
      const MapNode& n = m.nodes[i];
      const P2 c = wm(n.p_m);
      b.circle(c, r, 0, ramp(clamp01(n.probability)), kZMapNodes, Tag::MapNode, static_cast<int>(i));
      // Association with each resource type: a ring per type, opacity = strength.
      for (int t = 0; t < kResourceTypes; ++t) {
        const double a = clamp01(n.association[t]);
        if (a < 0.02) continue;
        const float ri = r + (1.5f + 2.5f * t) * s, ro = ri + 2.0f * s;
        b.circle(c, ro, ri, with_alpha(resource_color(static_cast<ResourceType>(t)), a), kZMapNodes, Tag::MapAssociation,
                 static_cast<int>(i) * kResourceTypes + t);
      }
    }
    if (m.planned_direction_rad && st.animat.present)
      b.arrow(wm(st.animat.position_m), *m.planned_direction_rad, wm.len(st.animat.radius_m) * 2 + 40 * s, 2.5f * s,
              {90, 230, 120, 255}, kZPlan, Tag::PlannedDirection);
  }
  const AnimatPose& an = st.animat;
  if (!an.present) return;
  const P2 c = wm(an.position_m);
  const float body = std::max(5.0f * s, wm.len(an.radius_m));
  if ((o.layers & kLayerSonar) && !an.sonar.empty()) {
    for (size_t i = 0; i < an.sonar.size(); ++i) {
      const SonarRay& ray = an.sonar[i];
      const double r = std::clamp(ray.range_m, 0.0, an.sonar_range_max_m);
      b.line(c, wm(Vec2{an.position_m.x + r * std::cos(ray.direction_rad), an.position_m.y + r * std::sin(ray.direction_rad)}),
             1.2f * s, {255, 170, 60, 150}, kZSonar, Tag::SonarRay, static_cast<int>(i));
    }
  }
  if ((o.layers & kLayerCamera) && !an.camera_gray.empty()) {
    const int n = static_cast<int>(an.camera_gray.size());
    const double step = 2 * kPi / n;
    const float ri = body + 3 * s, ro = body + 13 * s;
    for (int k = 0; k < n; ++k) {
      const double mid = an.camera_sector0_rad + k * step;
      b.sector(c, ri, ro, screen_angle(mid + step / 2), screen_angle(mid - step / 2), gray(an.camera_gray[k]), kZCamera,
               Tag::CameraCell, k);
    }
  }
  if (o.layers & kLayerAnimat) {
    b.circle(c, body, 0, {120, 210, 235, 255}, kZAnimat, Tag::AnimatBody);
    b.line(c, polar(c, an.heading_rad, body), std::max(1.5f, 2.0f * s), {10, 20, 30, 255}, kZAnimat, Tag::AnimatHeading);
    if (an.reflex) {
      b.circle(c, body + 19 * s, body + 15 * s, {255, 60, 60, 255}, kZAnimat, Tag::Reflex);
      b.text({c.x, c.y - body - 38 * s}, "reflex", 14 * s, Align::Centre, {255, 90, 90, 255}, Tag::Reflex);
    }
  }
}

// ---- dorsal panel: one group of bars per channel -------------------------------------------
void build_dorsal(Builder& b, const DorsalView& v, Box box) {
  const float s = b.s;
  b.panel(box, "dorsal loop (actions)");
  const int n = v.channels();
  if (n == 0) {
    b.text({(box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2}, "no BG state in this frame", 13 * s, Align::Centre);
    return;
  }
  const Box area{box.x0 + 12 * s, box.y0 + 48 * s, box.x1 - 12 * s, box.y1 - 36 * s};
  const float group = area.w() / n;
  const float bar = std::min(group * 0.3f, 40 * s);
  // Outputs live in [0, 1]; saliences can exceed 1 (drive + persistence): the axis grows to
  // the largest salience, and says so.
  double top = 1.0;
  for (double x : v.salience)
    if (std::isfinite(x)) top = std::max(top, x);
  auto y_of = [&](double x) {
    const double f = std::isfinite(x) ? std::clamp(x / top, 0.0, 1.0) : 0.0;
    return static_cast<float>(area.y1 - f * area.h());
  };
  if (top > 1.0) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "axis 0..%.2f", top);
    b.text({area.x0, box.y0 + 26 * s}, buf, 12 * s);
  }
  b.line({area.x0, area.y1}, {area.x1, area.y1}, 1, {120, 120, 130, 255}, kZPanel, Tag::Panel);
  // Legend in the order of the bars: salience (left bar), EP/SNr output (right bar).
  b.text({box.x1 - 10 * s, box.y0 + 26 * s}, "EP/SNr", 12 * s, Align::Right, kEpColor);
  b.text({box.x1 - 70 * s, box.y0 + 26 * s}, "salience", 12 * s, Align::Right, kSalienceColor);
  const auto& ep = v.ep();
  for (int k = 0; k < n; ++k) {
    const float cx = area.x0 + (k + 0.5f) * group;
    if (k == v.selected)
      b.rect({cx - group * 0.46f, area.y0 - 4 * s, cx + group * 0.46f, area.y1 + 30 * s}, with_alpha(kSelectedColor, 0.22),
             kZPanel, Tag::DorsalSelected, k);
    b.rect({cx - bar - 2 * s, y_of(v.salience[k]), cx - 2 * s, area.y1}, kSalienceColor, kZData, Tag::DorsalSalience, k);
    if (k < static_cast<int>(ep.size()))
      b.rect({cx + 2 * s, y_of(ep[k]), cx + bar + 2 * s, area.y1}, kEpColor, kZData, Tag::DorsalEp, k);
    const float ty = y_of(v.threshold);
    b.line({cx - 2 * s, ty}, {cx + bar + 6 * s, ty}, 2 * s, kThresholdColor, kZDataTop, Tag::DorsalThreshold, k);
    const std::string name = k < static_cast<int>(v.channel_names.size()) ? v.channel_names[k] : std::to_string(k);
    b.text({cx, area.y1 + 6 * s}, name, 13 * s, Align::Centre, k == v.selected ? kSelectedColor : kTextColor, Tag::Label, k);
  }
}

// ---- ventral panel: polar plot of the 36 direction channels --------------------------------
void build_ventral(Builder& b, const VentralView& v, Box box) {
  const float s = b.s;
  b.panel(box, "ventral loop (directions)");
  const int n = v.channels();
  if (n == 0) {
    b.text({(box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2}, "no BG state in this frame", 13 * s, Align::Centre);
    return;
  }
  const P2 c{(box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2 + 10 * s};
  const float R = std::max(10.0f, std::min(box.w(), box.h() - 40 * s) / 2 - 22 * s);
  // Radii: salience bars grow outward from r_s0; EP/SNr bars grow from r_e0 (y = 0) to
  // r_e1 (y = 1); the threshold is a circle at the radius of y = threshold; disinhibition is a
  // thin outer ring whose opacity is disinhibition / threshold.
  const float r_s0 = 0.12f * R, r_s1 = 0.42f * R, r_e0 = 0.47f * R, r_e1 = 0.86f * R, r_d0 = 0.90f * R, r_d1 = R;
  const double step = 2 * kPi / n;
  const auto& ep = v.ep();
  double sal_top = 1.0;  // as in the dorsal panel: saliences above 1 rescale their ring
  for (double x : v.salience)
    if (std::isfinite(x)) sal_top = std::max(sal_top, x);
  for (int k = 0; k < n; ++k) {
    const double mid = v.channel0_rad + k * step;
    const float a0 = screen_angle(mid + step * 0.42), a1 = screen_angle(mid - step * 0.42);
    const double sal = std::isfinite(v.salience[k]) ? std::clamp(v.salience[k] / sal_top, 0.0, 1.0) : 0.0;
    if (sal > 0) b.sector(c, r_s0, r_s0 + static_cast<float>(sal) * (r_s1 - r_s0), a0, a1, kSalienceColor, kZData, Tag::VentralSalience, k);
    if (k < static_cast<int>(ep.size())) {
      const double y = clamp01(ep[k]);
      b.sector(c, r_e0, r_e0 + static_cast<float>(y) * (r_e1 - r_e0), a0, a1, kEpColor, kZData, Tag::VentralEp, k);
      const double dis = v.threshold > 0 ? std::max(0.0, v.threshold - ep[k]) / v.threshold : 0.0;
      if (dis > 0) b.sector(c, r_d0, r_d1, a0, a1, with_alpha(kDisinhibColor, clamp01(0.25 + 0.75 * dis)), kZData, Tag::VentralDisinhibition, k);
    }
  }
  b.circle(c, r_s0, r_s0 - 1, {120, 120, 130, 255}, kZPanel, Tag::Panel);
  b.circle(c, r_e0 + 0.5f, r_e0 - 0.5f, {120, 120, 130, 255}, kZPanel, Tag::Panel);
  const float rt = r_e0 + static_cast<float>(clamp01(v.threshold)) * (r_e1 - r_e0);
  b.circle(c, rt + 1.0f * s, rt - 1.0f * s, kThresholdColor, kZDataTop, Tag::VentralThreshold);
  for (int deg = 0; deg < 360; deg += 90) {
    P2 p = polar(c, deg * kPi / 180, R + 4 * s);
    if (deg == 90) p.y -= 14 * s;  // above the ring
    if (deg == 0 || deg == 180) p.y -= 7 * s;  // vertically centred
    b.text(p, std::to_string(deg), 12 * s, deg == 0 ? Align::Left : deg == 180 ? Align::Right : Align::Centre);
  }
  if (v.heading_rad) b.arrow(c, *v.heading_rad, r_e1, 3 * s, kSelectedColor, kZDataTop, Tag::VentralHeading);
}

}  // namespace

Color ramp(double v) {
  // Piecewise-linear through dark blue, teal, green, yellow (viridis-like, monotone lightness).
  static constexpr double stops[5][3] = {{40, 30, 90}, {40, 90, 140}, {30, 150, 130}, {120, 200, 70}, {250, 230, 40}};
  const double x = clamp01(v) * 4;
  const int i = std::min(3, static_cast<int>(x));
  const double f = x - i;
  return {u8(stops[i][0] + f * (stops[i + 1][0] - stops[i][0])), u8(stops[i][1] + f * (stops[i + 1][1] - stops[i][1])),
          u8(stops[i][2] + f * (stops[i + 1][2] - stops[i][2])), 255};
}

Color resource_color(ResourceType t) {
  switch (t) {
    case ResourceType::E: return {250, 200, 40, 255};   // gold
    case ResourceType::Ep: return {70, 200, 95, 255};   // green
    case ResourceType::DA: return {225, 55, 55, 255};   // red
  }
  return {255, 0, 255, 255};
}

Layout compute_layout(const FrameState& st, const RenderOptions& o) {
  const float W = static_cast<float>(o.width_px), H = static_cast<float>(o.height_px);
  Layout l;
  const bool world = st.has_world() &&
                     (o.layers & (kLayerWorld | kLayerAnimat | kLayerTrajectories | kLayerMap | kLayerCamera | kLayerSonar));
  const float left_w = std::min(H, W * 0.6f);
  const float x0 = left_w;  // the right column
  const float top_h = H * 0.36f;
  const bool overlay = o.layers & kLayerOverlay;
  if (world) {
    l.world = {0, 0, left_w, H};
    const float split = x0 + (W - x0) * 0.38f;
    if (overlay) l.overlay = {x0, 0, W, top_h};
    const float py = overlay ? top_h : 0;
    if (o.layers & kLayerDorsal) l.dorsal = {x0, py, (o.layers & kLayerVentral) ? split : W, H};
    if (o.layers & kLayerVentral) l.ventral = {(o.layers & kLayerDorsal) ? split : x0, py, W, H};
  } else {
    // No world: the ventral polar panel takes the big square, the right column holds the
    // overlay and the dorsal bars.
    if (o.layers & kLayerVentral) l.ventral = {0, 0, left_w, H};
    const float cx0 = (o.layers & kLayerVentral) ? x0 : 0;
    if (overlay) l.overlay = {cx0, 0, W, top_h};
    if (o.layers & kLayerDorsal) l.dorsal = {cx0, overlay ? top_h : 0, W, H};
  }
  const Box cap_area = world ? l.world : Box{0, 0, W, H};
  l.caption = {cap_area.x0 + cap_area.w() * 0.05f, cap_area.y1 - H * 0.12f, cap_area.x1 - cap_area.w() * 0.05f, cap_area.y1 - H * 0.02f};
  return l;
}

DrawList build_draw_list(const FrameState& st, const RenderOptions& o) {
  if (o.width_px <= 0 || o.height_px <= 0) throw std::invalid_argument("build_draw_list: size must be positive");
  DrawList d;
  d.width_px = o.width_px;
  d.height_px = o.height_px;
  d.background = kBackground;
  d.layout = compute_layout(st, o);
  Builder b{d, static_cast<float>(o.height_px) / 720.0f};
  const Layout& l = d.layout;
  // Gaps between panels: each box is drawn inset by 3 px (scaled).
  const float gap = 3 * b.s;
  if (!l.world.empty()) {
    const Box area = inset(l.world, 10 * b.s);
    const double aw = st.arena_max_m.x - st.arena_min_m.x, ah = st.arena_max_m.y - st.arena_min_m.y;
    WorldMap wm;
    wm.scale = std::min(area.w() / aw, area.h() / ah);
    wm.x0 = st.arena_min_m.x;
    wm.y0 = st.arena_min_m.y;
    wm.ox = area.x0 + (area.w() - aw * wm.scale) / 2;
    wm.oy = area.y1 - (area.h() - ah * wm.scale) / 2;
    d.world_px = {wm.scale, wm.ox, wm.oy, wm.x0, wm.y0};
    build_world(b, st, o, wm);
  }
  if (!l.dorsal.empty()) build_dorsal(b, st.dorsal, inset(l.dorsal, gap));
  if (!l.ventral.empty()) build_ventral(b, st.ventral, inset(l.ventral, gap));
  d.overlay = !l.overlay.empty();
  if ((o.layers & kLayerCaption) && !st.caption.empty()) d.caption = st.caption;
  return d;
}

std::uint32_t parse_layers(const std::string& text, const std::string& where) {
  static const std::pair<const char*, Layer> names[] = {
      {"world", kLayerWorld},   {"animat", kLayerAnimat},   {"camera", kLayerCamera},   {"sonar", kLayerSonar},
      {"trajectories", kLayerTrajectories}, {"map", kLayerMap}, {"dorsal", kLayerDorsal}, {"ventral", kLayerVentral},
      {"overlay", kLayerOverlay}, {"caption", kLayerCaption}};
  if (text == "all") return kLayerAll;
  if (text == "none") return 0;
  std::uint32_t mask = 0;
  bool first = true;
  size_t pos = 0;
  while (pos <= text.size()) {
    const size_t comma = text.find(',', pos);
    std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    const bool remove = !item.empty() && item[0] == '-';
    if (remove) item.erase(0, 1);
    if (first && remove) mask = kLayerAll;
    first = false;
    bool found = false;
    for (auto& [name, bit] : names)
      if (item == name) {
        mask = remove ? (mask & ~bit) : (mask | bit);
        found = true;
      }
    if (!found) {
      std::string known = "all, none";
      for (auto& [name, bit] : names) known += std::string(", ") + name;
      throw InputError(where, "unknown layer '" + item + "' (expected a comma list of: " + known + "; '-name' removes)");
    }
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return mask;
}

}  // namespace animat::render
