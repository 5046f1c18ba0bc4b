// End-to-end tests of `animat run`, `animat experiment` and `animat merge`.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_util.hpp"

using namespace animat::test;
namespace fs = std::filesystem;

namespace {
const std::string kScenes = std::string(ANIMAT_SOURCE_DIR) + "/scenes";
const std::string kExp1 = kScenes + "/exp1.json";

void expect_clean_error(const RunResult& r, const std::string& must_contain) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(must_contain), std::string::npos) << "stderr: " << r.err << " expected: " << must_contain;
}
}  // namespace

TEST(CliRun, WritesTraceEventsAndSummary) {
  const auto d = scratch_dir("run_ok");
  const auto r = run_animat("run '" + kExp1 + "' --duration 30s --seed 4 --channels --out '" + (d / "o").string() + "'", d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string trace = read_file(d / "o" / "trace.csv");
  EXPECT_EQ(trace.substr(0, 120).find("t,x_m,y_m,heading_deg,est_x_m,est_y_m,E,Ep,D,m_E,m_Ep,m_BKA,m_DA,dorsal_act,heading_cmd_deg,map_nodes,reflex"), 0u);
  EXPECT_NE(trace.find("ventral.ep.35"), std::string::npos);
  EXPECT_NE(trace.find("ventral.s.35"), std::string::npos);
  EXPECT_EQ(count_lines(trace), 1 + 300);  // 30 s at the default 0.1 s sample
  const auto j = nlohmann::json::parse(read_file(d / "o" / "summary.json"));
  EXPECT_EQ(j["scene"], "exp1");
  EXPECT_EQ(j["seed"], 4);
  EXPECT_EQ(j["condition"], "A");
  EXPECT_EQ(j["end_cause"], "max_duration");
  EXPECT_NEAR(j["survival_s"].get<double>(), 30.0, 1e-9);
  for (const char* k : {"first_reload_resource", "distance_m", "wall_s", "sim_to_wall"}) EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(read_file(d / "o" / "events.csv").substr(0, 15), "t,event,detail\n");
}

// A test-phase run of a scene whose tests start from a pre-built map says, on its closing line,
// that it ran without one; not with --map-in, not in the mapping phase, not for exp 1 (no map).
TEST(CliRun, SaysWhenAProtocolSceneRunsWithoutItsMap) {
  const auto d = scratch_dir("run_unmapped");
  const std::string danger = kScenes + "/exp3_danger.json";
  const std::string note = "without a map: this scene's tests start from its mapping run's map";
  auto run = [&](const std::string& args) {
    const auto r = run_animat("run " + args + " --duration 1s --out '" + (d / "o").string() + "'", d);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    return r.out.find(note) != std::string::npos;
  };
  EXPECT_TRUE(run("'" + danger + "'"));
  EXPECT_FALSE(run("'" + danger + "' --phase mapping"));
  EXPECT_FALSE(run("'" + kExp1 + "'"));
  // A map of the mapping phase, then the test on it.
  ASSERT_EQ(run_animat("run '" + danger + "' --phase mapping --duration 5s --map-out '" + (d / "m.json").string() + "' --out '" +
                           (d / "m").string() + "'", d).exit_code, 0);
  EXPECT_FALSE(run("'" + danger + "' --map-in '" + (d / "m.json").string() + "'"));
}

TEST(CliRun, BadArguments) {
  const auto d = scratch_dir("run_bad");
  const std::string out = " --out '" + (d / "o").string() + "'";
  expect_clean_error(run_animat("run '" + kExp1 + "' --condition C" + out, d), "--condition");
  expect_clean_error(run_animat("run '" + kExp1 + "' --duration 4hours" + out, d), "--duration");
  expect_clean_error(run_animat("run '" + kExp1 + "' --sample 0" + out, d), "--sample");
  expect_clean_error(run_animat("run '" + kExp1 + "' --tick 0.0005" + out, d), "--tick");
  expect_clean_error(run_animat("run '" + kExp1 + "' --E 1.5" + out, d), "--E");
  // The overrides obey the scene's ranges (world::kOverrideFields), with one wording: Fear is in
  // [0, 1] as the scene's internal.fear, E = 0 (death) is refused as internal.E is.
  expect_clean_error(run_animat("run '" + kExp1 + "' --fear 1.5" + out, d), "--fear: expected a number in [0, 1], got 1.5");
  expect_clean_error(run_animat("run '" + kExp1 + "' --E 0" + out, d), "--E: expected a number in (0, 1], got 0");
  expect_clean_error(run_animat("run '" + kExp1 + "' --w-plan 11" + out, d), "--w-plan: expected a number in [0, 10], got 11");
  expect_clean_error(run_animat("run '" + kExp1 + "' --tick 0.0015" + out, d), "--tick: expected a whole number of BG steps of 0.001 s");
  expect_clean_error(run_animat("run '" + (d / "none.json").string() + "'" + out, d), "none.json");
  EXPECT_FALSE(fs::exists(d / "o" / "trace.csv"));
  write_file(d / "file", "x");
  expect_clean_error(run_animat("run '" + kExp1 + "' --duration 1s --out '" + (d / "file" / "sub").string() + "'", d), "sub");
}

TEST(CliExperiment, BadArguments) {
  const auto d = scratch_dir("exp_bad");
  const std::string sc = " --scenes '" + kScenes + "'";
  expect_clean_error(run_animat("experiment exp9 --out '" + (d / "o").string() + "'", d), "unknown experiment");
  expect_clean_error(run_animat("experiment exp1 --runs 0 --out '" + (d / "o").string() + "'", d), "--runs");
  expect_clean_error(run_animat("experiment exp1 --runs -3 --out '" + (d / "o").string() + "'", d), "--runs");
  expect_clean_error(run_animat("experiment exp1 --shard 3/2" + sc + " --out '" + (d / "o").string() + "'", d), "--shard");
  write_file(d / "file", "x");
  expect_clean_error(run_animat("experiment exp1 --runs 1" + sc + " --out '" + (d / "file" / "sub").string() + "'", d), "sub");
  expect_clean_error(run_animat("merge '" + (d / "nothing").string() + "'", d), "shard.json");
  expect_clean_error(run_animat("reproduce --seeds 0 --out '" + (d / "o").string() + "'", d), "--seeds");
  expect_clean_error(run_animat("reproduce --report-only" + sc + " --out '" + (d / "none").string() + "'", d), "runs.csv");
  const std::string o = " --out '" + (d / "o").string() + "'";
  expect_clean_error(run_animat("reproduce --scene-seeds 5-3" + sc + o, d), "--scene-seeds: expected seeds or ranges A-B separated by commas (the range 5-3 runs backwards)");
  expect_clean_error(run_animat("reproduce --scene-seeds 1,x" + sc + o, d), "--scene-seeds: expected seeds or ranges A-B separated by commas ('x' is not a seed)");
  expect_clean_error(run_animat("reproduce --scene-seeds 1-3,2" + sc + o, d), "(seed 2 twice)");
  expect_clean_error(run_animat("reproduce --scene-seeds 7," + sc + o, d), "(no seed)");
  expect_clean_error(run_animat("reproduce --scene-seeds 1-20000" + sc + o, d), "(more than 10,000 seeds)");
  expect_clean_error(run_animat("reproduce --scene-seeds 1 --seeds 2" + sc + o, d), "--scene-seeds");
  expect_clean_error(run_animat("reproduce --experiments exp2_new,exp9" + sc + o, d), "--experiments: unknown experiment 'exp9'");
  expect_clean_error(run_animat("experiment exp1 --scene-seed -1" + sc + o, d), "--scene-seed");
  EXPECT_FALSE(fs::exists(d / "o"));
}

// README, "The simulation": `merge` writes the same results one machine would, from the shards
// of `experiment --shard K/N`, also when they ran at another scene seed (`--scene-seed S`).
TEST(CliMerge, ShardsGiveTheResultsOfOneMachine) {
  const auto d = scratch_dir("merge_shards");
  const fs::path sc = d / "scenes";
  fs::create_directories(sc);
  auto e1 = nlohmann::json::parse(read_file(kExp1));
  e1["protocol"]["max_duration_s"] = 20;  // 4 runs of 20 s
  write_file(sc / "exp1.json", e1.dump(1));
  for (const std::string seed : {"", " --scene-seed 7"}) {
    SCOPED_TRACE(seed);
    const fs::path o = d / (seed.empty() ? "own_seed" : "scene_seed");  // (not "o" + to_string: GCC 12 -Wstringop-overflow)
    const std::string exp = "experiment exp1 --runs 2 --jobs 1 --scenes '" + sc.string() + "'" + seed + " --out '";
    ASSERT_EQ(run_animat(exp + (o / "whole").string() + "'", d).exit_code, 0);
    for (const char* k : {"1", "2"}) {
      const auto r = run_animat(exp + (o / k).string() + "' --shard " + k + "/2", d);
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    const auto m = run_animat("merge '" + (o / "1").string() + "' '" + (o / "2").string() + "' --out '" + (o / "m").string() + "'", d);
    ASSERT_EQ(m.exit_code, 0) << m.err;
    EXPECT_EQ(read_file(o / "m" / "results.json"), read_file(o / "whole" / "results.json"));
    EXPECT_EQ(read_file(o / "m" / "results.md"), read_file(o / "whole" / "results.md"));
  }
}

// The main job's clip rule (tools/reload_clip.sh, called by tools/main.sh): the first E_P reload
// and the next conversion at E, 20 s either side; the first ReloadE when the run never reloads
// E_P; exit 1 (with a message) when it never reloads E.
TEST(MainJob, ReloadClipRuleAndItsFallbacks) {
  const auto d = scratch_dir("reload_clip");
  auto clip = [&](const std::string& name, const std::string& rows) {
    write_file(d / name, "t,event,detail\n" + rows);
    const std::string cmd = "bash '" + std::string(ANIMAT_SOURCE_DIR) + "/tools/reload_clip.sh' '" + (d / name).string() +
                            "' >'" + (d / "out.txt").string() + "' 2>'" + (d / "err.txt").string() + "'";
    const int status = std::system(cmd.c_str());
    return std::pair{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(d / "out.txt") + read_file(d / "err.txt")};
  };
  const auto both = clip("both.csv",
                         "5,reload_start,ReloadE\n6,reload_stop,ReloadE\n100,reload_start,ReloadEp\n"
                         "110,reload_stop,ReloadEp\n300,reload_start,ReloadE\n320,reload_stop,ReloadE\n");
  EXPECT_EQ(both.first, 0);
  EXPECT_EQ(both.second, "80.00 340.00\n");
  const auto e_only = clip("e_only.csv", "10,reload_start,ReloadE\n12,reload_stop,ReloadE\n50,reload_start,ReloadE\n");
  EXPECT_EQ(e_only.first, 0);
  EXPECT_EQ(e_only.second, "0.00 32.00\n");
  const auto none = clip("none.csv", "3,resource_reached,E\n");
  EXPECT_EQ(none.first, 1);
  EXPECT_NE(none.second.find("no reload of E"), std::string::npos) << none.second;
}
