// End-to-end tests of the capture options on `animat bg` (render/capture.hpp, app/capture_cli.hpp):
// a video decodes back to the expected frame count and size, PNG frames come with their JSON
// and frames.csv, Ctrl-C during capture leaves a playable file, and every bad option is one
// line naming it, exit code 2, no output left behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/csv.hpp"
#include "render/draw_list.hpp"
#include "render/image.hpp"
#include "render/video.hpp"
#include "test_util.hpp"

using namespace animat::test;
namespace fs = std::filesystem;

namespace {

class CliCapture : public ::testing::Test {
 protected:
  fs::path dir = scratch_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::path csv = dir / "trace.csv";
  std::string coupled = std::string("'") + ANIMAT_SOURCE_DIR + "/assets/bg/coupled_shunt.csv'";

  RunResult bg(const std::string& extra, const std::string& duration = "0.3") {
    return run_animat("bg --loop coupled --persistence --saliences " + coupled + " --duration " + duration + " --out '" +
                          csv.string() + "' " + extra,
                      dir);
  }

  void expect_clean_error(const RunResult& r, const std::string& must_contain) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(must_contain), std::string::npos) << "stderr: " << r.err << " expected: " << must_contain;
    EXPECT_FALSE(fs::exists(csv));
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      EXPECT_TRUE(name == "stdout.txt" || name == "stderr.txt") << "left behind: " << e.path();
    }
  }
};

}  // namespace

TEST_F(CliCapture, ThreeSecondVideoDecodesToTheExpectedFramesAndSize) {
  // 0.3 simulated s at 0.1 s per video second = 3 s of video at 30 fps: frames at t = 0,
  // 1/300, ..., 0.3, i.e. 91 frames.
  const fs::path v = dir / "loops.mp4";
  auto r = bg("--video '" + v.string() + "' --size 320x180 --speed 0.1 --fps 30");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("91 frames"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(csv));  // the trace is still written
  EXPECT_FALSE(fs::exists(v.string() + ".partial"));
  const animat::render::VideoProbe p = animat::render::probe_video(v.string());
  EXPECT_EQ(p.frames, 91);
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.height, 180);
  EXPECT_EQ(p.codec, "h264");
  EXPECT_NEAR(p.duration_s, 91 / 30.0, 0.05);
}

TEST_F(CliCapture, Mpeg4Fallback) {
  const fs::path v = dir / "loops.mp4";
  auto r = bg("--video '" + v.string() + "' --size 160x96 --codec mpeg4", "0.05");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const animat::render::VideoProbe p = animat::render::probe_video(v.string());
  EXPECT_EQ(p.codec, "mpeg4");
  EXPECT_EQ(p.frames, 16);  // 0.05 s / 0.1 * 30 + 1
}

TEST_F(CliCapture, PngFramesWithJsonAndFramesCsv) {
  const fs::path f = dir / "frames";
  auto r = bg("--frames '" + f.string() + "' --size 640x360 --every-step --from 0.010 --to 0.020", "0.05");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Steps 10..20 (t = 0.010 .. 0.020 s at dt = 1 ms).
  const std::string table = read_file(f / "frames.csv");
  EXPECT_EQ(count_lines(table), 1 + 11) << table;
  std::istringstream in(table);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "frame,t_s,step,png,json");
  std::getline(in, line);
  EXPECT_EQ(line, "0,0.01,10,frame_000000.png,frame_000000.json");
  for (int k = 0; k < 11; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d", k);
    ASSERT_TRUE(fs::exists(f / (std::string(name) + ".png"))) << name;
    const auto j = nlohmann::json::parse(read_file(f / (std::string(name) + ".json")));
    EXPECT_EQ(j["step"], 10 + k);
    EXPECT_EQ(j["dorsal"]["ep"].size(), 2u);
    EXPECT_EQ(j["ventral"]["ep"].size(), 36u);
  }
  EXPECT_FALSE(fs::exists(f / "frame_000011.png"));
  // The overlay box of a PNG is not background (layout of a loops-only frame).
  animat::render::FrameState s;
  s.dorsal.salience = {0, 0};
  s.ventral.salience.assign(36, 0);
  animat::render::RenderOptions o;
  o.width_px = 640;
  o.height_px = 360;
  const animat::render::DrawList d = animat::render::build_draw_list(s, o);
  const animat::render::Image img = animat::render::read_png((f / "frame_000005.png").string());
  ASSERT_EQ(img.width, 640);
  long not_bg = 0, n = 0;
  for (int y = static_cast<int>(d.layout.overlay.y0); y < static_cast<int>(d.layout.overlay.y1); ++y)
    for (int x = static_cast<int>(d.layout.overlay.x0); x < static_cast<int>(d.layout.overlay.x1); ++x, ++n) {
      const std::uint8_t* p = img.pixel(x, y);
      not_bg += !(p[0] == d.background.r && p[1] == d.background.g && p[2] == d.background.b);
    }
  EXPECT_GT(not_bg, n * 9 / 10);
}

