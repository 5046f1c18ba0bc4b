// End-to-end tests of the last bad inputs of issue 13: each is one line on stderr naming the
// file (with line:col or key path) or the option, exit 2, and no output folder left behind.
#include <gtest/gtest.h>

#include <chrono>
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
  for (char c : r.err.substr(0, r.err.size() - 1)) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20) << r.err;
}

// Quoted for the shell. Appended in place: GCC 12 warned (-Wstringop-overflow, a false
// positive) on the "'" + string + "'" temporaries.
std::string q(const fs::path& p) {
  std::string s(1, '\'');
  s.append(p.string()).push_back('\'');
  return s;
}

nlohmann::json exp1() { return nlohmann::json::parse(read_file(kExp1)); }

}  // namespace

TEST(Inputs, NumberBeyondADoubleInASceneOrAMap) {
  const auto d = scratch_dir("in_1e400");
  std::string text = read_file(kExp1);
  const auto at = text.find("\"width_m\": 7");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 12, "\"width_m\": 1e400");
  write_file(d / "big.json", text);
  expect_clean_error(run_animat("check " + q(d / "big.json"), d), "big.json:");
  expect_clean_error(run_animat("check " + q(d / "big.json"), d), "out of range for a double: 1e400");
  write_file(d / "map.json", "{\"format\": \"animat-navmap\", \"version\": 1, \"nodes\": [[1e400, 0]]}\n");
  const auto r = run_animat("run " + q(kExp1) + " --duration 1s --map-in " + q(d / "map.json") + " --out " + q(d / "o" / "p"), d);
  expect_clean_error(r, "map.json:1:");
  EXPECT_FALSE(fs::exists(d / "o"));  // the run folder it made is gone again
}

// A map saved in one scene is refused in a scene of other walls (the T-maze at another ratio),
// with no run folder left; it is accepted in the same layout under another seed.
TEST(Inputs, AMapOfAnotherSceneIsRefused) {
  const auto d = scratch_dir("in_map_scene");
  const std::string t1 = kScenes + "/exp3_tmaze_1.json", t15 = kScenes + "/exp3_tmaze_1.5.json";
  const auto map = d / "t1.json";
  ASSERT_EQ(run_animat("run " + q(t1) + " --phase mapping --duration 2s --map-out " + q(map) + " --out " + q(d / "m"), d).exit_code, 0);
  const auto other = run_animat("run " + q(t15) + " --duration 1s --map-in " + q(map) + " --out " + q(d / "o"), d);
  expect_clean_error(other, "t1.json: scene.layout: this map was built in scene 'exp3_tmaze_1' (layout ");
  expect_clean_error(other, "not among the walls and start of scene 'exp3_tmaze_1.5'");
  EXPECT_FALSE(fs::exists(d / "o"));
  const auto same = run_animat("run " + q(t1) + " --seed 7 --duration 1s --map-in " + q(map) + " --out " + q(d / "o"), d);
  EXPECT_EQ(same.exit_code, 0) << same.err;
}

TEST(Inputs, KeysAndValuesArePrintedOnOneEscapedLine) {
  const auto d = scratch_dir("in_escape");
  auto j = exp1();
  j["arena"]["bad\nkey\x1b[31m"] = 1;
  write_file(d / "s.json", j.dump());
  expect_clean_error(run_animat("check " + q(d / "s.json"), d), "bad\\nkey\\x1b[31m");
  expect_clean_error(run_animat("run " + q(kExp1) + " --condition \"$(printf 'A\\nB')\" --out " + q(d / "o"), d), "A\\nB");
  expect_clean_error(run_animat("check " + q(d / "no\nsuch.json"), d), "no\\nsuch.json");
}

