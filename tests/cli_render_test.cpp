// `animat render SCENE --out FILE.png [--at T]` end to end, and the world -> FrameState adapter
// (render/world_frame.hpp) it uses: the PNG shows the scene's resources where the draw list
// puts them, in their state at T; the scene's captions reach the still and the frames of
// `animat run --frames`; bad input is one line, exit code 2, no file.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "render/draw_list.hpp"
#include "render/image.hpp"
#include "render/world_frame.hpp"
#include "test_util.hpp"
#include "world/scene.hpp"
#include "world/world.hpp"

using namespace animat::test;
namespace fs = std::filesystem;
namespace render = animat::render;

namespace {

const std::string kExp1 = std::string(ANIMAT_SOURCE_DIR) + "/scenes/exp1.json";

// exp1 with the E_P resource appearing at 60 s and the E resource removed at 30 s.
std::string scheduled_scene() {
  std::string text = read_file(kExp1);
  const std::string e = R"({"type": "E", "label": "E", "centre_m": [1.0, 1.0]})";
  const std::string ep = R"({"type": "Ep", "label": "Ep", "centre_m": [6.0, 8.0]})";
  text.replace(text.find(e), e.size(), R"({"type": "E", "label": "E", "centre_m": [1.0, 1.0], "disappear_s": 30})");
  text.replace(text.find(ep), ep.size(), R"({"type": "Ep", "label": "Ep", "centre_m": [6.0, 8.0], "appear_s": 60})");
  return text;
}

// exp1 with its captions replaced by `captions` (an array of caption objects).
std::string with_captions(const nlohmann::json& captions) {
  nlohmann::json j = nlohmann::json::parse(read_file(kExp1));
  j["captions"] = captions;
  return j.dump(1);
}

// Centre pixel of resource i's square in the draw list of this frame at 640x360.
render::P2 resource_centre(const render::FrameState& s, int i) {
  render::RenderOptions o;
  o.width_px = 640;
  o.height_px = 360;
  const render::DrawList d = render::build_draw_list(s, o);
  for (const render::RectItem& r : d.rects)
    if (r.tag == render::Tag::Resource && r.index == i) return {(r.min.x + r.max.x) / 2, (r.min.y + r.max.y) / 2};
  for (const render::LineItem& l : d.lines)
    if (l.tag == render::Tag::ResourceOutline && l.index == i) return {-1, -1};  // drawn as an outline
  return {-2, -2};
}

}  // namespace

TEST(WorldFrame, CopiesGeometryStatesAndPose) {
  const animat::world::Scene sc = animat::world::load_scene(kExp1);
  const animat::world::World w(sc);
  const render::FrameState s = render::world_frame(w);
  EXPECT_EQ(s.arena_max_m.x, 7);
  EXPECT_EQ(s.arena_max_m.y, 9);
  ASSERT_EQ(s.walls.size(), sc.walls.size());
  EXPECT_EQ(s.walls[0].gray, 80);
  ASSERT_EQ(s.resources.size(), 2u);
  EXPECT_EQ(s.resources[1].type, render::ResourceType::Ep);
  EXPECT_EQ(s.resources[1].label, "Ep");
  EXPECT_EQ(s.resources[1].status, render::ResourceStatus::Present);
  EXPECT_TRUE(s.animat.present);
  EXPECT_NEAR(s.animat.position_m.x, 1.5, 1e-5);
  EXPECT_NEAR(s.animat.position_m.y, 4.5, 1e-5);
  EXPECT_EQ(s.animat.radius_m, 0.15);
  animat::Perception p;
  for (int k = 0; k < animat::kCameraSectors; ++k) p.camera_gray[k] = k;
  p.sonar_m.fill(2.0);
  render::FrameState f = s;
  render::fill_perception(f, p);
  EXPECT_EQ(f.animat.camera_gray.size(), 36u);
  EXPECT_EQ(f.animat.camera_gray[35], 35);
  EXPECT_EQ(f.animat.sonar.size(), 8u);
  EXPECT_NEAR(f.animat.sonar[2].direction_rad, animat::world::kPi / 2, 1e-12);
}

