#include "sim/traps.hpp"

#include <cmath>

#include "sim/simulation.hpp"

namespace animat::sim {

namespace {
bool reloading(const SimState& s) {
  if (s.dorsal_act < 0) return false;
  const ResourceType t = s.dorsal_act == control::kReloadE ? ResourceType::E : ResourceType::Ep;
  return s.perception.usable[static_cast<int>(t)];
}
}  // namespace

void TrapMeter::observe(const SimState& s, double tick_s) {
  if (s.reflex) reflex_s_ += tick_s;
  const double dx = s.pose.x_m - ref_x_, dy = s.pose.y_m - ref_y_;
  if (!started_ || reloading(s) || std::hypot(dx, dy) > p_.stuck_radius_m) {
    started_ = true;
    ref_x_ = s.pose.x_m, ref_y_ = s.pose.y_m, ref_t_ = s.t_s;
    return;
  }
  const double held = s.t_s - ref_t_;
  if (held >= p_.stuck_min_s) stuck_s_ += held - tick_s < p_.stuck_min_s ? held : tick_s;
}

}  // namespace animat::sim
