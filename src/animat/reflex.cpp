#include "animat/reflex.hpp"

#include <algorithm>
#include <cmath>

namespace animat {

ReflexOutput avoidance_reflex(const ReflexParams& p, const std::array<double, kSonars>& s, double compass,
                              const world::MotorCommand& cmd, const ReflexState& previous) {
  if (!cmd.translate) return {};
  constexpr double step = world::kTwoPi / kSonars;
  const double rel = world::wrap_pi(cmd.heading_rad - compass);  // commanded direction, body frame
  const int k_cmd = (static_cast<int>(std::lround(rel / step)) % kSonars + kSonars) % kSonars;

  // Repulsion from every sonar closer than influence_m, growing to 1 at contact_m.
  world::Vec2 rep{0, 0};
  bool front = false;
  for (int i = 0; i < kSonars; ++i) {
    const double c = std::clamp((p.influence_m - s[i]) / (p.influence_m - p.contact_m), 0.0, 1.0);
    if (c <= 0) continue;
    rep = rep - c * world::unit(i * step);
    const int off = std::min(i, kSonars - i);  // sonars 0, +-45, +-90 deg: the front half
    front = front || off <= 2;
  }
  // Hysteresis: once overriding, the command needs release_m of room to take over again.
  const double room = previous.active ? p.release_m : p.command_clear_m;
  const bool toward = s[k_cmd] < room;
  if (!front && !toward) return {};

  // Desired direction: the command plus the weighted repulsion; when they cancel, slide
  // along the obstacle (perpendicular to the repulsion) on the side already turning to.
  const world::Vec2 att = world::unit(rel);
  world::Vec2 d = att + p.repulsion_gain * rep;
  const double rn = world::norm(rep);
  if (world::norm(d) < 0.25 && rn > 0) {
    // The perpendicular nearer to the command; a tie (command straight at the obstacle)
    // goes to the side the animat was turning to, else the left.
    const world::Vec2 p1{rep.y, -rep.x};
    const double d1 = world::dot(p1, att);
    int side = d1 > 1e-9 ? 1 : d1 < -1e-9 ? -1 : 0;
    if (side == 0) {
      const int want = previous.turn_side != 0 ? previous.turn_side : 1;
      side = (std::atan2(p1.y, p1.x) >= 0 ? 1 : -1) == want ? 1 : -1;
    }
    d = side * p1;
  }
  if (toward && rn == 0) {
    // Room ahead but the command points at a near obstacle: go for the sonar direction with
    // the most room that is nearest to the command.
    int best = 0;
    double best_gap = 1e9;
    for (int i = 1; i < kSonars; ++i)
      if (s[i] > s[best]) best = i;  // if none has room: the longest reading
    for (int i = 0; i < kSonars; ++i) {
      if (s[i] < room) continue;
      const double gap = std::abs(world::wrap_pi(i * step - rel));
      // Ties: the direction nearer to straight ahead (less turning).
      const bool tie = std::abs(gap - best_gap) < 1e-9 && std::min(i, kSonars - i) < std::min(best, kSonars - best);
      if (gap < best_gap - 1e-9 || tie) best = i, best_gap = gap;
    }
    d = world::unit(best * step);
  }
  double beta = std::atan2(d.y, d.x);
  ReflexOutput out;
  out.next.active = true;
  if (std::abs(beta) > p.turn_cap_rad) {
    const int side = previous.turn_side != 0 ? previous.turn_side : (beta >= 0 ? 1 : -1);
    beta = side * p.turn_cap_rad;
    out.next.turn_side = side;
  }
  world::MotorCommand c;
  c.heading_rad = world::wrap_pi(compass + beta);
  c.translate = s[0] >= p.front_stop_m;
  c.rotate = true;
  out.command = c;
  return out;
}

}  // namespace animat
