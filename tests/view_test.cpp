// Tests of the live window and of scripts end to end (issue 7): `animat run --script` with
// offscreen screenshots, strict script errors, `animat view` without a display, and, under a
// private Xvfb started by tools/with_xvfb.sh, a scripted window session whose screenshot
// equals the headless frame of the same script.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cmath>
#include <cstring>

#include "render/draw_list.hpp"
#include "render/image.hpp"
#include "render/live.hpp"
#include "render/sim_frame.hpp"
#include "sim/simulation.hpp"
#include "world/scene.hpp"
#include "test_util.hpp"

using namespace animat;
using namespace animat::test;

namespace {

const std::string kScene = std::string(ANIMAT_SOURCE_DIR) + "/scenes/exp1.json";

const std::string kXvfb = std::string("bash '") + ANIMAT_SOURCE_DIR + "/tools/with_xvfb.sh'";

// The scripted session of the issue: run, pause, change a weight, step (a world step and two
// BG steps), screenshot, quit. {SHOT} is replaced by the screenshot's path.
std::string session_script(const std::string& shot, const std::string& video) {
  return "# issue 7 test session\n"
         "at 0 speed 20\n"
         "at 0.5 record start " + video + "\n"
         "at 1.5 pause\n"
         "at 1.5 record stop\n"
         "at 1.5 set W_plan 0.45\n"
         "at 1.5 set Fear 0.2\n"
         "at 1.5 step\n"
         "at 1.5 step 2 bg\n"
         "at 1.5 layer sonar off\n"
         "at 1.5 screenshot " + shot + "\n"
         "at 1.5 quit\n";
}

}  // namespace

TEST(RunScript, ScreenshotsRenderTheScriptedStateOffscreen) {
  const auto dir = scratch_dir("run_script");
  write_file(dir / "s.txt", "at 1 screenshot " + (dir / "a.png").string() + "\nat 1 layer sonar off\nat 1 layer map off\n" +
                                "at 1 screenshot " + (dir / "b.png").string() + "\nat 2 quit\n");
  const RunResult r = run_animat("run " + kScene + " --script '" + (dir / "s.txt").string() + "' --out '" + (dir / "out").string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("screenshot " + (dir / "a.png").string() + " at t = 1 s"), std::string::npos) << r.out;
  const render::Image a = render::read_png((dir / "a.png").string()), b = render::read_png((dir / "b.png").string());
  EXPECT_EQ(a.width, 1280);
  EXPECT_EQ(a.height, 720);
  // Same state, two layers fewer: some pixels change, most do not.
  const render::ImageDiff d = render::compare(a, b, 0);
  EXPECT_GT(d.pixels_over, 100);
  EXPECT_LT(d.fraction_over, 0.2);
  // The run ended by the script, at the first tick at or after 2 s, with its files.
  const std::string summary = read_file(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"end_cause\": \"quit\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"survival_s\": 2.0"), std::string::npos) << summary;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "trace.csv"));
}

TEST(RunScript, BadLinesAreOneLineErrorsAndWriteNothing) {
  const auto dir = scratch_dir("run_script_bad");
  struct Case {
    std::string text, expected;
  } cases[] = {
      {"at 1 pause\n# fine\nat 2 jmp\n", "s.txt:3: unknown action 'jmp'"},
      {"at 1 layer sonr off\n", "s.txt:1: unknown layer 'sonr'"},
      {"at 1 move Ep9 1 1\n", "s.txt:1: no resource labelled 'Ep9'"},
      {"at 1 pause\nat 2 screenshot x.png\n", "s.txt:2: this action waits for t = 2 s while the run is paused"},
  };
  for (const Case& c : cases) {
    write_file(dir / "s.txt", c.text);
    const RunResult r = run_animat("run " + kScene + " --script '" + (dir / "s.txt").string() + "' --out '" + (dir / "out").string() + "'", dir);
    EXPECT_EQ(r.exit_code, 2) << c.text;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << c.text;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
  }
  // The window rejects a bad line the same way, before opening (no display needed).
  write_file(dir / "s.txt", "at 1 pause\nat 2 jmp\n");
  const RunResult v = run_with("env -u DISPLAY", "view " + kScene + " --script '" + (dir / "s.txt").string() + "'", dir);
  EXPECT_EQ(v.exit_code, 2);
  EXPECT_EQ(count_lines(v.err), 1) << v.err;
  EXPECT_NE(v.err.find("s.txt:2: unknown action 'jmp'"), std::string::npos) << v.err;
}

