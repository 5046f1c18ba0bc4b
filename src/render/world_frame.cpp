#include "render/world_frame.hpp"

#include "core/angles.hpp"

namespace animat::render {

namespace {
ResourceType type_of(animat::ResourceType t) {
  switch (t) {
    case animat::ResourceType::E: return ResourceType::E;
    case animat::ResourceType::Ep: return ResourceType::Ep;
    case animat::ResourceType::DA: return ResourceType::DA;
  }
  return ResourceType::E;
}
ResourceStatus status_of(world::ResourceState s) {
  switch (s) {
    case world::ResourceState::Present: return ResourceStatus::Present;
    case world::ResourceState::Absent: return ResourceStatus::Absent;
    case world::ResourceState::Exhausted: return ResourceStatus::Exhausted;
  }
  return ResourceStatus::Present;
}
}  // namespace

FrameState world_frame(const world::World& w) {
  FrameState s;
  const world::Scene& sc = w.scene();
  s.arena_min_m = {0, 0};
  s.arena_max_m = {sc.width_m, sc.height_m};
  for (const world::Wall& wall : w.walls()) s.walls.push_back({{wall.a.x, wall.a.y}, {wall.b.x, wall.b.y}, static_cast<double>(wall.gray)});
  for (const world::Resource& r : w.resources()) {
    Resource out;
    out.type = type_of(r.spec.type);
    out.centre_m = {r.spec.centre.x, r.spec.centre.y};
    out.size_m = r.spec.size_m;
    out.status = r.removed ? ResourceStatus::Absent : status_of(r.state);
    out.label = r.spec.label;
    s.resources.push_back(std::move(out));
  }
  const world::Pose p = w.pose();
  s.animat.present = true;
  s.animat.position_m = {p.x_m, p.y_m};
  s.animat.heading_rad = p.heading_rad;
  s.animat.radius_m = w.radius_m();
  s.animat.sonar_range_max_m = sc.sensors.sonar_range_m;
  s.overlay.t_s = w.time_s();
  return s;
}

void fill_perception(FrameState& s, const Perception& p, double sonar_range_max_m) {
  s.animat.camera_gray.assign(p.camera_gray.begin(), p.camera_gray.end());
  s.animat.camera_sector0_rad = 0;
  s.animat.sonar.clear();
  for (int i = 0; i < kSonars; ++i)
    s.animat.sonar.push_back({p.compass_heading_rad + i * 2 * kPi / kSonars, p.sonar_m[i]});
  s.animat.sonar_range_max_m = sonar_range_max_m;
}

}  // namespace animat::render
