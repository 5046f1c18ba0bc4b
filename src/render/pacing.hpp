// Event-paced videos (issue 12): the video's speed (simulated seconds per video second) as a
// function of simulated time, for render::CaptureOptions::pacing.
//
//   speed(t) = min( base speed,
//                   slowmo speed   if an event of the chosen kinds lies within window_s of t,
//                   span / (words * s_per_word)   while a caption is shown )
//
// where a caption's span is how long it stays on screen in simulated time (until it ends or a
// later caption replaces it), so that each caption stays at least s_per_word video seconds per
// word. Events and caption times come from a first pass over the same (deterministic) run:
// EventLog observes its ticks.
#pragma once
#include <string>
#include <vector>

#include "sim/simulation.hpp"
#include "world/scene.hpp"

namespace animat::render {

// Event kinds --slowmo-on accepts: select (a dorsal act becomes selected or changes), reload
// (reload_start / reload_stop), reflex (the avoidance reflex takes over), node (a map node is
// created), resource (a resource is reached).
inline constexpr const char* kPacingKinds[] = {"select", "reload", "reflex", "node", "resource"};
// Parses a comma list of kinds; InputError(where) names the known ones.
std::vector<std::string> parse_pacing_kinds(const std::string& text, const std::string& where);

struct PacingOptions {
  double speed = 10;          // base speed
  double slowmo_speed = 0;    // around events; 0: no slow motion
  double window_s = 5;        // simulated seconds before and after an event
  std::vector<std::string> kinds{"select", "reload"};
  double s_per_word = 0.3;    // minimum video seconds per caption word; 0: captions ignored
};

// The times of one run's events of the chosen kinds.
class EventLog {
 public:
  explicit EventLog(std::vector<std::string> kinds);
  void observe(const sim::Simulation& sim);  // after every tick
  const std::vector<double>& times() const { return times_; }

 private:
  bool select_ = false, reload_ = false, reflex_ = false, node_ = false, resource_ = false;
  int last_act_ = -1;
  bool last_reflex_ = false;
  std::vector<double> times_;
};

class Pacing {
 public:
  Pacing(const PacingOptions& o, std::vector<double> event_times, std::vector<world::Caption> captions);
  double operator()(double t_s) const;

 private:
  PacingOptions o_;
  std::vector<double> events_;  // sorted
  struct Span {
    double t0, t1, max_speed;
  };
  std::vector<Span> captions_;
};

}  // namespace animat::render
