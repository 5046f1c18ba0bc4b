// Adapter from a finished Simulation tick (src/sim) to the renderer's FrameState: the world,
// the perception, the trajectories (true, and the navigation's estimate in the world frame),
// the topological map, both BG loops (salience split into drive and persistence), the overlay
// and the channel-disinhibition timeline. Trajectories, the overlay histories and the timeline
// need the past, so the builder observes every tick; frame() only reads.
#pragma once
#include <deque>

#include "render/caption_track.hpp"
#include "render/frame_state.hpp"
#include "sim/simulation.hpp"

namespace animat::render {

class SimFrameBuilder {
 public:
  // Keeps `trail_s` of trajectory and `history_s` of E, E_P, D history (sampled every
  // `sample_s`), and `timeline_s` of channel margins in columns of `timeline_sample_s` (each
  // column the largest margin of its ticks, so that a one-tick selection stays visible).
  explicit SimFrameBuilder(double trail_s = 600, double history_s = 600, double sample_s = 1.0, double timeline_s = 60,
                           double timeline_sample_s = 0.25);
  void observe(const sim::Simulation& s);
  // The caption is the scene's in effect (CaptionTrack: event captions at this run's events);
  // its band is reserved whenever the scene has captions (even between two).
  FrameState frame(const sim::Simulation& s, double speed_factor) const;
  const CaptionTrack& captions() const { return captions_; }

 private:
  double trail_s_, history_s_, sample_s_, next_sample_s_ = 0;
  double timeline_s_, timeline_sample_s_, next_column_s_ = 0;
  std::deque<TrajectoryPoint> truth_, estimate_;
  std::deque<float> e_, ep_, d_;
  std::deque<std::vector<float>> columns_;
  std::vector<float> column_;  // the column being filled
  int dorsal_channels_ = 0, ventral_channels_ = 0;
  CaptionTrack captions_;
  bool captions_ready_ = false;
  void observe_timeline(const sim::Simulation& s);
};

}  // namespace animat::render