TEST(CliRender, StillFrameShowsTheResourcesInTheirColours) {
  const fs::path dir = scratch_dir("render_still");
  const fs::path png = dir / "exp1.png";
  // No caption: exp1's first caption box lies over the bottom of the arena, where E is.
  auto r = run_animat("render '" + kExp1 + "' --out '" + png.string() + "' --size 640x360 --layers -caption", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("exp1.png"), std::string::npos);
  const render::Image img = render::read_png(png.string());
  ASSERT_EQ(img.width, 640);
  ASSERT_EQ(img.height, 360);
  const animat::world::World w(animat::world::load_scene(kExp1));
  const render::FrameState s = render::world_frame(w);
  for (int i = 0; i < 2; ++i) {
    const render::P2 c = resource_centre(s, i);
    ASSERT_GE(c.x, 0) << "resource " << i << " should be a filled square";
    const std::uint8_t* p = img.pixel(static_cast<int>(c.x), static_cast<int>(c.y));
    const render::Color want = render::resource_color(s.resources[i].type);
    EXPECT_EQ(p[0], want.r) << i;
    EXPECT_EQ(p[1], want.g) << i;
    EXPECT_EQ(p[2], want.b) << i;
  }
}

// A still of a scene whose tests start from a pre-built map, drawn without one, says so and
// names the options that give the test's still; exp 1 (no mapping phase) does not.
TEST(CliRender, SaysWhenAProtocolSceneIsDrawnWithoutItsMap) {
  const fs::path dir = scratch_dir("render_unmapped");
  const std::string note = "without a map: this scene's tests start from its mapping run's map (--protocol-map or --map-in)";
  for (const auto& [scene, says] : {std::pair{std::string(ANIMAT_SOURCE_DIR) + "/scenes/exp3_tmaze_1.json", true}, std::pair{kExp1, false}}) {
    const auto r = run_animat("render '" + scene + "' --at 1s --out '" + (dir / "s.png").string() + "' --size 640x360", dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.find(note) != std::string::npos, says) << scene << ": " << r.out;
  }
}

TEST(CliRender, AtTAppliesTheResourceSchedule) {
  const fs::path dir = scratch_dir("render_at");
  write_file(dir / "s.json", scheduled_scene());
  const animat::world::Scene sc = animat::world::load_scene((dir / "s.json").string());
  for (const char* at : {"0", "45s", "2min"}) {
    const fs::path png = dir / (std::string("at_") + at + ".png");
    auto r = run_animat("render '" + (dir / "s.json").string() + "' --out '" + png.string() + "' --size 640x360 --layers world --at " + at, dir);  // world only: the animat may stand on a square
    ASSERT_EQ(r.exit_code, 0) << r.err;
    animat::world::World w(sc);
    const double t = std::string(at) == "0" ? 0 : std::string(at) == "45s" ? 45 : 120;
    animat::world::MotorCommand still;
    while (w.time_s() < t - 1e-9) w.step(std::min(0.1, t - w.time_s()), still);
    const render::FrameState s = render::world_frame(w);
    const bool e_present = t < 30, ep_present = t >= 60;
    EXPECT_EQ(s.resources[0].status == render::ResourceStatus::Present, e_present) << at;
    EXPECT_EQ(s.resources[1].status == render::ResourceStatus::Present, ep_present) << at;
    // In the picture: the square's centre has the type colour only when present.
    const render::Image img = render::read_png(png.string());
    render::FrameState present = s;
    for (auto& res : present.resources) res.status = render::ResourceStatus::Present;
    for (int i = 0; i < 2; ++i) {
      const render::P2 c = resource_centre(present, i);
      const std::uint8_t* p = img.pixel(static_cast<int>(c.x), static_cast<int>(c.y));
      const render::Color want = render::resource_color(s.resources[i].type);
      const bool coloured = p[0] == want.r && p[1] == want.g && p[2] == want.b;
      EXPECT_EQ(coloured, i == 0 ? e_present : ep_present) << at << " resource " << i;
    }
  }
}

