// Running one simulation to its end and recording it (`animat run`, experiments).
//
// Files of a recorded run (all written through AtomicFile: complete, or absent after an error;
// trace.csv.partial and events.csv.partial are flushed about every second of wall time, so a
// killed process (SIGKILL) leaves them holding whole rows up to about its last second, the
// last line cut if the kill landed inside a write):
//   trace.csv    one row per sample period (at t = k * sample, k >= 1): t,x_m,y_m,heading_deg,est_x_m,est_y_m,E,Ep,D,
//                m_E,m_Ep,m_BKA,m_DA,dorsal_act,heading_cmd_deg,map_nodes,reflex
//                [, dorsal.ep.K ..., ventral.ep.K ..., dorsal.s.K ..., ventral.s.K ... with channels:
//                 EP/SNr outputs, then the saliences of the last BG step, persistence included]
//   events.csv   t,event,detail
//   summary.json scene, seed, condition, survival_s, end_cause, first_reload_resource (null:
//                never reloaded), reload_ep_resource (a run ended by --stop-on-reload-ep), distance_m,
//                stuck_s and reflex_s (sim/traps.hpp), map_nodes, blocked_links, ticks,
//                wall_s, sim_to_wall (simulated-to-wall ratio), error (non_finite only)
// est_x_m/est_y_m are the navigation's estimate moved into the world frame (the map's frame is
// the start position with the compass axes); heading_cmd_deg is empty when the animat does
// not translate; dorsal_act is ReloadE, ReloadEp or none.
#pragma once
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/csv.hpp"
#include "sim/simulation.hpp"

namespace animat::sim {

struct StopRule {
  double max_duration_s = 14400;   // paper: four hours
  bool stop_on_reload_ep = false;  // experiments 2 and 3: stop when ReloadE_P is activated...
  bool stop_needs_usable = true;   // ...with an E_P resource in reach (runner.cpp)
};

struct RunSummary {
  std::string scene;
  std::uint64_t seed = 0;
  std::string condition;  // "A" or "B"
  double survival_s = 0;  // simulated time at the end
  EndCause cause = EndCause::None;
  std::string first_reload_resource;  // empty: never reloaded
  std::string reload_ep_resource;     // stop_on_reload_ep: label of the usable E_P, "none" if out of reach
  double distance_m = 0;
  double wall_s = 0;
  double sim_to_wall = 0;
  long ticks = 0;
  int map_nodes = 0;
  int blocked_links = 0;  // links dropped from planning: routes into a wall (nav, route_block_after_s)
  double stuck_s = 0;   // TrapMeter (sim/traps.hpp): within 0.5 m for >= 60 s, not reloading
  double reflex_s = 0;  // the avoidance reflex overrode the BG
  std::string error;  // NonFinite: the message
};

class Recorder {
 public:
  // Creates DIR if needed; throws InputError if it cannot be written. Destroyed without
  // finish() (an error), it removes its partial files and the folders it created if empty.
  Recorder(const std::string& dir, double sample_s, bool channels);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;
  void record(const Simulation& sim);  // after each tick
  void finish(const RunSummary& summary);  // writes summary.json and commits every file

 private:
  std::string dir_;
  std::vector<std::string> created_;  // folders made by the constructor, deepest last
  bool finished_ = false;
  double sample_s_, next_sample_s_ = 0.0, last_flush_s_ = 0.0;
  bool channels_;
  std::unique_ptr<AtomicFile> trace_, events_;
  std::string buf_, ebuf_;
  void row(const Simulation& sim);
  void write_out();
};

// Runs until death, the stop rule or `interrupt` becomes true. `on_tick` (optional) is called
// after every tick with the simulation (capture, progress). Non-finite state (NonFiniteState,
// caught alone: any other exception, an InputError included, goes on to the caller) ends the run
// with cause NonFinite and the message in summary.error.
RunSummary run_to_end(Simulation& sim, const StopRule& rule, Recorder* rec, const std::atomic<bool>* interrupt,
                      const std::function<void(const Simulation&)>& on_tick = {});

std::string summary_json(const RunSummary& s);

// The run's state at its end into `out`: survival, first reload, distance, ticks, the map's
// nodes and dropped links (run_to_end's and Session::summary's).
void add_end_state(const SimState& s, RunSummary& out);

}  // namespace animat::sim
