// The low-level obstacle-avoidance reflex (paper, "The animat": "the sonars are used by a low
// level obstacle avoidance reflex which overrides any decision taken by the BG model when the
// animat comes too close to obstacles"). The paper gives no details; this is our rule.
//
// A pure function of the 8 sonar readings (distances from the animat's centre; sonar i looks
// at body direction i * 45 deg), the compass heading, the command it may override, and the
// reflex's memory from the previous step (whether it was overriding, which way it turned):
//   1. A command that does not translate is never overridden (standing still is safe).
//   2. Each sonar closer than `influence_m` pushes the animat away from its direction with a
//      weight rising linearly from 0 there to 1 at `contact_m` (the body's edge plus Box2D's
//      skin). Trigger: a push from the front half (sonars at 0, +-45, +-90 deg), or too little
//      room in the commanded direction: the sonar nearest to it below `command_clear_m`, or,
//      while the reflex is already overriding, below `release_m` (optional hysteresis, off by
//      default: release_m = command_clear_m. With release_m = 1 m the command takes over
//      again only when it points at real room, and under long-held random commands 1 run in
//      160 got stuck instead of 14, but the trajectories change, and the navigation tests in
//      tests/nav_test.cpp were built on the default: switch it on together with them).
//      No trigger: no override.
//   3. Desired direction: the commanded unit vector plus `repulsion_gain` times the summed
//      push (summing all sonars averages their +-0.10 m errors out). When the two nearly
//      cancel (a command straight into a wall), the animat slides along the obstacle:
//      perpendicular to the push, on the command's side, or (a tie) on the side it was
//      already turning to, else the left. If nothing pushes but the commanded direction is
//      blocked, the sonar direction with room (the trigger's threshold) nearest to the
//      command, ties to the one nearer straight ahead; none with room: the longest reading.
//   4. Override, in the body frame then made allocentric with the compass: a direction within
//      `turn_cap_rad` (90 deg) of the heading is headed for directly; one farther round is
//      approached by asking for 90 deg to one side, the side the reflex was already turning
//      to if it was, else the direction's side. The cap keeps the turn's direction
//      unambiguous under the +-10 deg compass error, and the memory stops the animat
//      dithering between a left and a right turn when the way out is behind it. (Smaller caps
//      make the animat arc forward while it turns, into the walls: measured worse.)
//      Translate only if sonar 0 reads at least `front_stop_m` (the world's turning law
//      slows the animat anyway while the new heading is far off).
// Defaults: corridors in our scenes are 1.2 m wide; at the centre of a 1.2 m corridor the side
// sonars read 0.6 m, so influence_m = 0.45 m lets the animat run down the middle untouched.
// front_stop_m = 0.30 m leaves 0.15 m to the body, more than the sonar error.
// tests/animat_test.cpp drives every shipped scene for 10 simulated minutes under random
// commanded headings and checks the paper-issue criteria (never more than 5 s in contact
// with a wall, never less than 0.5 m travelled in 30 s); see there for the command streams
// and the rates measured over other seeds.
#pragma once
#include <array>
#include <optional>

#include "animat/perception.hpp"
#include "world/world.hpp"

namespace animat {

struct ReflexParams {
  double influence_m = 0.45;
  double contact_m = 0.16;
  double repulsion_gain = 2.0;
  double command_clear_m = 0.50;
  double release_m = 0.50;
  double turn_cap_rad = world::deg_to_rad(90.0);
  double front_stop_m = 0.30;
};

// The reflex's memory between steps: the side it is turning to (+1 left, -1 right, 0 none).
struct ReflexState {
  int turn_side = 0;
  bool active = false;  // overriding at the previous step
};

struct ReflexOutput {
  std::optional<world::MotorCommand> command;  // the override, or none
  ReflexState next;                             // pass to the next step
};

ReflexOutput avoidance_reflex(const ReflexParams& p, const std::array<double, kSonars>& sonar_m,
                              double compass_heading_rad, const world::MotorCommand& cmd,
                              const ReflexState& previous = {});

}  // namespace animat