TEST(CliRender, BadInputIsOneLineAndNoFile) {
  const fs::path dir = scratch_dir("render_bad");
  const fs::path png = dir / "x.png";
  auto expect_error = [&](const std::string& args, const std::string& must_contain) {
    auto r = run_animat("render " + args, dir);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(must_contain), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(png));
    EXPECT_FALSE(fs::exists(png.string() + ".partial"));
  };
  const std::string out = " --out '" + png.string() + "'";
  const std::string missing = (dir / "missing.json").string(), bad = (dir / "bad.json").string();
  expect_error("'" + missing + "'" + out, "missing.json");
  write_file(bad, R"({"name": "x", "arena": {"width_m": 7}})");
  expect_error("'" + bad + "'" + out, "bad.json");
  expect_error("'" + kExp1 + "'" + out + " --at -5s", "--at");
  expect_error("'" + kExp1 + "'" + out + " --at soon", "--at");
  expect_error("'" + kExp1 + "'" + out + " --size 640", "--size");
  expect_error("'" + kExp1 + "'" + out + " --gl nope", "--gl");
  expect_error("'" + kExp1 + "'" + out + " --phase later", "--phase");
  expect_error("'" + kExp1 + "' --out '" + (dir / "no/dir/x.png").string() + "'", "x.png");
  // A still is a PNG: a name that says otherwise is refused before the run (at 4 h, here).
  expect_error("'" + kExp1 + "' --at 4h --out '" + (dir / "x.jpg").string() + "'", "--out: '" + (dir / "x.jpg").string() +
                                                                                     "': expected a name ending in .png");
  const std::string cap = (dir / "cap.json").string();
  write_file(cap, with_captions({{{"t_s", 1}, {"text", "ok"}, {"duration_s", 0}}}));
  expect_error("'" + cap + "'" + out, "cap.json: captions[0].duration_s: expected a number > 0");
  write_file(cap, with_captions({{{"t_s", 1}, {"text", "ok"}, {"duration_s", 1}, {"on", "lunch"}}}));
  expect_error("'" + cap + "'" + out, "cap.json: captions[0].on: expected an event name (reload_start");
  expect_error("'" + kExp1 + "'" + out + " --condition C", "--condition");
  expect_error("'" + kExp1 + "'" + out + " --map-in '" + missing + "'", "missing.json");
  expect_error("'" + kExp1 + "'" + out + " --seed -1", "--seed");
  expect_error("'" + kExp1 + "'" + out + " --protocol-map", "--protocol-map: scene exp1 has no mapping phase");
}

