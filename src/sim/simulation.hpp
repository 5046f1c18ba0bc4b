// One simulated animat in one world: the whole model, advanced by Simulation::tick.
//
// A tick moves data one way (STYLE.md, "The shape of the program"):
//
//   world.step -> senses.read -> navigation.update -> motivations -> saliences
//     -> BG loops (tick_s / bg_dt_s steps of the reference integrator, persistence closed
//        through each loop's P at every BG step) -> readouts (dorsal act, ventral heading)
//     -> avoidance reflex -> motor command -> metabolism
//
// Rates (the paper gives none): the world, the senses and the navigation run once per tick
// (tick_s = 0.05 s, 20 Hz: the animat moves 2 cm and turns at most 0.5 deg per tick), the BG at
// bg_dt_s = 1 ms inside the tick with the tick's external saliences held. The motor command
// computed at the end of a tick drives the world during the next one.
//
// The state is one value (SimState) that the recorder, the renderer and the live window read
// after a tick, and never write. It holds everything a tick carries to the next one apart from
// what the world, the senses and the navigation own (the body and resources, the sensor noise
// streams, the map): E and E_P live in SimState::internal only, and the tick's bookkeeping (BG
// step, reflex memory, last resource states) sits beside them. Non-finite state stops the run
// with the tick number (NonFiniteState, core/errors.hpp).
//
// Its inputs are the scene (the world and its initial state) and SimParams (sim/params.hpp): the
// model (ModelParams, what a reproduction fixes) and the settings of this one run (RunSettings).
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "animat/perception.hpp"
#include "animat/reflex.hpp"
#include "animat/senses.hpp"
#include "bg/gpr.hpp"
#include "bg/presets.hpp"
#include "control/motivations.hpp"
#include "control/saliences.hpp"
#include "core/errors.hpp"
#include "core/event_kind.hpp"
#include "nav/navigation.hpp"
#include "sim/params.hpp"
#include "world/metabolism.hpp"
#include "world/scene.hpp"
#include "world/world.hpp"

namespace animat::sim {

struct SimEvent {
  double t_s = 0;
  EventKind kind = EventKind::Death;  // named in core/event_kind.hpp (events.csv's `event`)
  std::string detail;                 // act or resource label, node index
};

enum class EndCause { None, Death, MaxDuration, ReloadEp, Interrupted, NonFinite, Quit };  // Quit: a script or the window
const char* end_cause_name(EndCause c);

struct SimState {
  long tick = 0;
  double t_s = 0.0;
  world::Pose pose;                 // ground truth (renderer, metrics only)
  Perception perception;
  nav::NavOutput nav;
  control::InternalState internal;  // E, E_P, F, D
  control::Motivations motivations;
  control::Vec36 plan{};
  Eigen::ArrayXd dorsal_external, ventral_external;  // external saliences of this tick
  Eigen::ArrayXd dorsal_salience, ventral_salience;  // with persistence, last BG step
  bg::CoupledState bg;
  int dorsal_act = -1;              // control::kReloadE / kReloadEp / -1
  std::optional<double> bg_heading_rad;  // ventral readout
  double ventral_threshold = 0;     // the ventral readout's threshold T at this tick
  bool reflex = false;              // the avoidance reflex overrode the BG this tick
  world::MotorCommand motor;        // command for the next world step
  bool dead = false;
  double distance_m = 0.0;
  std::vector<SimEvent> events;     // events of this tick
  std::string first_reload_resource;  // label of the resource first reloaded from
  // What a tick compares with the last one.
  int bg_step = 0;                  // BG steps done in the current tick (step_bg); 0 between ticks
  ReflexState reflex_memory;        // the avoidance reflex's state after the last tick
  std::array<int, kResourceTypes> prev_usable{-1, -1, -1};  // usable resource per type (-1: none)
  std::vector<world::ResourceState> prev_resource_state;    // per resource, after the last tick
  explicit SimState(const bg::CoupledModel& m) : bg(m) {}
};

class Simulation {
 public:
  // Throws invalid_argument when a run setting is out of range (step_error, world::override_error).
  Simulation(const world::Scene& scene, const SimParams& params);
  ~Simulation();

  // One tick: the world step and everything after it. Called in the middle of a tick (after
  // step_bg), it finishes that tick: the remaining BG steps, the readouts and the rest.
  void tick();
  // One BG step of bg_dt_s (the live window's finest single step). The first BG step of a tick
  // runs stages 1-5 first (the world moves, the tick's saliences are computed); the last one
  // runs stages 7-10. In between, the world waits and the loops advance with the tick's
  // external saliences held, exactly as inside tick(): bg_substeps() calls of step_bg() equal
  // one tick(). Returns true when this step completed a tick.
  bool step_bg();
  int bg_step_in_tick() const { return state_.bg_step; }  // 0: between ticks
  int bg_substeps() const { return bg_substeps_; }
  const SimState& state() const { return state_; }
  const world::World& world() const { return *world_; }
  const nav::Navigation& navigation() const { return *nav_; }
  const world::Scene& scene() const { return scene_; }
  const SimParams& params() const { return params_; }
  const bg::BgPreset& bg_preset() const { return bg_preset_; }  // readout: the one in use
  const control::SalienceWeights& salience_weights() const { return weights_; }
  // This tick's ventral external salience split into the appendix's terms (frames show it).
  control::VentralTerms ventral_terms() const;

  // Live changes (the live window, scripts): parameters apart from state, applied between ticks.
  void set_salience_weights(const control::SalienceWeights& w) { weights_ = w; }
  void set_energy(double E, double Ep);
  void set_fear(double F) { state_.internal.fear = F; }
  // The Hebbian forgetting rate of the resource memory (the paper's "gain", NavParams).
  void set_hebbian_gain(double forget_rate_per_s);
  // A new resource (World::add_resource); returns its index.
  int add_resource(const world::ResourceSpec& spec);
  world::World& world_mut() { return *world_; }
  // The map, marked as built in this scene (nav::MapOrigin: its name and layout fingerprint).
  void save_map(const std::string& path) const {
    nav_->save_map(path, {scene_.name, world::layout_fingerprint(scene_)});
  }

 private:
  static control::SalienceInputs salience_inputs(const SimState& s);
  world::Scene scene_;
  SimParams params_;
  bg::BgPreset bg_preset_;
  control::SalienceWeights weights_;
  bg::CoupledModel bg_model_;
  std::unique_ptr<world::World> world_;
  std::unique_ptr<Senses> senses_;
  std::unique_ptr<nav::Navigation> nav_;
  SimState state_;
  int bg_substeps_ = 50;
  void begin_tick();
  void run_bg_steps(int count);
  void end_tick();
};

// "" when a run can step at tick_s with BG steps of bg_dt_s (tick_s in (0, 1] s, a whole number
// of BG steps), else what was expected: the constructor throws it, the command line reports it
// as --tick's error.
std::string step_error(double tick_s, double bg_dt_s);

// Whether the stand rule holds the animat still at this state (the executed dorsal act under
// ModelParams::stand): what the tick decides, and what a frame says.
bool stands_for_act(const SimState& s, ModelParams::StandRule rule);

// Deterministic 64-bit stream seeds derived from the run seed and a stream name.
std::uint64_t derive_seed(std::uint64_t seed, const char* stream);

}  // namespace animat::sim
