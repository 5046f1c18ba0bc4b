// Adapter from a finished Simulation tick (src/sim) to the renderer's FrameState: the world,
// the perception, the trajectories (true, and the navigation's estimate in the world frame),
// the topological map, both BG loops and the overlay. Trajectories and the overlay histories
// need the past, so the builder observes every tick; frame() only reads.
#pragma once
#include <deque>

#include "render/frame_state.hpp"
#include "sim/simulation.hpp"

namespace animat::render {

class SimFrameBuilder {
 public:
  // Keeps `trail_s` of trajectory and `history_s` of E, E_P, D history (sampled every
  // `sample_s`).
  explicit SimFrameBuilder(double trail_s = 600, double history_s = 600, double sample_s = 1.0);
  void observe(const sim::Simulation& s);
  FrameState frame(const sim::Simulation& s, double speed_factor, const std::string& caption = "") const;

 private:
  double trail_s_, history_s_, sample_s_, next_sample_s_ = 0;
  std::deque<TrajectoryPoint> truth_, estimate_;
  std::deque<float> e_, ep_, d_;
};

}  // namespace animat::render
