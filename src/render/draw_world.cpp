// The world panel of the draw list (draw_list.hpp): floor, walls, resources and their labels,
// trajectories (true and estimated), the topological map, sonar, camera, the animat and its
// three headings, and a scale bar. Colours come from the palette: one per meaning.
#include "render/draw_builder.hpp"

namespace animat::render::detail {

namespace {

const char* type_name(ResourceType t) {
  switch (t) {
    case ResourceType::E: return "E";
    case ResourceType::Ep: return "E_P";
    case ResourceType::DA: return "DA";
  }
  return "?";
}

// A resource's square on screen.
Box resource_box(const Resource& r, const WorldPixels& wm) {
  const P2 c = wm(r.centre_m);
  const float h = wm.len(r.size_m / 2);
  return {c.x - h, c.y - h, c.x + h, c.y + h};
}

// Where resource i's label goes: below its square, else above, left or right, the first place
// inside the panel that covers no other resource's square (E and E_P2 side by side in the
// T-maze); below if none is free. Returns the text's anchor for Align::Centre (top centre).
P2 label_anchor(const Builder& b, const FrameState& st, const WorldPixels& wm, size_t i, float text_w) {
  const float s = b.s, th = b.row(14), gap = 2 * s;
  const Box sq = resource_box(st.resources[i], wm);
  const float cx = (sq.x0 + sq.x1) / 2, cy = (sq.y0 + sq.y1) / 2, half = text_w / 2;
  // Kept inside the panel horizontally (centred unless that would cross an edge).
  const float x = std::clamp(cx, b.panel.x0 + half + gap, b.panel.x1 - half - gap);
  const P2 places[] = {{x, sq.y1 + gap}, {x, sq.y0 - gap - th}, {sq.x0 - gap - half, cy - th / 2}, {sq.x1 + gap + half, cy - th / 2}};
  for (const P2& p : places) {
    const Box box{p.x - half, p.y, p.x + half, p.y + th};
    if (box.x0 < b.panel.x0 || box.x1 > b.panel.x1 || box.y0 < b.panel.y0 || box.y1 > b.panel.y1) continue;
    bool free = true;
    for (size_t j = 0; j < st.resources.size() && free; ++j) free = j == i || !box.overlaps(resource_box(st.resources[j], wm));
    if (free) return p;
  }
  return places[0];
}

void build_walls_and_resources(Builder& b, const FrameState& st, const WorldPixels& wm) {
  const float s = b.s;
  const P2 lo = wm(st.arena_min_m), hi = wm(st.arena_max_m);
  b.rect({lo.x, hi.y, hi.x, lo.y}, palette::kFloor, kZFloor, Tag::Floor);
  for (size_t i = 0; i < st.walls.size(); ++i) {
    const Wall& w = st.walls[i];
    const float width = std::max(3.0f * s, wm.len(0.05));
    // A light halo first, so that dark walls stay visible on the dark floor.
    b.line(wm(w.a_m), wm(w.b_m), width + 2.0f * s, palette::kWallHalo, kZWorld, Tag::WallHalo, static_cast<int>(i));
    b.line(wm(w.a_m), wm(w.b_m), width, gray(w.gray), kZWorld, Tag::Wall, static_cast<int>(i));
  }
  for (size_t i = 0; i < st.resources.size(); ++i) {
    const Resource& r = st.resources[i];
    const Box box = resource_box(r, wm);
    const Color col = resource_color(r.type);
    const int idx = static_cast<int>(i);
    if (r.status == ResourceStatus::Present) {
      b.rect(box, col, kZWorld, Tag::Resource, idx);
    } else {
      // Exhausted: solid outline in the type colour; absent: faint outline.
      b.outline(box, 2.0f * s, with_alpha(col, r.status == ResourceStatus::Exhausted ? 1.0 : 0.45), kZWorld, Tag::ResourceOutline,
                idx);
    }
    std::string label = r.label.empty() ? type_name(r.type) : r.label;
    if (r.status == ResourceStatus::Exhausted) label += " (exhausted)";
    if (r.status == ResourceStatus::Absent) label += " (absent)";
    b.text(label_anchor(b, st, wm, i, b.text_w(14, label.size())), label, 14, Align::Centre, palette::kText, Tag::Label, idx);
  }
}

// The scale bar's length: the longest of 0.5, 1, 2 and 5 m within a quarter of the arena's width.
double scale_bar_m(double arena_width_m) {
  double m = 0.5;
  for (double c : {1.0, 2.0, 5.0})
    if (c <= arena_width_m / 4) m = c;
  return m;
}

// In the arena's lower-left corner, above the boundary wall, on a backing that keeps it readable
// over the floor and the walls: the bar with end ticks and its length printed above it.
void build_scale_bar(Builder& b, const FrameState& st, const WorldPixels& wm) {
  const double m = scale_bar_m(st.arena_max_m.x - st.arena_min_m.x);
  const float s = b.s, len = wm.len(m), th = b.row(11);
  const P2 corner = wm(st.arena_min_m);
  const float x0 = corner.x + 10 * s, y = corner.y - 10 * s;
  b.rect({x0 - 5 * s, y - th - 6 * s, x0 + len + 5 * s, y + 5 * s}, with_alpha(palette::kPanel, 0.8), kZAnimat, Tag::ScaleBar);
  b.line({x0, y}, {x0 + len, y}, 2 * s, palette::kText, kZPlan, Tag::ScaleBar);
  for (float x : {x0, x0 + len}) b.line({x, y - 4 * s}, {x, y + 2 * s}, 2 * s, palette::kText, kZPlan, Tag::ScaleBar);
  const std::string label = m < 1 ? fmt("%.0f cm", m * 100) : fmt("%.0f m", m);
  b.text({x0 + len / 2, y - th - 3 * s}, label, 11, Align::Centre, palette::kText, Tag::ScaleBar);
}

void build_trajectories(Builder& b, const FrameState& st, const RenderOptions& o, const WorldPixels& wm) {
  // Alpha falls linearly with age to 0.15.
  const double now = st.overlay.t_s, fade = std::max(1e-9, o.trajectory_fade_s);
  auto traj = [&](const std::vector<TrajectoryPoint>& pts, Color c, Tag tag) {
    for (size_t i = 1; i < pts.size(); ++i) {
      const double a = std::clamp(1.0 - (now - pts[i].t_s) / fade, 0.15, 1.0);
      b.line(wm(pts[i - 1].p_m), wm(pts[i].p_m), 2.0f * b.s, with_alpha(c, a), kZTrajectory, tag, static_cast<int>(i));
    }
  };
  traj(st.true_trajectory, palette::kTruePath, Tag::TrueTrajectory);
  traj(st.estimated_trajectory, palette::kEstimatedPath, Tag::EstimatedTrajectory);
  if (st.animat.estimated_position_m && (o.layers & kLayerAnimat))
    b.circle(wm(*st.animat.estimated_position_m), 6 * b.s, 4 * b.s, palette::kEstimatedPath, kZAnimat, Tag::EstimatedPosition);
}

void build_map(Builder& b, const TopoMap& m, const WorldPixels& wm) {
  const float s = b.s;
  const int n = static_cast<int>(m.nodes.size());
  for (size_t i = 0; i < m.links.size(); ++i) {
    const MapLink& l = m.links[i];
    if (l.a < 0 || l.b < 0 || l.a >= n || l.b >= n) continue;
    b.line(wm(m.nodes[l.a].p_m), wm(m.nodes[l.b].p_m), 1.2f * s, palette::kMapLink, kZMapLinks, Tag::MapLink, static_cast<int>(i));
  }
  const float r = std::max(3.0f * s, wm.len(0.06));
  for (int i = 0; i < n; ++i) {
    const MapNode& node = m.nodes[i];
    const P2 c = wm(node.p_m);
    b.circle(c, r, 0, ramp(clamp01(node.probability)), kZMapNodes, Tag::MapNode, i);
    // Association with each resource type: a ring per type in its colour, opacity = strength.
    for (int t = 0; t < kResourceTypes; ++t) {
      const double a = clamp01(node.association[t]);
      if (a < 0.02) continue;
      const float ri = r + (1.5f + 2.5f * t) * s, ro = ri + 2.0f * s;
      b.circle(c, ro, ri, with_alpha(resource_color(static_cast<ResourceType>(t)), a), kZMapNodes, Tag::MapAssociation,
               i * kResourceTypes + t);
    }
  }
}

void build_animat(Builder& b, const FrameState& st, const RenderOptions& o, const WorldPixels& wm) {
  const AnimatPose& an = st.animat;
  const float s = b.s;
  const P2 c = wm(an.position_m);
  const float body = std::max(5.0f * s, wm.len(an.radius_m));
  if ((o.layers & kLayerSonar) && !an.sonar.empty()) {
    for (size_t i = 0; i < an.sonar.size(); ++i) {
      const SonarRay& ray = an.sonar[i];
      const double r = std::clamp(ray.range_m, 0.0, an.sonar_range_max_m);
      b.line(c, wm(Vec2{an.position_m.x + r * std::cos(ray.direction_rad), an.position_m.y + r * std::sin(ray.direction_rad)}),
             1.2f * s, palette::kSonar, kZSonar, Tag::SonarRay, static_cast<int>(i));
    }
  }
  const float cam_in = body + 3 * s, cam_out = body + 13 * s;
  if ((o.layers & kLayerCamera) && !an.camera_gray.empty()) {
    const int n = static_cast<int>(an.camera_gray.size());
    const double step = 2 * kPi / n;
    for (int k = 0; k < n; ++k) {
      const double mid = an.camera_sector0_rad + k * step;
      b.sector(c, cam_in, cam_out, screen_angle(mid + step / 2), screen_angle(mid - step / 2), gray(an.camera_gray[k]), kZCamera,
               Tag::CameraCell, k);
    }
  }
  if (!(o.layers & kLayerAnimat)) return;
  b.circle(c, body, 0, palette::kAnimat, kZAnimat, Tag::AnimatBody);
  b.line(c, polar(c, an.heading_rad, body), std::max(1.5f, 2.0f * s), palette::kAnimatHeading, kZAnimat, Tag::AnimatHeading);
  // The three headings from the body's edge, staggered in length so that equal directions
  // stay distinguishable: plan longest, then the ventral choice, then the motor command.
  const auto hs = headings(st);
  for (size_t i = 0; i < hs.size(); ++i) {
    if (!hs[i].rad) continue;
    if (hs[i].tag == Tag::PlannedDirection && !(o.layers & kLayerMap)) continue;
    const float len = cam_out + (46 - 12 * static_cast<float>(i)) * s;
    b.arrow(c, *hs[i].rad, len, 2.5f * s, hs[i].color, kZPlan, hs[i].tag, 0);
  }
  if (an.reflex) {
    b.circle(c, body + 19 * s, body + 15 * s, palette::kReflex, kZAnimat, Tag::Reflex);
    const float y = c.y - body - 22 * s - b.row(14) >= b.panel.y0 ? c.y - body - 22 * s - b.row(14) : c.y + body + 22 * s;
    b.text({c.x, y}, "reflex", 14, Align::Centre, palette::kReflex, Tag::Reflex);
  }
}

}  // namespace

std::array<Heading, 3> headings(const FrameState& st) {
  // Without an animat (a BG trace) there is no motor command: overlay.heading_rad is then the
  // ventral readout and is drawn once, as the ventral choice.
  return {Heading{"plan", st.map.planned_direction_rad, palette::kPlan, Tag::PlannedDirection},
          Heading{"ventral choice", st.ventral.heading_rad, palette::kVentralChoice, Tag::VentralHeading},
          Heading{"motor command", st.animat.present ? st.overlay.heading_rad : std::nullopt, palette::kMotor, Tag::MotorHeading}};
}

void build_world(Builder& b, const FrameState& st, const RenderOptions& o, const WorldPixels& wm) {
  if (o.layers & kLayerWorld) build_walls_and_resources(b, st, wm);
  if (o.layers & kLayerTrajectories) build_trajectories(b, st, o, wm);
  if (o.layers & kLayerMap) build_map(b, st.map, wm);
  if (st.animat.present) build_animat(b, st, o, wm);
  if (o.layers & kLayerWorld) build_scale_bar(b, st, wm);
}

}  // namespace animat::render::detail