TEST(View, WithoutADisplayItSaysSoInOneLine) {
  const auto dir = scratch_dir("view_nodisplay");
  const RunResult r = run_with("env -u DISPLAY", "view " + kScene, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("animat run SCENE --video"), std::string::npos) << r.err;
  // A display that does not exist: glfwInit fails, same one line.
  const RunResult r2 = run_with("env DISPLAY=:987", "view " + kScene, dir);
  EXPECT_EQ(r2.exit_code, 2);
  EXPECT_EQ(count_lines(r2.err), 1) << r2.err;
  EXPECT_NE(r2.err.find("glfwInit failed"), std::string::npos) << r2.err;
}

TEST(View, ScriptedWindowScreenshotEqualsTheHeadlessFrame) {
  const auto dir = scratch_dir("view_window");
  write_file(dir / "w.txt", session_script((dir / "window.png").string(), (dir / "window.mp4").string()));
  write_file(dir / "h.txt", session_script((dir / "headless.png").string(), (dir / "headless.mp4").string()));
  const RunResult w = run_with(kXvfb, "view " + kScene + " --script '" + (dir / "w.txt").string() + "' --print-fps --window-png '" +
                                          (dir / "whole.png").string() + "' --log-actions '" + (dir / "log.txt").string() + "'",
                               dir);
  if (w.exit_code == 3) GTEST_SKIP() << "no Xvfb: " << w.err;
  ASSERT_EQ(w.exit_code, 0) << w.err;
  EXPECT_NE(w.out.find("animat view: screenshot"), std::string::npos) << w.out;
  EXPECT_EQ(w.out.find(" 0 frames in"), std::string::npos) << w.out;  // the window drew frames
  EXPECT_NE(w.out.find("quit at t = 1.6 s"), std::string::npos) << w.out;
  const RunResult h = run_animat("run " + kScene + " --script '" + (dir / "h.txt").string() + "' --out '" + (dir / "out").string() + "'", dir);
  ASSERT_EQ(h.exit_code, 0) << h.err;

  // Both recorded 1 simulated second through render::Capture (at --speed 10 and 30 fps: 4
  // frames): complete MP4 files.
  for (const char* v : {"window.mp4", "headless.mp4"}) {
    const std::string mp4 = read_file(dir / v);
    EXPECT_GT(mp4.size(), 2000u) << v;
    EXPECT_NE(mp4.substr(0, 16).find("ftyp"), std::string::npos) << v;
  }
  const render::Image win = render::read_png((dir / "window.png").string());
  const render::Image head = render::read_png((dir / "headless.png").string());
  ASSERT_EQ(win.width, head.width);
  ASSERT_EQ(win.height, head.height);
  // Tolerance: every channel of every pixel within 2 levels (the window's context is Mesa's
  // llvmpipe through GLX, the headless one llvmpipe through OSMesa; measured: identical).
  const render::ImageDiff d = render::compare(win, head, 2);
  EXPECT_EQ(d.pixels_over, 0) << "max channel difference " << d.max_channel_diff;
  EXPECT_LE(d.max_channel_diff, 2);

  // The window itself: the controls docked in a 360 px column on the left, then the frame,
  // untouched (nothing covers it).
  const render::Image whole = render::read_png((dir / "whole.png").string());
  ASSERT_EQ(whole.width, head.width + 360);
  ASSERT_EQ(whole.height, head.height);
  long panel_lit = 0, frame_diff = 0;
  for (int y = 0; y < whole.height; ++y) {
    for (int x = 0; x < 360; ++x) panel_lit += whole.pixel(x, y)[0] > 0 || whole.pixel(x, y)[2] > 0;
    for (int x = 360; x < whole.width; ++x) frame_diff += std::memcmp(whole.pixel(x, y), win.pixel(x - 360, y), 3) != 0;
  }
  EXPECT_GT(panel_lit, 10000);
  EXPECT_EQ(frame_diff, 0);

  // The window's log of the session is a script that replays it headless to the same frame
  // (it writes the screenshot under the window's name again).
  const std::string log = read_file(dir / "log.txt");
  EXPECT_NE(log.find("at 1.500000 set W_plan 0.45"), std::string::npos) << log;
  // One world step from 1.5 s, then two BG steps: the first starts the tick of 1.6 s.
  EXPECT_NE(log.find("at 1.550000 step 2 bg\nat 1.600000 layer sonar off"), std::string::npos) << log;
  EXPECT_NE(log.find("at 1.600000 quit"), std::string::npos) << log;
  std::filesystem::rename(dir / "window.png", dir / "window_first.png");
  const RunResult replay = run_animat("run " + kScene + " --script '" + (dir / "log.txt").string() + "' --out '" + (dir / "out2").string() + "'", dir);
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_EQ(render::compare(render::read_png((dir / "window.png").string()), win, 0).pixels_over, 0);
}

