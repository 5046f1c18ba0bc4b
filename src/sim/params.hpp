// The parameters of one simulation, in two parts a reader can tell apart at a glance:
//
//   ModelParams  the model: what a reproduction fixes once for every run and every experiment
//                (README's "Choices where the paper is silent", the why and the measurements in
//                src/sim/README.md). Its defaults are the simulation's, which differ from the
//                modules' own where a choice says so (simulation_nav_params, simulation_readout).
//   RunSettings  the settings of one run: which condition, seed, rates and phase, which
//                resources are absent, which map it starts from, and the overrides of the
//                scene's initial state (the protocol's rows, the command line's --E/--Ep/...).
//
// SimParams holds one of each and Simulation takes it whole: the command line (RunSetup), an
// experiment's RunSpec and the run log carry a run as one value; a protocol row changes `run`
// only. The command line may replace model choices to try others (--stand, --ventral-readout,
// the thresholds). The scene is the third input; RunSettings::overrides replaces parts of it.
//
// Validation is one path per part of RunSettings, shared by the command line and the
// constructor: step_error (tick_s, bg_dt_s; simulation.hpp) and world::override_error (the
// overrides, the scene's ranges). ModelParams are code, not input: they are not validated.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "animat/reflex.hpp"
#include "bg/readout.hpp"
#include "nav/params.hpp"
#include "world/geometry.hpp"
#include "world/scene.hpp"

namespace animat::sim {

enum class Condition { A, B };  // experiment 1: A taxon + planning (map), B taxon only (no map)

inline nav::NavParams simulation_nav_params() {
  nav::NavParams p;
  p.expl_focus = true;
  p.expl_frontier_height = 1.0;
  p.expl_random_height = 1.0;
  p.expl_random_height_mapped = 1.0;
  p.closure_link_checked = true;  // no planned path through a wall after a wrong estimate
  p.plan_sonar_min = true;        // no string pulled past a wall end
  p.links_checked = true;         // no link through a wall, whatever made it
  p.link_sonar_chord = true;      // ...nor past a wall met obliquely
  p.hebb_learn_radius_m = 0.5;    // goals where the resource is usable
  p.plan_arrive_m = 1.0;          // the last metre belongs to the taxon
  p.plan_visibility_from_target = true;  // the aim does not turn with the body
  p.plan_start_keep_m = 0.5;      // no flip between two routes of nearly equal length
  p.expl_local_keep_min = 0.05;   // no flip between local novelty and a frontier
  p.lost_after_s = 10.0;          // a stale estimate beyond a thin wall is dropped...
  p.lost_radius_m = 1.5;          // ...for a node near it, not a look-alike across the map
  p.plan_goal_centre = true;      // no plan-less stand on a goal node away from the resource
  p.hebb_forget_rate_per_s = 0.06;  // exp 2.2: forgetting in the middle of 60-300 s (the paper: "the gain")
  p.expl_keep_reach_margin_m = 0.25;  // no focus lost to the sonar noise (a turn on the spot)
  p.expl_keep_free_memory_s = 5.0;   // ...nor to a beam grazing a wall end as the body turns
  p.expl_keep_free_after_s = 10.0;   // ...on the spot
  p.frontier_sonar_min = true;    // no frontier seen past a wall corner (mapping runs stuck on one)
  p.frontier_sonar_axes = true;  // ...nor a corridor seen down one beam left unmapped (exp 3.1 maps)
  p.link_isolated_to_anchor = true;  // no map in pieces (routes from the start to every goal)
  p.link_isolated_seen_free = true;  // ...nor a link to an anchor across a wall (exp 1 deaths)
  p.expl_visited_m = 0.5;         // no novelty where the animat has been (exp1 deaths along a wall)
  p.plan_skip_passed = true;      // no plan pointing back at a node the animat has passed (T-maze)
  p.plan_danger_sigma_rad = 0.6;  // the danger inhibits the route past it, not 20 deg beside it
  p.plan_danger_at_centre = true;  // ...pointing at the dangerous area, not at its nearest node
  p.map_start_sigma_m = 0.3;      // a test starts where its map's run started, not lost
  p.route_block_after_s = 30.0;   // no push against a wall toward a node misplaced beyond it (exp1)
  p.random_walk_blocked_mapped_m = 0.9;  // a map's walk leaves a corridor's wall further off (T-maze maps)
  return p;
}

// The simulation's readout: the preset's thresholds, the ventral one relative to the loop.
inline bg::ReadoutParams simulation_readout() {
  bg::ReadoutParams r;
  r.ventral_reference = bg::ReadoutParams::VentralReference::LoopMax;
  return r;
}

// The model's choices, fixed by a reproduction (README, "Choices where the paper is silent").
struct ModelParams {
  // Navigation parameters; use_map is set from the run's condition. The simulation's defaults
  // differ from NavParams' (src/sim/README.md, "Choices where the paper is silent"): Expl
  // focused on one direction, and the frontier and random-walk bumps at full height, because
  // Expl enters the ventral salience as 0.25 Expl and a weaker or flat drive disinhibits no
  // channel; closure links checked and conservative string pulling (simulation_nav_params).
  nav::NavParams nav = simulation_nav_params();
  ReflexParams reflex;
  // When the motor command does not translate although the ventral readout gives a heading
  // (src/sim/README.md, "Stand rule"): Never = the paper's model, the
  // trans-subthalamic shunt alone stops the animat; Selected = while any dorsal act is executed;
  // Usable = while the executed act's resource is in reach (A(res) = 1, a perception variable),
  // so an act selected metres away (the appendix's mProx terms) does not freeze the animat.
  enum class StandRule { Never, Selected, Usable };
  StandRule stand = StandRule::Usable;
  // The BG readout: the scene's bg_preset's, with the ventral reference below (README,
  // "Ventral readout"); nullopt keeps the preset's.
  std::optional<bg::ReadoutParams> readout = simulation_readout();
  // Turning in place keeps its side until the target is within 90 deg (world::World, the
  // kinematics note): a command flickering between two far-apart headings otherwise pinned the
  // animat on the spot (measured in exp1).
  bool turn_commit = true;
  // The BG's command does not translate while its heading is more than this from the compass
  // heading: the animat turns in place first (Simulation::end_tick, the no-orbit rule). The
  // paper gives speeds, no motor law.
  double max_drive_error_rad = world::deg_to_rad(75.0);
};

// The settings of one run (the command line's options, an experiment's row).
struct RunSettings {
  Condition condition = Condition::A;
  std::uint64_t seed = 1;        // every random stream of the run derives from it
  double tick_s = 0.05;          // world, senses and navigation step (simulation.hpp's note)
  double bg_dt_s = 0.001;        // BG step (MODEL.md §1 reference)
  world::Phase phase = world::Phase::Test;
  std::vector<std::string> absent;  // resource labels removed for the whole run
  world::StateOverrides overrides;  // of the scene's initial state and weights (protocol rows, CLI)
  std::string map_in;            // load this map before the first tick (experiments 2 and 3)
};

struct SimParams {
  RunSettings run;
  ModelParams model;
};

}  // namespace animat::sim