TEST_F(CliCapture, CtrlCLeavesAPlayableVideo) {
  const fs::path v = dir / "long.mp4";
  const std::string partial = v.string() + ".partial";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string sal = std::string(ANIMAT_SOURCE_DIR) + "/assets/bg/coupled_shunt.csv";
    const std::string out = csv.string(), video = v.string(), log = (dir / "child.txt").string();
    std::freopen(log.c_str(), "w", stdout);
    std::freopen(log.c_str(), "a", stderr);
    execl(ANIMAT_BINARY, "animat", "bg", "--loop", "coupled", "--persistence", "--saliences", sal.c_str(), "--duration", "60",
          "--out", out.c_str(), "--video", video.c_str(), "--size", "320x180", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until frames are being written, then interrupt.
  const auto start = std::chrono::steady_clock::now();
  while (!(fs::exists(partial) && fs::file_size(partial) > 20000) && std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(fs::exists(partial));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  const std::string log = read_file(dir / "child.txt");
  ASSERT_TRUE(WIFEXITED(status)) << log;
  EXPECT_EQ(WEXITSTATUS(status), 130) << log;
  EXPECT_NE(log.find("interrupted"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_TRUE(fs::exists(csv));  // the trace up to the stop (issue 13)
  const animat::render::VideoProbe p = animat::render::probe_video(v.string());
  EXPECT_GT(p.frames, 0);
  EXPECT_EQ(p.width, 320);
  // The frame count the command reported is the count in the file.
  EXPECT_NE(log.find("(" + std::to_string(p.frames) + " frames"), std::string::npos) << log << " decoded " << p.frames;
}

TEST_F(CliCapture, BadSize) {
  for (const char* s : {"1280", "12x", "x720", "0x0", "1281x720", "1280x721", "8x8", "99999x720", "1280x720x3", "abc"})
    expect_clean_error(bg(std::string("--video '") + (dir / "v.mp4").string() + "' --size " + s), "--size");
}

TEST_F(CliCapture, BadFps) {
  for (const char* f : {"0", "-1", "1000", "nan", "abc"})
    expect_clean_error(bg(std::string("--video '") + (dir / "v.mp4").string() + "' --fps " + f), "--fps");
}

TEST_F(CliCapture, BadOtherOptions) {
  const std::string v = "--video '" + (dir / "v.mp4").string() + "' ";
  expect_clean_error(bg(v + "--speed 0"), "--speed");
  expect_clean_error(bg(v + "--gl vulkan"), "--gl");
  expect_clean_error(bg(v + "--layers world,walls"), "--layers");
  expect_clean_error(bg(v + "--codec vp9"), "--codec");
  expect_clean_error(bg("--frames '" + (dir / "f").string() + "' --from 2 --to 1"), "--to");
  expect_clean_error(bg("--frames '" + (dir / "f").string() + "' --frames-every 0"), "--frames-every");
  expect_clean_error(bg(v + "--dt 0.5"), "--dt");  // the trace's own check comes before any output
}

TEST_F(CliCapture, UnwritablePaths) {
  expect_clean_error(bg("--video '" + (dir / "no/such/dir/v.mp4").string() + "'"), "v.mp4");
  expect_clean_error(bg("--video '" + (dir / "v.avi_nope").string() + "'"), "v.avi_nope");
  // A container FFmpeg knows but that takes no H.264 (WebM) is refused before any output, with
  // the names that work, not at the header as an internal error.
  expect_clean_error(bg("--video '" + (dir / "v.webm").string() + "'"), "expected a name ending in .mp4, .mkv, .mov");
  EXPECT_FALSE(fs::exists(dir / "v.webm"));
  const fs::path holder = scratch_dir("plain_file_holder");
  write_file(holder / "plain", "x");  // a directory cannot be made under a regular file
  expect_clean_error(bg("--frames '" + (holder / "plain/frames").string() + "'"), "plain/frames");
}
