// Tests of src/sim: Simulation::tick and the runner on small inline scenes and on exp1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "render/frame_json.hpp"
#include "render/sim_frame.hpp"
#include "sim/experiment.hpp"
#include "sim/paper.hpp"
#include "sim/runner.hpp"
#include "sim/simulation.hpp"
#include "test_util.hpp"
#include "world/scene.hpp"
#include "core/errors.hpp"

using namespace animat;
using namespace animat::sim;

namespace {

// A 4 m x 3 m room; E and Ep resources side by side near the start.
world::Scene room(const std::string& resources, double E, double Ep) {
  const std::string text = R"({
    "name": "room", "arena": {"width_m": 4, "height_m": 3},
    "walls": [
      {"points": [[0,0],[4,0]], "gray": 60}, {"points": [[4,0],[4,3]], "gray": 90},
      {"points": [[4,3],[0,3]], "gray": 150}, {"points": [[0,3],[0,0]], "gray": 200}],
    "resources": [)" + resources + R"(],
    "start": {"x_m": 2.0, "y_m": 1.5, "heading_deg": 0},
    "internal": {"E": )" + std::to_string(E) + R"(, "Ep": )" + std::to_string(Ep) + R"(, "fear": 0},
    "saliences": {"preset": "exp1_2"},
    "seed": 3
  })";
  return world::parse_scene(text, "room.json");
}

std::string state_hash(const Simulation& sim) {
  const SimState& s = sim.state();
  std::size_t h = 0;
  auto mix = [&](double v) { h = h * 1000003u ^ std::hash<double>{}(v); };
  mix(s.pose.x_m), mix(s.pose.y_m), mix(s.pose.heading_rad), mix(s.internal.energy), mix(s.internal.potential_energy);
  for (int n = 0; n < bg::kNucleusCount; ++n) {
    for (int k = 0; k < s.bg.dorsal.y[n].size(); ++k) mix(s.bg.dorsal.y[n][k]);
    for (int k = 0; k < s.bg.ventral.y[n].size(); ++k) mix(s.bg.ventral.y[n][k]);
  }
  return std::to_string(h);
}

}  // namespace

TEST(Simulation, DeathAtZeroEnergyEndsTheRun) {
  // No resource: E = 0.01 lasts 0.01 * 1980 = 19.8 s.
  Simulation sim(room("", 0.01, 0.0), SimParams{});
  StopRule rule;
  rule.max_duration_s = 100;
  const RunSummary s = run_to_end(sim, rule, nullptr, nullptr);
  EXPECT_EQ(s.cause, EndCause::Death);
  EXPECT_NEAR(s.survival_s, 19.8, 0.06);
  EXPECT_TRUE(sim.state().dead);
  const long ticks = sim.state().tick;
  sim.tick();  // a dead animat does not change
  EXPECT_EQ(sim.state().tick, ticks);
}

TEST(Simulation, NonFiniteStateEndsTheRunWithItsTick) {
  // A NaN energy (the live window's set_energy takes any double) is caught after the tick that
  // carries it: the runner ends with NonFinite and the message, and does not count it as death.
  Simulation sim(room("", 0.5, 0.5), SimParams{});
  sim.tick();
  sim.set_energy(std::nan(""), 0.5);
  StopRule rule;
  rule.max_duration_s = 10;
  const RunSummary s = run_to_end(sim, rule, nullptr, nullptr);
  EXPECT_EQ(s.cause, EndCause::NonFinite);
  EXPECT_NE(s.error.find("non-finite simulation state at tick 2"), std::string::npos) << s.error;
  EXPECT_THROW(sim.tick(), NonFiniteState);  // the state stays non-finite; the exception is its own type
}

