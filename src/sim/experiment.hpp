// The paper's experiments as protocols (section "Experiments"; MODEL.md §6), run over seeded
// runs on J worker threads. Results do not depend on J: every run's seed derives from the
// scene seed, the row and the replicate index, and rows are stored by run index.
//
//   exp1            exp1.json, conditions A (taxon + planning) and B (taxon only), 10 runs
//                   each, E = E_P = 1, 4 h cap, a run ends at death. Mann-Whitney U, exact p.
//   exp2_new        exp2_new.json: map built with E_P2 absent (mapping phase), then 15 tests
//                   per (W_plan, W_taxon) row of Table 2 and 10 control tests without E_P2;
//                   E = 1, E_P = 0.5; a test stops at ReloadE_P. Counts of E_P1 / E_P2.
//   exp2_exhausted  exp2_exhausted.json: map built with E_P2 present, E_P2 removed in 15 tests;
//                   forgetting time = test duration - duration of the most direct path from
//                   the start to E_P1 via E_P2 (the paper: 46 s; ours measured by driving it).
//   exp3_danger     exp3_danger.json: 20 tests per row E_P = 0.5 and 0.1, F = 0.2, and the
//                   control exp3_nodanger.json (no DA). Fisher's exact test.
//   exp3_tmaze      exp3_tmaze_{1,1.5,2}.json: 15 tests per ratio, E = E_P = 0.5; left (Ep1)
//                   versus right (Ep2 beside E).
// The pre-built map of experiments 2 and 3: one mapping run per scene (Phase::Mapping,
// condition A, E = E_P = 1 so that nothing but exploration drives it, for the protocol's
// mapping_duration_s), saved and loaded by every test.
#pragma once
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/runner.hpp"

namespace animat::sim {

std::vector<std::string> experiment_names();

// Experiment 1's two rows (row index = Condition: 0 A, 1 B), named once for runs.csv, the
// analysis and the report's figures.
inline constexpr const char* kExp1RowLabels[2] = {"A: taxon + planning", "B: taxon only"};

struct RunSpec {
  int index = 0;      // position in the experiment's run list
  int row = 0;        // row of the table (condition, weight row, ratio, control)
  std::string row_label;
  int replicate = 0;
  int scene = 0;      // index into ExperimentPlan::scenes
  SimParams params;
  StopRule rule;
};

struct MappingSpec {
  int scene = 0;
  std::uint64_t seed = 0;
  double duration_s = 0;
  std::string map_path;
};

struct ExperimentPlan {
  std::string name;
  std::vector<world::Scene> scenes;
  std::vector<std::string> scene_paths;
  std::vector<MappingSpec> mappings;
  std::vector<RunSpec> runs;
  std::vector<std::string> row_labels;
  int seed_index = 0;  // which of the scene seeds (see scene_seed)
  std::optional<std::uint64_t> scene_seed_value;  // set: every scene's `seed` is this (--scene-seeds)
  bool map_per_test = false;  // every test of experiments 2 and 3 from its own map (own mapping seed)
};

// runs_override > 0 replaces every row's run count; runs_scale multiplies the paper's counts
// (rounded, at least 1). Map files go to out_dir/maps/. seed_index 0 keeps every scene's own
// `seed`; k > 0 replaces it by scene_seed(seed, k): N indices give N maps and run sets
// (`animat reproduce --seeds N`). map_per_test gives every test of experiments 2 and 3 a map
// of its own (its own mapping seed) instead of one map per scene (`--map-per-test`).
// scene_seed_value, when set, replaces every scene's `seed` by itself instead (as editing the
// scene files would; `--scene-seeds`), whatever seed_index is.
ExperimentPlan plan_experiment(const std::string& name, const std::string& scenes_dir, int runs_override,
                               double runs_scale, const std::string& out_dir, int seed_index = 0,
                               bool map_per_test = false, std::optional<std::uint64_t> scene_seed_value = std::nullopt);
// The k-th scene seed: the scene's own for k = 0, else derived from it (deterministic).
std::uint64_t scene_seed(std::uint64_t own, int seed_index);

struct RunRow {
  int index = 0, row = 0, replicate = 0;
  std::string row_label, scene, condition, end_cause, choice, first_reload;
  std::uint64_t seed = 0;
  double survival_s = 0, distance_m = 0, wall_s = 0;
  double stuck_s = 0, reflex_s = 0;  // RunSummary (sim/traps.hpp)
};

using Progress = std::function<void(int done, int total)>;

// The protocol mapping run's simulation, set up in one place: Phase::Mapping, condition A,
// E = E_P = 1 (nothing but exploration drives it), the exp1_2 ventral weights whatever the
// scene's preset, from `seed`; `nav` replaces the navigation parameters (the trap tests').
std::unique_ptr<Simulation> mapping_simulation(const world::Scene& scene, std::uint64_t seed,
                                               const nav::NavParams& nav = simulation_nav_params());
// One protocol mapping run (mapping_simulation) of `scene` for duration_s, its map saved to
// map_path unless `interrupt` cut it (returns whether it saved); the seed of a scene's mapping
// run is mapping_seed(scene). `animat render --protocol-map` uses the same run.
bool run_mapping(const world::Scene& scene, std::uint64_t seed, double duration_s, const std::string& map_path,
                 const std::atomic<bool>* interrupt = nullptr);
std::uint64_t mapping_seed(const world::Scene& scene);
// Builds the maps the plan needs, skipping those already on disk (the caller checks that the
// folder holds this plan: sim/run_log.hpp). A mapping run cut by `interrupt` saves no map.
void run_mappings(const ExperimentPlan& plan, int jobs, const Progress& progress,
                  const std::atomic<bool>* interrupt = nullptr);
// Runs the runs with index % shard_count == shard_index (all runs: 0 / 1) that are not in
// `done` (the finished rows of an earlier attempt). `on_finished` is called with each new row
// as soon as its run ends (from any worker; serialised). A run cut by `interrupt` is not a
// result: it is dropped, so fewer rows come back. Returns done + the new rows, by run index.
std::vector<RunRow> run_experiment(const ExperimentPlan& plan, int jobs, int shard_index, int shard_count,
                                   const std::atomic<bool>* interrupt, const Progress& progress,
                                   const std::vector<RunRow>& done = {},
                                   const std::function<void(const RunRow&)>& on_finished = {});
// The runs of one shard (index % shard_count == shard_index).
int shard_size(const ExperimentPlan& plan, int shard_index, int shard_count);

// Per-run rows as CSV and back (for `animat merge`).
std::string rows_csv(const std::vector<RunRow>& rows);
std::vector<RunRow> parse_rows_csv(const std::string& text, const std::string& file);

// The analysis of the rows (analyse, write_experiment_outputs) is in sim/analysis.hpp.

}  // namespace animat::sim