// SIGTERM closes the window as the user would: the action log (written line by line) keeps
// every action applied and gets its quit line; the exit status is 128 + SIGTERM.
TEST(View, SigtermKeepsTheActionLog) {
  const auto dir = scratch_dir("view_sigterm");
  write_file(dir / "s.txt", "at 0 speed 1\nat 0.1 set W_plan 0.45\n");
  const RunResult w = run_with(kXvfb + " timeout --preserve-status -s TERM 5", "view " + kScene + " --script '" + (dir / "s.txt").string() +
                                                                   "' --log-actions '" + (dir / "log.txt").string() + "'",
                               dir);
  if (w.exit_code == 3) GTEST_SKIP() << "no Xvfb: " << w.err;
  EXPECT_EQ(w.exit_code, 143) << w.err;
  const std::string log = read_file(dir / "log.txt");
  EXPECT_NE(log.find("at 0.100000 set W_plan 0.45"), std::string::npos) << log;
  EXPECT_NE(log.find(" quit"), std::string::npos) << log;
}

TEST(View, ClicksMapToTheResourceAndTheChannelDrawnThere) {
  const world::Scene scene = world::load_scene(kScene);
  sim::Simulation s(scene, sim::SimParams{});
  render::SimFrameBuilder b;
  for (int k = 0; k < 5; ++k) s.tick(), b.observe(s);
  const render::FrameState f = b.frame(s, 1.0);
  const render::RenderOptions o;
  const render::DrawList d = render::build_draw_list(f, o);
  ASSERT_GT(d.world_px.scale, 0);
  for (std::size_t i = 0; i < f.resources.size(); ++i) {
    const auto& c = f.resources[i].centre_m;
    const render::P2 px{static_cast<float>(d.world_px.ox + (c.x - d.world_px.x0) * d.world_px.scale),
                        static_cast<float>(d.world_px.oy - (c.y - d.world_px.y0) * d.world_px.scale)};
    EXPECT_EQ(render::resource_at(f, d, px), static_cast<int>(i));
    const render::Vec2 back = d.world_px.to_world(px);
    EXPECT_NEAR(back.x, c.x, 1e-3);
    EXPECT_NEAR(back.y, c.y, 1e-3);
    // 0.3 m off the square: nothing.
    EXPECT_EQ(render::resource_at(f, d, {px.x + static_cast<float>(0.6 * d.world_px.scale), px.y}), -1);
  }
  int dorsal_bars = 0, ventral_sectors = 0;
  for (const auto& r : d.rects)
    if (r.tag == render::Tag::DorsalEp) {
      ++dorsal_bars;
      EXPECT_EQ(render::dorsal_channel_at(d, {(r.min.x + r.max.x) / 2, r.max.y - 1}), r.index);
    }
  for (const auto& sec : d.sectors)
    if (sec.tag == render::Tag::VentralEp) {
      ++ventral_sectors;
      const double mid = (sec.a0_rad + sec.a1_rad) / 2, rr = sec.r_inner_px + 10;
      const render::P2 p{static_cast<float>(sec.centre.x + rr * std::cos(mid)), static_cast<float>(sec.centre.y + rr * std::sin(mid))};
      EXPECT_EQ(render::ventral_channel_at(d, p), sec.index);
    }
  EXPECT_EQ(dorsal_bars, 2);
  EXPECT_EQ(ventral_sectors, 36);
  EXPECT_EQ(render::dorsal_channel_at(d, {1, 1}), -1);
  EXPECT_EQ(render::ventral_channel_at(d, {1, 1}), -1);
}
