// Options shared by every subcommand that simulates a scene (run, view, experiment runs):
// the scene, condition, seed, duration and overrides of the scene's initial state.
#pragma once
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "sim/runner.hpp"
#include "world/scene.hpp"

namespace animat::app {

struct RunArgs {
  std::string scene;
  std::string condition = "A";
  std::string seed;  // empty: the scene's; parse_seed (CLI11 would wrap "-1" into an unsigned)
  std::string duration;  // empty: the scene protocol's max_duration_s
  std::string tick = "0.05s";
  std::string phase = "test";
  std::string map_in;
  world::StateOverrides overrides;  // --E, --Ep, --fear, --w-plan, --w-taxon-ep
  bool stop_on_reload_ep = false;
  std::string stand = "usable";
  std::string ventral_readout = "relative";
  std::optional<double> ventral_threshold, ventral_margin, dorsal_threshold;
  // run-only
  std::string out = "out/run";
  std::string sample = "0.1s";
  bool channels = false;
  std::string map_out;
};

void add_run_options(CLI::App* sub, RunArgs& a);

// The one rule for a run's --seed (run, view, render, sense): any 64-bit number, so every seed
// an experiment derives (runs.csv) replays. Digits only; InputError naming `option` otherwise.
std::uint64_t parse_seed(const std::string& text, const std::string& option = "--seed");

// The words of --condition (A, B) and --phase (mapping, test), read in one place for run, view,
// render and sense: InputError naming the option otherwise.
sim::Condition parse_condition(const std::string& text);
world::Phase parse_phase(const std::string& text);

struct RunSetup {
  world::Scene scene;
  sim::SimParams params;
  sim::StopRule rule;
};

// Validates everything (InputError naming the option or the scene key) before anything runs.
RunSetup make_run_setup(const RunArgs& a);

// For the closing line of run and render: a test-phase run of a scene whose tests start from a
// pre-built map (protocol.mapping_duration_s > 0), run without one, gets "; without a map: ...
// (hint)", so that an animat that explores on its own is not taken for the experiment's test.
std::string unmapped_test_note(const world::Scene& scene, const sim::RunSettings& run, const std::string& hint);

}  // namespace animat::app
