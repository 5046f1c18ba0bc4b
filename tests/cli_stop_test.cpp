// End-to-end tests of what a stop leaves behind (issue 13): real SIGINT, SIGTERM and SIGKILL
// sent to `animat run`, `run --video`, `bg`, `bg --video` at several delays after the command
// has started writing. A handled signal finalises every file up to the stop and exits with
// 128 + the signal; SIGKILL leaves `.partial` files holding whole rows (flushed about every
// second; the last line may be cut) and a fragmented MP4 that decodes up to its last fragment. Experiments stopped or
// killed between runs or during the map build resume to the results of an uninterrupted run.
// Each case runs a second or two.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/csv.hpp"
#include "core/stop.hpp"
#include "render/video.hpp"
#include "sim/experiment.hpp"
#include "test_util.hpp"

using namespace animat::test;
namespace fs = std::filesystem;

namespace {

const std::string kScenes = std::string(ANIMAT_SOURCE_DIR) + "/scenes";
const std::string kExp1 = kScenes + "/exp1.json";
const std::string kSchedule = std::string(ANIMAT_SOURCE_DIR) + "/assets/bg/gpr_switching.csv";

// Starts `animat ARGS` (shell-quoted) in the background with its output discarded.
pid_t spawn(const std::string& args) {
  const std::string cmd = std::string("exec '") + ANIMAT_BINARY + "' " + args + " >/dev/null 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Waits until `marker` exists (the command has started writing; a sanitizer build on a loaded
// machine can take seconds just to start) and holds at least `min_bytes`, then `delay_ms`
// more, sends `sig` and returns the exit status as the shell would report it (128 + signal
// for a process killed by a signal).
int stop_after(pid_t pid, const fs::path& marker, int delay_ms, int sig, std::uintmax_t min_bytes = 0) {
  std::error_code ec;
  for (int k = 0; k < 3000; ++k) {
    if (fs::exists(marker) && fs::file_size(marker, ec) >= min_bytes && !ec) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Every line ends with '\n' and has `fields` comma-separated fields; returns the line count.
// `killed`: the last line may be cut (SIGKILL can land inside a write: Linux stops copying a
// write at a page boundary when a fatal signal is pending); it is not counted.
int whole_rows(const std::string& text, size_t fields, bool killed = false) {
  EXPECT_FALSE(text.empty());
  if (text.empty()) return 0;
  if (!killed) {
    EXPECT_EQ(text.back(), '\n');
  }
  int n = 0;
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    if (end == std::string::npos) break;
    EXPECT_EQ(animat::split_csv_line(std::string_view(text).substr(start, end - start)).size(), fields) << "line " << n + 1;
    ++n;
    start = end + 1;
  }
  return n;
}

constexpr size_t kTraceFields = 17;

struct Case {
  int sig;
  int delay_ms;
};

}  // namespace

TEST(Stop, RunOnSigintOrSigtermFinalisesEveryFile) {
  for (const Case c : {Case{SIGINT, 0}, Case{SIGTERM, 300}, Case{SIGINT, 900}}) {
    SCOPED_TRACE("signal " + std::to_string(c.sig) + " after " + std::to_string(c.delay_ms) + " ms");
    const auto d = scratch_dir("stop_run");
    const fs::path out = d / "o";
    const pid_t pid = spawn("run '" + kExp1 + "' --duration 4h --out '" + out.string() + "'");
    EXPECT_EQ(stop_after(pid, out / "trace.csv.partial", c.delay_ms, c.sig), 128 + c.sig);
    const auto j = nlohmann::json::parse(read_file(out / "summary.json"));
    EXPECT_EQ(j["end_cause"], "interrupted");
    const int rows = whole_rows(read_file(out / "trace.csv"), kTraceFields);
    // The trace holds every sample up to the stop: header + t / 0.1 s rows.
    EXPECT_EQ(rows, 1 + static_cast<int>(std::floor(j["survival_s"].get<double>() / 0.1 + 1e-6)));
    for (const char* f : {"trace.csv.partial", "events.csv.partial"}) EXPECT_FALSE(fs::exists(out / f)) << f;
    EXPECT_TRUE(fs::exists(out / "events.csv"));
  }
}

TEST(Stop, RunKilledLeavesTheTraceFlushedToAboutTheLastSecond) {
  // One row every 5 simulated seconds: without the clock the rows would sit in the 1 MB
  // buffer until the end.
  for (const int delay_ms : {1300, 2300}) {
    SCOPED_TRACE(delay_ms);
    const auto d = scratch_dir("stop_run_kill");
    const fs::path out = d / "o";
    const pid_t pid = spawn("run '" + kExp1 + "' --duration 4h --sample 5s --out '" + out.string() + "'");
    EXPECT_EQ(stop_after(pid, out / "trace.csv.partial", delay_ms, SIGKILL), 128 + SIGKILL);
    EXPECT_FALSE(fs::exists(out / "summary.json"));
    EXPECT_FALSE(fs::exists(out / "trace.csv"));
    EXPECT_GE(whole_rows(read_file(out / "trace.csv.partial"), kTraceFields, true), 2);  // header + rows
  }
}

// The video runs last 600 s, not 4 h: `run --video` first simulates the whole run to pace its
// captions (render/pacing), and a 4-h run that survives takes longer than the tests' 30-s wait
// for the video file under the sanitizers.
TEST(Stop, RunVideoOnSignalFinalisesTheVideo) {
  for (const int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(sig);
    const auto d = scratch_dir("stop_video");
    const fs::path out = d / "o", video = d / "v.mp4";
    const pid_t pid = spawn("run '" + kExp1 + "' --duration 600s --size 320x180 --out '" + out.string() + "' --video '" +
                            video.string() + "'");
    // Stopped once the first fragment is on disk (ftyp + the empty moov are under 1 KB): 500 ms
    // after the file appeared was not always a frame under the sanitizers on a loaded machine.
    EXPECT_EQ(stop_after(pid, video.string() + ".partial", 500, sig, 2048), 128 + sig);
    EXPECT_FALSE(fs::exists(video.string() + ".partial"));
    EXPECT_GT(animat::render::probe_video(video.string()).frames, 0);
    EXPECT_EQ(nlohmann::json::parse(read_file(out / "summary.json"))["end_cause"], "interrupted");
    whole_rows(read_file(out / "trace.csv"), kTraceFields);
  }
}

TEST(Stop, RunVideoKilledPlaysUpToItsLastFragment) {
  const auto d = scratch_dir("stop_video_kill");
  const fs::path out = d / "o", video = d / "v.mp4", partial = d / "v.mp4.partial";
  // --fps 10: a key frame, hence a fragment, every 20 frames (2 s of video). --speed 1: 6,000
  // frames, ~6 s of wall time in the optimised build, so the run outlasts the wait below (at the
  // default 10 simulated s per video second it took 1.4 s and sometimes ended before the kill).
  const pid_t pid = spawn("run '" + kExp1 + "' --duration 600s --size 160x96 --fps 10 --speed 1 --out '" + out.string() +
                          "' --video '" + video.string() + "'");
  // ftyp + the empty moov are under 1 KB: wait for the first fragment.
  EXPECT_EQ(stop_after(pid, partial, 1100, SIGKILL, 2048), 128 + SIGKILL);  // the trace has been flushed once
  EXPECT_FALSE(fs::exists(video));
  EXPECT_GE(animat::render::probe_video(partial.string()).frames, 20);
  EXPECT_GE(whole_rows(read_file(out / "trace.csv.partial"), kTraceFields, true), 1);
}

TEST(Stop, BgOnSignalWritesTheCsvUpToTheStop) {
  for (const Case c : {Case{SIGINT, 0}, Case{SIGTERM, 400}}) {
    SCOPED_TRACE(c.sig);
    const auto d = scratch_dir("stop_bg");
    const fs::path csv = d / "t.csv";
    const pid_t pid = spawn("bg --loop dorsal --saliences '" + kSchedule + "' --duration 100000 --every 100 --out '" + csv.string() + "'");
    EXPECT_EQ(stop_after(pid, csv.string() + ".partial", c.delay_ms, c.sig), 128 + c.sig);
    EXPECT_FALSE(fs::exists(csv.string() + ".partial"));
    const std::string text = read_file(csv);
    const size_t fields = animat::split_csv_line(text.substr(0, text.find('\n'))).size();
    // Stopped as soon as the file appears (delay 0), the CSV may hold the header alone (seen
    // under load); 400 ms later it holds rows too.
    EXPECT_GE(whole_rows(text, fields), c.delay_ms > 0 ? 2 : 1);
  }
}

TEST(Stop, BgVideoOnSignalWritesTheCsvAndTheVideo) {
  const auto d = scratch_dir("stop_bg_video");
  const fs::path csv = d / "t.csv", video = d / "v.mp4";
  const pid_t pid = spawn("bg --loop dorsal --saliences '" + kSchedule + "' --duration 100000 --size 160x96 --out '" +
                          csv.string() + "' --video '" + video.string() + "'");
  // Stopped once the first fragment is written (frames are being rendered, so steps are done).
  EXPECT_EQ(stop_after(pid, video.string() + ".partial", 0, SIGTERM, 2048), 128 + SIGTERM);
  const std::string text = read_file(csv);
  const size_t fields = animat::split_csv_line(text.substr(0, text.find('\n'))).size();
  EXPECT_GE(whole_rows(text, fields), 2);
  EXPECT_GT(animat::render::probe_video(video.string()).frames, 0);
}

TEST(Stop, BgKilledLeavesWholeRows) {
  const auto d = scratch_dir("stop_bg_kill");
  const fs::path csv = d / "t.csv";
  const pid_t pid = spawn("bg --loop dorsal --saliences '" + kSchedule + "' --duration 100000 --out '" + csv.string() + "'");
  EXPECT_EQ(stop_after(pid, csv.string() + ".partial", 0, SIGKILL, 1u << 20), 128 + SIGKILL);
  const std::string text = read_file(csv.string() + ".partial");
  const size_t fields = animat::split_csv_line(text.substr(0, text.find('\n'))).size();
  EXPECT_GE(whole_rows(text, fields, true), 2);
}

namespace {

// A scenes folder with short copies of exp1 (150 s cap) and exp2_new (300 s map, 60 s tests):
// a run takes a fraction of a second, so a stop lands between runs.
fs::path short_scenes(const fs::path& d) {
  const fs::path sc = d / "scenes";
  fs::create_directories(sc);
  auto e1 = nlohmann::json::parse(read_file(kScenes + "/exp1.json"));
  e1["protocol"]["max_duration_s"] = 150;
  write_file(sc / "exp1.json", e1.dump(1));
  auto e2 = nlohmann::json::parse(read_file(kScenes + "/exp2_new.json"));
  e2["protocol"]["max_duration_s"] = 60;
  e2["protocol"]["mapping_duration_s"] = 300;
  write_file(sc / "exp2_new.json", e2.dump(1));
  return sc;
}

std::string experiment_args(const std::string& name, const fs::path& scenes, const fs::path& out, int jobs) {
  return "experiment " + name + " --runs 2 --scenes '" + scenes.string() + "' --jobs " + std::to_string(jobs) + " --out '" +
         out.string() + "'";
}

// runs.csv without its wall_s column (the only field that differs between two runs of a plan).
std::string runs_without_wall(const fs::path& dir) {
  std::string out;
  std::istringstream in(read_file(dir / "runs.csv"));
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + '\n';
  return out;
}

void expect_same_results(const fs::path& a, const fs::path& b) {
  EXPECT_EQ(read_file(a / "results.json"), read_file(b / "results.json"));
  EXPECT_EQ(read_file(a / "results.md"), read_file(b / "results.md"));
  EXPECT_EQ(runs_without_wall(a), runs_without_wall(b));
}

int count_runs(const fs::path& dir) { return count_lines(read_file(dir / "runs.csv")) - 1; }

}  // namespace

TEST(Stop, ExperimentKilledOrStoppedResumesToTheUninterruptedResults) {
  const auto d = scratch_dir("stop_exp");
  const fs::path sc = short_scenes(d), full = d / "full";
  ASSERT_EQ(run_animat(experiment_args("exp1", sc, full, 2), d).exit_code, 0);
  ASSERT_EQ(count_runs(full), 4);
  for (const int sig : {SIGKILL, SIGINT}) {
    SCOPED_TRACE(sig);
    const fs::path part = d / ("part" + std::to_string(sig));
    // One worker, stopped once the first run is on disk.
    const pid_t pid = spawn(experiment_args("exp1", sc, part, 1));
    const std::uintmax_t header_and_a_row = animat::sim::rows_csv({}).size() + 40;
    EXPECT_EQ(stop_after(pid, part / "runs.csv", 0, sig, header_and_a_row), 128 + sig);
    const int kept = count_runs(part);
    EXPECT_GE(kept, 1);
    EXPECT_LT(kept, 4);
    if (sig == SIGINT) {
      // Interrupted runs are not results: the results say how many are missing, merge refuses.
      const auto j = nlohmann::json::parse(read_file(part / "results.json"));
      EXPECT_EQ(j["missing_runs"], 4 - kept);
      EXPECT_EQ(read_file(part / "results.md").rfind("**Incomplete: ", 0), 0u);
      const auto m = run_animat("merge '" + part.string() + "' --out '" + (d / "merged").string() + "'", d);
      EXPECT_EQ(m.exit_code, 2);
      EXPECT_NE(m.err.find("incomplete"), std::string::npos) << m.err;
    }
    // Rerunning the same command (with another job count) finishes only what is missing.
    const auto r = run_animat(experiment_args("exp1", sc, part, 2), d);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("resuming"), std::string::npos) << r.err;
    expect_same_results(full, part);
  }
}

TEST(Stop, ExperimentStoppedDuringTheMapBuildResumes) {
  const auto d = scratch_dir("stop_exp_map");
  const fs::path sc = short_scenes(d), full = d / "full", part = d / "part";
  // A map build long enough (1,500 s: ~1.5 s of wall time in the optimised build) that the stop
  // 100 ms after the start always falls inside it: with 300 s it took 0.3-0.4 s, and on a
  // loaded machine the map was sometimes complete before the signal.
  auto e2 = nlohmann::json::parse(read_file(sc / "exp2_new.json"));
  e2["protocol"]["mapping_duration_s"] = 1500;
  write_file(sc / "exp2_new.json", e2.dump(1));
  ASSERT_EQ(run_animat(experiment_args("exp2_new", sc, full, 2), d).exit_code, 0);
  const pid_t pid = spawn(experiment_args("exp2_new", sc, part, 1));
  EXPECT_EQ(stop_after(pid, part / "shard.json", 100, SIGTERM), 128 + SIGTERM);
  EXPECT_FALSE(fs::exists(part / "maps" / "exp2_new.map.json"));
  EXPECT_FALSE(fs::exists(part / "results.json"));
  ASSERT_EQ(run_animat(experiment_args("exp2_new", sc, part, 2), d).exit_code, 0);
  expect_same_results(full, part);
}

// Short scenes in d whose exp1 lasts max_s, its 20 runs finished into d / "o".
static fs::path finished_exp1(const fs::path& d, int max_s, nlohmann::json& j) {
  const fs::path sc = short_scenes(d);
  j = nlohmann::json::parse(read_file(sc / "exp1.json"));
  j["protocol"]["max_duration_s"] = max_s;
  write_file(sc / "exp1.json", j.dump(1));
  EXPECT_EQ(run_animat(experiment_args("exp1", sc, d / "o", 2), d).exit_code, 0);
  return sc;
}

TEST(Stop, ExperimentRefusesAFolderOfAnotherPlan) {
  const auto d = scratch_dir("stop_exp_other");
  nlohmann::json j;
  const fs::path sc = finished_exp1(d, 5, j), out = d / "o";
  j["protocol"]["max_duration_s"] = 6;  // another scene file: another plan
  write_file(sc / "exp1.json", j.dump(1));
  const auto r = run_animat(experiment_args("exp1", sc, out, 2), d);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("another plan"), std::string::npos) << r.err;
}