TEST(Inputs, NoOutputFolderLeftAfterABadOutputPath) {
  const auto d = scratch_dir("in_outputs");
  const fs::path out = d / "o";
  const std::string run = "run " + q(kExp1) + " --duration 2s --out " + q(out);
  expect_clean_error(run_animat(run + " --video " + q(d / "missing" / "v.mp4"), d), "missing");
  EXPECT_FALSE(fs::exists(out));
  write_file(d / "file", "x");
  expect_clean_error(run_animat(run + " --frames " + q(d / "file"), d), "file");
  EXPECT_FALSE(fs::exists(out));
  // --map-out is checked before the run, not after it.
  const auto t0 = std::chrono::steady_clock::now();
  expect_clean_error(run_animat("run " + q(kExp1) + " --duration 4h --out " + q(out) + " --map-out " + q(d / "missing" / "m.json"), d),
                     "--map-out");
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  EXPECT_FALSE(fs::exists(out));
  // ...but a map inside a new --out folder is written there (the run creates the folder).
  const RunResult inside = run_animat(run + " --map-out " + q(out / "m.json"), d);
  EXPECT_EQ(inside.exit_code, 0) << inside.err;
  EXPECT_TRUE(fs::exists(out / "m.json"));
  EXPECT_TRUE(fs::exists(out / "trace.csv"));
  fs::remove_all(out);
  // A script's screenshot and record paths are checked before the first tick.
  for (const std::string& line : {"at 1 screenshot " + (d / "missing" / "s.png").string(),
                                 "at 1 record start " + (d / "missing" / "r.mp4").string()}) {
    write_file(d / "script.txt", line + "\n");
    expect_clean_error(run_animat(run + " --script " + q(d / "script.txt"), d), "script.txt:1");
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(Inputs, ScriptPositionsAreCheckedAsTheLoaderChecksThem) {
  const auto d = scratch_dir("in_script_pos");
  const std::string run = "run " + q(kExp1) + " --duration 2s --out " + q(d / "o") + " --script " + q(d / "s.txt");
  write_file(d / "s.txt", "at 0 speed 5\nat 1 move E 100 100\n");
  expect_clean_error(run_animat(run, d), "s.txt:2: the 0.5 m square at (100, 100) is not inside the arena");
  write_file(d / "s.txt", "at 1 add Ep X 1 3\n");  // on the lower cross wall (y = 3)
  expect_clean_error(run_animat(run, d), "s.txt:1: the 0.5 m square at (1, 3) touches walls[");
  EXPECT_FALSE(fs::exists(d / "o"));
}

TEST(Inputs, RunsSeedsAndSizeLimits) {
  const auto d = scratch_dir("in_limits");
  auto j = exp1();
  j["protocol"]["runs"] = 0;
  write_file(d / "runs0.json", j.dump());
  expect_clean_error(run_animat("check " + q(d / "runs0.json"), d), "protocol.runs");
  // A run's seed is any 64-bit number (experiments derive them so, and runs.csv's seeds replay
  // with `run --seed`); a scene's own seed is 0 .. 2^63 - 1.
  expect_clean_error(run_animat("run " + q(kExp1) + " --seed -1 --out " + q(d / "o"), d), "--seed");
  expect_clean_error(run_animat("run " + q(kExp1) + " --seed 18446744073709551616 --out " + q(d / "o"), d), "--seed");
  expect_clean_error(run_animat("run " + q(kExp1) + " --seed 12x --out " + q(d / "o"), d), "--seed");
  expect_clean_error(run_animat("render " + q(kExp1) + " --seed -1 --out " + q(d / "o.png"), d), "--seed");
  expect_clean_error(run_animat("sense " + q(kExp1) + " --pose 1.5,4.5,0 --seed -1", d), "--seed");
  const RunResult max_seed = run_animat("run " + q(kExp1) + " --seed 18446744073709551615 --duration 1s --out " + q(d / "o"), d);
  EXPECT_EQ(max_seed.exit_code, 0) << max_seed.err;
  EXPECT_NE(max_seed.out.find("seed 18446744073709551615"), std::string::npos) << max_seed.out;
  const RunResult sense = run_animat("sense " + q(kExp1) + " --pose 1.5,4.5,0 --seed 18446744073709551615", d);
  EXPECT_NE(sense.out.find("\"seed\": 18446744073709551615"), std::string::npos) << sense.out << sense.err;
  j = exp1();
  j["seed"] = -1;
  write_file(d / "seed.json", j.dump());
  expect_clean_error(run_animat("check " + q(d / "seed.json"), d), "seed");
  // Too many walls: refused at once with the limit, not checked for a minute.
  j = exp1();
  for (int k = 0; k < 6000; ++k)
    j["walls"].push_back({{"label", "w"}, {"points", {{0.5, 0.5 + k * 1e-4}, {0.6, 0.5 + k * 1e-4}}}, {"gray", 80}});
  write_file(d / "walls.json", j.dump());
  const auto t0 = std::chrono::steady_clock::now();
  expect_clean_error(run_animat("check " + q(d / "walls.json"), d), "at most 5000");
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));
  write_file(d / "huge.json", std::string(5u << 20, ' '));
  expect_clean_error(run_animat("check " + q(d / "huge.json"), d), "at most");
}