// The run's own events place event captions; --slowmo and reading time slow the video down
// (the overlay and the frame JSON say at which speed), and --from/--to bound the video.
TEST(CliRender, EventCaptionsAndPacing) {
  const fs::path dir = scratch_dir("render_pacing");
  // node_created fires at the first tick (t = 0.05 s): the chain's first caption; the second
  // waits for the next node after it.
  write_file(dir / "s.json", with_captions({{{"on", "node_created"}, {"t_s", 0}, {"text", "A first node"}, {"duration_s", 0.5}},
                                            {{"on", "node_created"}, {"t_s", 0.2}, {"text", "Another node"}, {"duration_s", 0.5}}}));
  const auto r = run_animat("run '" + (dir / "s.json").string() + "' --duration 3s --out '" + (dir / "out").string() + "' --video '" +
                                (dir / "v.mp4").string() + "' --size 320x180 --speed 10 --fps 10 --from 0 --to 2 --frames '" +
                                (dir / "f").string() + "' --every 1 --slowmo 0.5 --slowmo-on node --slowmo-window 0.1",
                            dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string events = read_file(dir / "out" / "events.csv");
  ASSERT_NE(events.find("0.05,node_created"), std::string::npos) << events;
  int first = 0, second = 0, slow = 0, rows = 0;
  for (int i = 0;; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.json", i);
    if (!fs::exists(dir / "f" / name)) break;
    const auto j = nlohmann::json::parse(read_file(dir / "f" / name));
    ++rows;
    first += j["caption"] == "A first node";
    second += j["caption"] == "Another node";
    slow += j["speed"].get<double>() < 1;
  }
  EXPECT_EQ(rows, 40);  // every step of [0, 2] s after the first tick
  EXPECT_GT(first, 0);
  EXPECT_GT(second, 0);
  EXPECT_GT(slow, 0) << "some frames in slow motion";
  // Bad pacing options: one line naming the option, nothing written.
  for (const std::string& bad : {std::string("--slowmo -1"), std::string("--slowmo-on lunch"), std::string("--caption-s-per-word 99")}) {
    const auto e = run_animat("run '" + kExp1 + "' --duration 1s --out '" + (dir / "bad").string() + "' --video '" + (dir / "b.mp4").string() +
                                  "' " + bad,
                              dir);
    EXPECT_EQ(e.exit_code, 2) << bad;
    EXPECT_EQ(count_lines(e.err), 1) << e.err;
    EXPECT_NE(e.err.find(bad.substr(0, bad.find(' '))), std::string::npos) << e.err;
    EXPECT_FALSE(fs::exists(dir / "b.mp4"));
  }
}

TEST(CliRender, CaptionsReachTheFrameJsonOfRunFrames) {
  // [0.45, 1.45) and [0.95, 1.25): off the 0.05 s tick grid, so no frame sits on a boundary.
  const fs::path dir = scratch_dir("render_captions_run");
  write_file(dir / "s.json", with_captions({{{"t_s", 0.45}, {"text", "First caption"}, {"duration_s", 1.0}},
                                            {{"t_s", 0.95}, {"text", "Second caption"}, {"duration_s", 0.3}}}));
  const fs::path f = dir / "frames";
  auto r = run_animat("run '" + (dir / "s.json").string() + "' --duration 2s --frames '" + f.string() + "' --every 2 --size 320x180 --out '" +
                          (dir / "o").string() + "'",
                      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream table(read_file(f / "frames.csv"));
  std::string line;
  std::getline(table, line);
  ASSERT_EQ(line, "frame,t_s,step,png,json");
  int rows = 0, first = 0, second = 0, none = 0;
  while (std::getline(table, line)) {
    std::istringstream row(line);
    std::string frame, t, step, png, js;
    std::getline(row, frame, ',');
    std::getline(row, t, ',');
    std::getline(row, step, ',');
    std::getline(row, png, ',');
    std::getline(row, js, ',');
    const double t_s = std::stod(t);
    const std::string want = t_s >= 0.95 && t_s < 1.25 ? "Second caption" : t_s >= 0.45 && t_s < 1.45 ? "First caption" : "";
    const auto j = nlohmann::json::parse(read_file(f / js));
    EXPECT_EQ(j["caption"], want) << "t = " << t_s;
    ++rows;
    first += want == "First caption", second += want == "Second caption", none += want.empty();
  }
  EXPECT_EQ(rows, 20);  // t = 0.1, 0.2, ..., 2 s (frames are taken after each tick)
  EXPECT_GT(first, 0);
  EXPECT_GT(second, 0);
  EXPECT_GT(none, 0);
  // A bad caption stops the run before anything is written.
  write_file(dir / "bad.json", with_captions({{{"t_s", -1}, {"text", "x"}, {"duration_s", 1}}}));
  const fs::path bad_out = dir / "bad_out";
  r = run_animat("run '" + (dir / "bad.json").string() + "' --duration 1s --frames '" + (dir / "bad_frames").string() + "' --out '" +
                     bad_out.string() + "'",
                 dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("bad.json: captions[0].t_s: expected a number >= 0"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(bad_out));
  EXPECT_FALSE(fs::exists(dir / "bad_frames"));
}

TEST(CliRender, CaptionAtTIsDrawnInTheCaptionBoxOnly) {
  // The same frame at T = 1 s with and without a caption in effect: the pictures differ, and
  // only inside the caption band (reserved in both: the scene has captions).
  const fs::path dir = scratch_dir("render_captions_still");
  write_file(dir / "with.json", with_captions({{{"t_s", 0.5}, {"text", "The animat explores its environment"}, {"duration_s", 1}}}));
  write_file(dir / "without.json", with_captions({{{"t_s", 1.5}, {"text", "Not yet"}, {"duration_s", 1}}}));
  for (const char* n : {"with", "without"}) {
    auto r = run_animat("render '" + (dir / (std::string(n) + ".json")).string() + "' --at 1s --size 640x360 --out '" +
                            (dir / (std::string(n) + ".png")).string() + "'",
                        dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const render::Image a = render::read_png((dir / "with.png").string()), b = render::read_png((dir / "without.png").string());
  ASSERT_EQ(a.width, 640);
  ASSERT_EQ(b.width, 640);
  render::RenderOptions o;
  o.width_px = 640;
  o.height_px = 360;
  const animat::world::World w(animat::world::load_scene(kExp1));
  render::FrameState f = render::world_frame(w);
  f.caption_band = true;
  const render::Box box = render::build_draw_list(f, o).layout.caption;
  ASSERT_FALSE(box.empty());
  long inside = 0, inside_diff = 0, outside_diff = 0;
  for (int y = 0; y < 360; ++y)
    for (int x = 0; x < 640; ++x) {
      const std::uint8_t *p = a.pixel(x, y), *q = b.pixel(x, y);
      const bool diff = p[0] != q[0] || p[1] != q[1] || p[2] != q[2];
      const bool in = x >= box.x0 - 1 && x <= box.x1 + 1 && y >= box.y0 - 1 && y <= box.y1 + 1;
      inside += in;
      inside_diff += in && diff;
      outside_diff += !in && diff;
    }
  EXPECT_EQ(outside_diff, 0);
  EXPECT_GT(inside_diff, 300) << "the caption's text, of " << inside << " pixels in the band";
}