TEST(Stop, ExperimentRefusesAFolderBegunByAnotherBuild) {
  const auto d = scratch_dir("stop_exp_build");
  nlohmann::json j;
  const fs::path sc = finished_exp1(d, 5, j), out = d / "o";
  ASSERT_EQ(run_animat(experiment_args("exp1", sc, out, 2), d).exit_code, 0);  // the same build resumes
  auto m = nlohmann::json::parse(read_file(out / "shard.json"));
  ASSERT_EQ(m["binary"].get<std::string>().size(), 16u);
  m["binary"] = "0123456789abcdef";  // as if another build had begun the folder
  write_file(out / "shard.json", m.dump(2));
  const auto r = run_animat(experiment_args("exp1", sc, out, 2), d);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("another build"), std::string::npos) << r.err;
}

// The handler itself, in child processes (death tests): the first signal only sets the flag; the
// same signal again within the repeat window (what `timeout` does: child, then process group) is
// the same stop; a second signal after the window kills the program as if never caught.
TEST(StopHandler, RepeatWithinTheWindowIsOneStopALaterOneKills) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        const animat::stop::StopScope scope;
        raise(SIGTERM);
        raise(SIGTERM);
        std::_Exit(animat::stop::requested() && animat::stop::exit_code() == 143 ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(
      {
        const animat::stop::StopScope scope;
        raise(SIGINT);
        std::this_thread::sleep_for(std::chrono::nanoseconds(animat::stop::kRepeatWindowNs) + std::chrono::milliseconds(200));
        raise(SIGINT);
        std::_Exit(0);
      },
      ::testing::KilledBySignal(SIGINT), "");
  EXPECT_EXIT(
      {
        const animat::stop::StopScope scope;
        raise(SIGTERM);
        raise(SIGINT);  // another signal is never a repeat
        std::_Exit(0);
      },
      ::testing::KilledBySignal(SIGINT), "");
}