TEST(Simulation, RefusesWhatTheCommandLineRefuses) {
  // One check each (world::override_error, step_error) for the command line and the
  // constructor: an override out of its scene key's range and a step that is no whole number of
  // BG steps are refused here too, in the same words (cli_sim_test has the command line's).
  const world::Scene scene = room("", 0.5, 0.5);
  auto error = [&](const SimParams& p) {
    try {
      Simulation sim(scene, p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  SimParams p;
  p.run.overrides.fear = 1.5;
  EXPECT_EQ(error(p), "Simulation: overrides.fear: expected a number in [0, 1], got 1.5");
  p = SimParams{};
  p.run.overrides.E = 0.0;  // death
  EXPECT_EQ(error(p), "Simulation: overrides.E: expected a number in (0, 1], got 0");
  p = SimParams{};
  p.run.overrides.w_plan = 1.0;
  p.run.overrides.fear = 1.0;
  EXPECT_EQ(error(p), "accepted");
  p = SimParams{};
  p.run.tick_s = 0.0015;
  EXPECT_NE(error(p).find("expected a whole number of BG steps of 0.001 s"), std::string::npos) << error(p);
}

TEST(Simulation, ReloadsEpThenEWhenBothAreInReachAndNeeded) {
  // E and E_P squares both within 0.70 m of the start; E = 0.5, E_P = 0.1: m(E_P) = 0.9 wins
  // first (m(E) = 0.5 * sqrt(1 - 0.81) = 0.22); once E_P is full, m(E_P) = 0 and m(E) = 0.5.
  Simulation sim(room(R"({"type": "Ep", "centre_m": [2.0, 2.0]}, {"type": "E", "centre_m": [2.0, 1.0]})", 0.5, 0.1),
                 SimParams{});
  double first_ep = -1, first_e = -1;
  double ep_max = 0;
  for (int i = 0; i < 20 * 120 && first_e < 0; ++i) {
    sim.tick();
    for (const auto& e : sim.state().events) {
      if (e.kind == EventKind::ReloadStart && e.detail == "ReloadEp" && first_ep < 0) first_ep = e.t_s;
      if (e.kind == EventKind::ReloadStart && e.detail == "ReloadE" && first_e < 0) first_e = e.t_s;
    }
    ep_max = std::max(ep_max, sim.state().internal.potential_energy);
  }
  ASSERT_GE(first_ep, 0) << "never reloaded E_P";
  ASSERT_GE(first_e, 0) << "never reloaded E";
  EXPECT_LT(first_ep, first_e);
  EXPECT_GT(ep_max, 0.5);
  EXPECT_EQ(sim.state().first_reload_resource, "Ep1");
}

TEST(Simulation, StandsStillWhileADorsalActIsExecutedInReachOfItsResource) {
  Simulation sim(room(R"({"type": "Ep", "centre_m": [2.0, 2.0]})", 1.0, 0.1), SimParams{});
  int selected_ticks = 0;
  for (int i = 0; i < 20 * 60; ++i) {
    const world::Pose before = sim.state().pose;
    const bool was_selected = sim.state().dorsal_act >= 0;
    sim.tick();
    if (was_selected) {
      ++selected_ticks;
      // The command issued while the act was selected drove this world step.
      EXPECT_NEAR(sim.state().pose.x_m, before.x_m, 1e-6);
      EXPECT_NEAR(sim.state().pose.y_m, before.y_m, 1e-6);
    }
  }
  EXPECT_GT(selected_ticks, 20);
}

// E 1.6 m away (seen, not usable): the distance term 0.6 mProx(E) m(E) executes ReloadE before
// the animat is in reach. `usable` (the default) lets it walk on; `selected` freezes it there.
TEST(Simulation, StandRuleDecidesWhetherAnActExecutedAwayFromItsResourceStopsTheAnimat) {
  auto run = [](ModelParams::StandRule rule, int& moved_away, int& executed_away, bool& reached) {
    SimParams p;
    p.model.stand = rule;
    Simulation sim(room(R"({"type": "E", "centre_m": [3.6, 1.5]})", 0.3, 1.0), p);
    moved_away = executed_away = 0;
    reached = false;
    for (int i = 0; i < 20 * 40 && !reached; ++i) {
      const world::Pose before = sim.state().pose;
      const bool away = sim.state().dorsal_act == control::kReloadE &&
                        !sim.state().perception.usable[static_cast<int>(ResourceType::E)];
      sim.tick();
      if (away) {
        ++executed_away;
        if (std::hypot(sim.state().pose.x_m - before.x_m, sim.state().pose.y_m - before.y_m) > 1e-4) ++moved_away;
      }
      reached = sim.state().perception.usable[static_cast<int>(ResourceType::E)];
    }
  };
  int moved = 0, executed = 0;
  bool reached = false;
  run(ModelParams::StandRule::Usable, moved, executed, reached);
  EXPECT_GT(executed, 0);
  EXPECT_GT(moved, 0);
  EXPECT_TRUE(reached);
  run(ModelParams::StandRule::Selected, moved, executed, reached);
  EXPECT_GT(executed, 0);
  EXPECT_EQ(moved, 0);
  EXPECT_FALSE(reached);
}

// A frame splits the ventral drive into the salience equation's terms, which sum to it, and its
// JSON carries them by name.
TEST(Simulation, FrameSplitsTheVentralDriveIntoTerms) {
  Simulation sim(room(R"({"type": "Ep", "centre_m": [2.0, 2.0]})", 1.0, 0.1), SimParams{});
  render::SimFrameBuilder frames;
  for (int i = 0; i < 40; ++i) sim.tick(), frames.observe(sim);
  const render::FrameState f = frames.frame(sim, 1.0);
  ASSERT_EQ(f.ventral.terms.size(), 6u);
  double taxon_ep = 0.0;
  for (int k = 0; k < 36; ++k) {
    double sum = 0.0;
    for (const auto& [name, v] : f.ventral.terms) sum += v[static_cast<std::size_t>(k)];
    EXPECT_NEAR(sum, f.ventral.drive[static_cast<std::size_t>(k)], 1e-12) << k;
    taxon_ep = std::max(taxon_ep, f.ventral.terms[2].second[static_cast<std::size_t>(k)]);
  }
  EXPECT_EQ(f.ventral.terms[2].first, "taxon_Ep");
  EXPECT_GT(taxon_ep, 0.05);  // the E_P in view drives its direction
  const auto j = nlohmann::json::parse(render::frame_json(f, 0, sim.state().t_s, 0));
  EXPECT_EQ(j["ventral"]["terms"]["expl"].size(), 36u);
}

// The overlay says why the animat stands: here it reloads E_P in reach (the stand rule).
TEST(Simulation, OverlaySaysWhyTheAnimatStands) {
  Simulation sim(room(R"({"type": "Ep", "centre_m": [2.0, 2.0]})", 1.0, 0.1), SimParams{});
  render::SimFrameBuilder frames;
  int reloading = 0;
  for (int i = 0; i < 20 * 30; ++i) {
    sim.tick();
    frames.observe(sim);
    const render::FrameState f = frames.frame(sim, 1.0);
    if (sim.state().motor.translate) {
      EXPECT_TRUE(f.overlay.heading_rad.has_value());
      continue;
    }
    EXPECT_FALSE(f.overlay.heading_rad.has_value());
    if (!sim.state().reflex && sim.state().bg_heading_rad) {  // the stand rule, or a turn in place
      const bool stands = stands_for_act(sim.state(), sim.params().model.stand);
      EXPECT_EQ(f.overlay.stand_reason, stands ? "reloading" : "turning in place");
      reloading += stands && sim.state().dorsal_act == control::kReloadEp;
    }
    if (!sim.state().bg_heading_rad && !sim.state().reflex) {
      EXPECT_EQ(f.overlay.stand_reason, "no channel disinhibited");
    }
  }
  EXPECT_GT(reloading, 20);
}

// The stand rule: an executed act holds the animat still always (Selected), never (Never), or
// while its resource is in reach (Usable, the default): an act selected out of reach (the
// appendix's mProx terms) does not, and a frame then says "turning in place", not "reloading".
TEST(Simulation, StandRuleHoldsTheAnimatForAnActInReachOnly) {
  const Simulation sim(room(R"({"type": "Ep", "centre_m": [2.0, 2.0]})", 1.0, 0.1), SimParams{});
  SimState s = sim.state();
  s.dorsal_act = -1;
  for (auto& u : s.perception.usable) u = false;
  using R = ModelParams::StandRule;
  for (const R r : {R::Never, R::Selected, R::Usable}) EXPECT_FALSE(stands_for_act(s, r));  // no act
  s.dorsal_act = control::kReloadE;
  s.perception.usable[static_cast<int>(ResourceType::Ep)] = true;  // the other resource in reach
  EXPECT_FALSE(stands_for_act(s, R::Never));
  EXPECT_TRUE(stands_for_act(s, R::Selected));
  EXPECT_FALSE(stands_for_act(s, R::Usable));
  s.perception.usable[static_cast<int>(ResourceType::E)] = true;
  EXPECT_TRUE(stands_for_act(s, R::Usable));
  EXPECT_EQ(ModelParams{}.stand, R::Usable);
}

TEST(Simulation, ShortExp1RunIsDeterministic) {
  const world::Scene scene = world::load_scene(std::string(ANIMAT_SOURCE_DIR) + "/scenes/exp1.json");
  auto once = [&](const std::string& dir) {
    SimParams p;
    p.run.seed = 11;
    Simulation sim(scene, p);
    Recorder rec(dir, 0.1, true);
    StopRule rule;
    rule.max_duration_s = 120;
    RunSummary s = run_to_end(sim, rule, &rec, nullptr);
    s.wall_s = 0, s.sim_to_wall = 0;  // the only fields that may differ
    rec.finish(s);
    return std::pair{state_hash(sim), test::read_file(dir + "/trace.csv") + test::read_file(dir + "/events.csv") +
                                          test::read_file(dir + "/summary.json")};
  };
  const auto d = test::scratch_dir("det");
  const auto a = once((d / "a").string()), b = once((d / "b").string());
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_GT(test::count_lines(test::read_file((d / "a" / "trace.csv").string())), 1000);
}

TEST(Experiment, ResultsDoNotDependOnJobs) {
  const std::string scenes = std::string(ANIMAT_SOURCE_DIR) + "/scenes";
  const auto d = test::scratch_dir("jobs");
  ExperimentPlan plan = plan_experiment("exp1", scenes, 2, 1.0, d.string());
  for (auto& r : plan.runs) r.rule.max_duration_s = 60;
  auto strip = [](std::vector<RunRow> rows) {
    for (auto& r : rows) r.wall_s = 0;
    return rows_csv(rows);
  };
  const std::string one = strip(run_experiment(plan, 1, 0, 1, nullptr, {}));
  const std::string two = strip(run_experiment(plan, 2, 0, 1, nullptr, {}));
  EXPECT_EQ(one, two);
  // Shards partition the runs.
  auto s0 = run_experiment(plan, 1, 0, 2, nullptr, {}), s1 = run_experiment(plan, 1, 1, 2, nullptr, {});
  EXPECT_EQ(s0.size() + s1.size(), plan.runs.size());
}

TEST(Experiment, RunsCsvRoundTripsAndNamesTheBadField) {
  // The header is a file format (a resumed experiment and `merge` read earlier files): pinned
  // here as written. Every column comes back as written; a bad field names its line and column.
  RunRow r;
  r.index = 3, r.row = 1, r.replicate = 2;
  r.row_label = "W_plan 0.55, again", r.scene = "exp2_new", r.condition = "A", r.end_cause = "reload_Ep";
  r.choice = "Ep1", r.first_reload = "E1";
  r.seed = 18446744073709551615ull;
  r.survival_s = 60.05, r.distance_m = 12.5, r.stuck_s = 0.1, r.reflex_s = 7, r.wall_s = 0.25;
  const std::string csv = rows_csv({r});
  const std::string header =
      "index,row,row_label,replicate,scene,seed,condition,end_cause,survival_s,choice,first_reload,distance_m,stuck_s,"
      "reflex_s,wall_s\n";
  EXPECT_EQ(csv, header + "3,1,W_plan 0.55; again,2,exp2_new,18446744073709551615,A,reload_Ep,60.05,Ep1,E1,12.5,0.1,7,0.25\n");
  const std::vector<RunRow> back = parse_rows_csv(csv, "runs.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(rows_csv(back), csv);
  EXPECT_EQ(back[0].seed, r.seed);
  EXPECT_EQ(back[0].survival_s, 60.05);
  auto error = [&](const std::string& text) {
    try {
      parse_rows_csv(text, "runs.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(error(header + "3,1,x,2,s,nope,A,death,1,,,1,0,0,0\n").find("runs.csv:2:6"), std::string::npos)
      << error(header + "3,1,x,2,s,nope,A,death,1,,,1,0,0,0\n");
  EXPECT_NE(error(header + "3,1,x,2,s,7,A,death,1,,,1,0,zero,0\n").find("runs.csv:2:14"), std::string::npos);
  EXPECT_NE(error(header + "3,1,x,2,s,7,A,death,1,,,1,0,0\n").find("expected 15 fields, got 14"), std::string::npos);
  EXPECT_NE(error("index,row\n").find("bad header"), std::string::npos);
}

TEST(Experiment, SeedIndexReplacesEverySceneSeedDeterministically) {
  const std::string scenes = std::string(ANIMAT_SOURCE_DIR) + "/scenes";
  const auto d = test::scratch_dir("seeds");
  const ExperimentPlan own = plan_experiment("exp3_tmaze", scenes, 1, 1.0, d.string());
  const ExperimentPlan k1 = plan_experiment("exp3_tmaze", scenes, 1, 1.0, d.string(), 1);
  const ExperimentPlan k1b = plan_experiment("exp3_tmaze", scenes, 1, 1.0, d.string(), 1);
  const ExperimentPlan k2 = plan_experiment("exp3_tmaze", scenes, 1, 1.0, d.string(), 2);
  ASSERT_EQ(own.scenes.size(), 3u);
  for (std::size_t i = 0; i < own.scenes.size(); ++i) {
    EXPECT_EQ(own.scenes[i].seed, world::load_scene(own.scene_paths[i]).seed);
    EXPECT_EQ(k1.scenes[i].seed, scene_seed(own.scenes[i].seed, 1));
    EXPECT_EQ(k1.scenes[i].seed, k1b.scenes[i].seed);
    EXPECT_NE(k1.scenes[i].seed, own.scenes[i].seed);
    EXPECT_NE(k1.scenes[i].seed, k2.scenes[i].seed);
    EXPECT_NE(k1.mappings[i].seed, own.mappings[i].seed);
  }
  EXPECT_NE(k1.runs[0].params.run.seed, own.runs[0].params.run.seed);
}

TEST(Experiment, ExplicitSceneSeedIsTheSceneFileWithThatSeed) {
  // --scene-seeds S plans what a copy of the scenes folder with `seed` edited to S plans: the
  // same scene seeds, mapping seeds and run seeds, at any seed index.
  const std::string scenes = std::string(ANIMAT_SOURCE_DIR) + "/scenes";
  const auto d = test::scratch_dir("scene_seed");
  const std::filesystem::path edited = d / "scenes";
  std::filesystem::create_directories(edited);
  for (const auto& e : std::filesystem::directory_iterator(scenes)) {
    if (e.path().extension() != ".json") continue;
    std::ifstream in(e.path());
    nlohmann::json j = nlohmann::json::parse(in);
    j["seed"] = 101;
    std::ofstream(edited / e.path().filename()) << j.dump(2);
  }
  for (const std::string name : {"exp1", "exp2_new", "exp3_tmaze"}) {
    const ExperimentPlan file = plan_experiment(name, edited.string(), 1, 1.0, d.string());
    const ExperimentPlan given = plan_experiment(name, scenes, 1, 1.0, d.string(), 3, false, 101);
    ASSERT_EQ(file.scenes.size(), given.scenes.size());
    for (std::size_t i = 0; i < file.scenes.size(); ++i) EXPECT_EQ(given.scenes[i].seed, 101u) << name;
    ASSERT_EQ(file.mappings.size(), given.mappings.size());
    for (std::size_t i = 0; i < file.mappings.size(); ++i) EXPECT_EQ(file.mappings[i].seed, given.mappings[i].seed) << name;
    ASSERT_EQ(file.runs.size(), given.runs.size());
    for (std::size_t i = 0; i < file.runs.size(); ++i) EXPECT_EQ(file.runs[i].params.run.seed, given.runs[i].params.run.seed) << name;
  }
}

TEST(Experiment, EveryRowOfThePapersTableIsARowOfItsPlan) {
  // The paper's counts are keyed by our row labels (sim::row), which the plan builds from the
  // scenes' protocol rows: a renamed row in a scene would silently lose its paper column.
  const std::string scenes = std::string(ANIMAT_SOURCE_DIR) + "/scenes";
  const auto d = test::scratch_dir("paper_rows");
  for (const PaperChoice& c : paper_results().choices) {
    const ExperimentPlan p = plan_experiment(c.experiment, scenes, 1, 1.0, d.string());
    EXPECT_NE(std::find(p.row_labels.begin(), p.row_labels.end(), c.row), p.row_labels.end()) << c.experiment << ": " << c.row;
  }
}

TEST(Experiment, EveryChoiceSceneHasBothChoiceResources) {
  // A test's choice is the label of the E_P it reloaded from; the analysis counts sim::choice's
  // two labels: a scene that named them otherwise would count every test as "neither".
  const std::string scenes = std::string(ANIMAT_SOURCE_DIR) + "/scenes";
  const auto d = test::scratch_dir("choice_labels");
  for (const char* e : {"exp2_new", "exp2_exhausted", "exp3_danger", "exp3_tmaze"})
    for (const world::Scene& sc : plan_experiment(e, scenes, 1, 1.0, d.string()).scenes) {
      EXPECT_GE(sc.resource_index(choice::kFirst), 0) << e << ": " << sc.name;
      EXPECT_GE(sc.resource_index(choice::kSecond), 0) << e << ": " << sc.name;
    }
}

TEST(Experiment, UnknownExperimentIsAnInputError) {
  EXPECT_THROW(plan_experiment("exp9", std::string(ANIMAT_SOURCE_DIR) + "/scenes", 0, 1.0, "/tmp"), InputError);
}
