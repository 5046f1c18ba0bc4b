// Trap meters of a run (issue "The paper's five results, robust on any seed"): how long the
// animat was stuck and how long the avoidance reflex overrode the BG. Ground truth (pose), for
// the metrics only; the model never reads them.
//
// Stuck: the animat stayed within `stuck_radius_m` (0.5 m) of one point for at least
// `stuck_min_s` (60 s) while not reloading. The meter keeps a reference point; leaving the disc
// around it, or reloading (a dorsal act executed with its resource in reach), moves the
// reference to the current position and restarts the clock. Once the clock reaches
// stuck_min_s, those 60 s and every further tick until the next restart count as stuck.
// Reflex: the time during which the avoidance reflex overrode the BG's command (`reflex`
// column of trace.csv): pushing along or against walls.
#pragma once

namespace animat::sim {

struct SimState;

struct TrapParams {
  double stuck_radius_m = 0.5;
  double stuck_min_s = 60.0;
};

class TrapMeter {
 public:
  explicit TrapMeter(TrapParams p = {}) : p_(p) {}
  void observe(const SimState& s, double tick_s);  // after every tick
  double stuck_s() const { return stuck_s_; }
  double reflex_s() const { return reflex_s_; }

 private:
  TrapParams p_;
  bool started_ = false;
  double ref_x_ = 0, ref_y_ = 0, ref_t_ = 0;
  double stuck_s_ = 0, reflex_s_ = 0;
};

}  // namespace animat::sim
