// Tests of src/world: the strict scene loader, the Box2D world and its kinematics, resources,
// and the metabolism.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <bit>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "core/errors.hpp"
#include "test_util.hpp"
#include "core/random_stream.hpp"
#include "world/free_space.hpp"
#include "world/metabolism.hpp"
#include "world/scene.hpp"
#include "world/world.hpp"

using namespace animat;
using namespace animat::world;
using json = nlohmann::json;

namespace {

// A 4 m x 4 m box, one E_P resource, start in the middle heading east.
const char* kBox = R"({
  "name": "box",
  "arena": {"width_m": 4, "height_m": 4},
  "walls": [
    {"points": [[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]], "gray": 100},
    {"label": "inner", "points": [[3, 3], [3, 3.8]], "gray": 200}
  ],
  "resources": [{"type": "Ep", "centre_m": [1, 1]}],
  "start": {"x_m": 2, "y_m": 2, "heading_deg": 0},
  "saliences": {"preset": "exp1_2"},
  "seed": 7
})";

json box() { return json::parse(kBox); }

// The InputError message parse_scene gives for `j`, or "" if it loads.
std::string error_of(const json& j) {
  try {
    parse_scene(j.dump(), "t.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// ---------------------------------------------------------------- scene loader

TEST(Scene, LoadsMinimalSceneWithDefaults) {
  const Scene s = parse_scene(kBox, "box.json");
  EXPECT_EQ(s.name, "box");
  EXPECT_EQ(s.walls.size(), 5u);  // the closed polyline gives 4 segments, plus the inner one
  EXPECT_EQ(s.walls[4].label, "inner");
  EXPECT_EQ(s.walls[4].source, 1);
  ASSERT_EQ(s.resources.size(), 1u);
  EXPECT_EQ(s.resources[0].label, "Ep1");
  EXPECT_DOUBLE_EQ(s.resources[0].size_m, 0.5);
  EXPECT_TRUE(std::isinf(s.resources[0].capacity));
  EXPECT_DOUBLE_EQ(s.metabolism.e_decay_per_s, 1.0 / 1980.0);
  EXPECT_DOUBLE_EQ(s.body.radius_m, 0.15);
  EXPECT_DOUBLE_EQ(s.body.speed_mps, 0.40);
  EXPECT_NEAR(s.body.turn_rate_rad_s, deg_to_rad(10), 1e-15);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.bg_preset, "paper");
  EXPECT_DOUBLE_EQ(s.initial.E, 1.0);
  EXPECT_FALSE(s.saliences.w_plan.has_value());
}

TEST(Scene, ErrorsNameFileKeyPathAndWhatWasAllowed) {
  struct Case {
    const char* what;
    std::function<void(json&)> edit;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"gray 300", [](json& j) { j["walls"][1]["gray"] = 300; }, "t.json: walls[1].gray: expected an integer 0..255, got 300"},
      {"gray float", [](json& j) { j["walls"][0]["gray"] = 12.5; }, "t.json: walls[0].gray: expected an integer 0..255, got 12.5"},
      {"resource gray on a wall", [](json& j) { j["walls"][0]["gray"] = 127; }, "t.json: walls[0].gray: expected a wall gray other than 255 (E), 127 (E_P) and 31 (DA), got 127"},
      {"unknown key", [](json& j) { j["resources"][0]["colour"] = 3; }, "t.json: resources[0].colour: unknown key (allowed here:"},
      {"unknown top key", [](json& j) { j["sede"] = 3; }, "t.json: sede: unknown key"},
      {"missing key", [](json& j) { j.erase("start"); }, "t.json: start: missing required key"},
      {"missing nested", [](json& j) { j["arena"].erase("height_m"); }, "t.json: arena.height_m: missing required key"},
      {"wrong type", [](json& j) { j["arena"]["width_m"] = "4"; }, "t.json: arena.width_m: expected a number in (0, 1000], got \"4\""},
      {"negative size", [](json& j) { j["resources"][0]["size_m"] = -0.5; }, "t.json: resources[0].size_m: expected a number in (0, 5], got -0.5"},
      {"bad type name", [](json& j) { j["resources"][0]["type"] = "food"; }, "t.json: resources[0].type: expected one of \"E\", \"Ep\", \"DA\", got \"food\""},
      {"resource outside", [](json& j) { j["resources"][0]["centre_m"] = {3.9, 1}; }, "t.json: resources[0].centre_m: the 0.5 m square at (3.9, 1) is not inside the arena"},
      {"resource on a wall", [](json& j) { j["resources"][0]["centre_m"] = {3.1, 3.4}; }, "t.json: resources[0]: the 0.5 m square at (3.1, 3.4) touches walls[1]"},
      {"zero-length wall", [](json& j) { j["walls"][1]["points"] = {{3, 3}, {3, 3}}; }, "t.json: walls[1].points[1]: zero-length wall segment (same point as points[0])"},
      {"wall outside", [](json& j) { j["walls"][1]["points"][1] = {3, 4.5}; }, "t.json: walls[1].points[1]: point (3, 4.5) is outside the arena"},
      {"start in a wall", [](json& j) { j["start"]["x_m"] = 3.05; j["start"]["y_m"] = 3.4; }, "t.json: start: the animat's 0.3 m disc at (3.05, 3.4) overlaps walls[1]"},
      {"start outside", [](json& j) { j["start"]["x_m"] = 5; }, "t.json: start: the animat's disc at (5, 2) is not inside the arena"},
      {"open boundary", [](json& j) { j["walls"][0]["points"] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 1}}; }, "t.json: walls: the arena boundary is not closed: the west side (x = 0) has no wall from y = 0 to y = 1 m"},
      {"bad preset", [](json& j) { j["saliences"]["preset"] = "exp2"; }, "t.json: saliences.preset: expected one of \"exp1_2\", \"exp3_1\", \"exp3_2\", got \"exp2\""},
      {"bad bg preset", [](json& j) { j["bg_preset"] = "gpr41"; }, "t.json: bg_preset: expected one of \"paper\", \"gpr40\", got \"gpr41\""},
      {"negative seed", [](json& j) { j["seed"] = -1; }, "t.json: seed: expected an integer 0.."},
      {"E out of range", [](json& j) { j["internal"] = {{"E", 1.5}}; }, "t.json: internal.E: expected a number in (0, 1], got 1.5"},
      {"bad point", [](json& j) { j["walls"][1]["points"][0] = {3}; }, "t.json: walls[1].points[0]: expected a point [x_m, y_m], got an array"},
      {"too few points", [](json& j) { j["walls"][1]["points"] = {{3, 3}}; }, "t.json: walls[1].points: expected at least 2 elements, got 1"},
      {"disappear before appear", [](json& j) { j["resources"][0]["appear_s"] = 10; j["resources"][0]["disappear_s"] = 5; }, "t.json: resources[0].disappear_s: expected a number in (10, 1e+09], got 5"},
      {"duplicate label", [](json& j) { j["resources"].push_back({{"type", "Ep"}, {"label", "Ep1"}, {"centre_m", {2, 1}}}); }, "t.json: resources[1].label: duplicate resource label \"Ep1\""},
      {"bad comment", [](json& j) { j["walls"][0]["_comment"] = 3; }, "t.json: walls[0]._comment: expected a string or an array of strings"},
      {"protocol absent label", [](json& j) { j["protocol"] = {{"experiment", "exp2_new"}, {"rows", {{{"label", "c"}, {"absent", {"Ep9"}}}}}}; }, "t.json: protocol.rows[0].absent[0]: no resource labelled \"Ep9\" in this scene"},
      {"region inverted", [](json& j) { j["regions"] = {{{"name", "r"}, {"min_m", {2, 2}}, {"max_m", {1, 3}}}}; }, "t.json: regions[0].max_m: expected max_m above and to the right of min_m"},
  };
  for (const auto& c : cases) {
    json j = box();
    c.edit(j);
    const std::string e = error_of(j);
    EXPECT_EQ(e.rfind(c.expected, 0), 0u) << c.what << "\n  got:      " << e << "\n  expected: " << c.expected;
    EXPECT_EQ(e.find('\n'), std::string::npos) << c.what;
  }
}

TEST(Scene, RejectsDuplicateKeysAndBadJsonWithPosition) {
  std::string dup = kBox;
  dup.replace(dup.find("\"seed\": 7"), 9, "\"seed\": 7, \"seed\": 8");
  try {
    parse_scene(dup, "d.json");
    FAIL() << "duplicate key accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "d.json: seed: duplicate key");
  }
  std::string dup2 = kBox;
  dup2.replace(dup2.find("\"gray\": 200"), 11, "\"gray\": 200, \"gray\": 201");
  try {
    parse_scene(dup2, "d.json");
    FAIL() << "duplicate key accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "d.json: walls[1].gray: duplicate key");
  }
  try {
    parse_scene("{\n  \"name\": \"x\",\n  \"arena\": {,}\n}", "b.json");
    FAIL() << "bad JSON accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("b.json:3:13: invalid JSON", 0), 0u) << e.what();
  }
  try {
    load_scene("/nonexistent/scene.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/scene.json: cannot open the scene file");
  }
}

TEST(Scene, CaptionsLoadInFileOrderWithComments) {
  json j = box();
  j["captions"] = {{{"_comment", "the second one first: any order is allowed"}, {"t_s", 30}, {"text", "Later"}, {"duration_s", 5}},
                   {{"t_s", 0}, {"text", "At the start"}, {"duration_s", 12.5}}};
  const Scene s = parse_scene(j.dump(), "c.json");
  ASSERT_EQ(s.captions.size(), 2u);
  EXPECT_EQ(s.captions[0].text, "Later");
  EXPECT_DOUBLE_EQ(s.captions[0].t_s, 30);
  EXPECT_DOUBLE_EQ(s.captions[1].duration_s, 12.5);
  EXPECT_TRUE(parse_scene(kBox, "box.json").captions.empty());  // optional
  j["captions"] = json::array();
  EXPECT_TRUE(parse_scene(j.dump(), "c.json").captions.empty());
}

TEST(Scene, CaptionErrorsNameTheKeyPathAndWhatWasExpected) {
  const json ok = {{"t_s", 1}, {"text", "Hello"}, {"duration_s", 2}};
  auto with = [&](const std::string& key, const json& v) {
    json c = ok;
    if (v.is_null()) c.erase(key);
    else c[key] = v;
    json j = box();
    j["captions"] = {ok, c};
    return j;
  };
  const std::string one_line = "expected a non-empty string of at most 160 characters on one line";
  struct Case {
    json scene;
    std::string expected;
  };
  json not_array = box(), not_object = box(), unknown = box();
  not_array["captions"] = "Hello";
  not_object["captions"] = {ok, 3};
  unknown["captions"] = {ok, {{"t_s", 1}, {"text", "x"}, {"duration_s", 2}, {"colour", "red"}}};
  const std::vector<Case> cases = {
      {not_array, "t.json: captions: expected an array, got a string"},
      {not_object, "t.json: captions[1]: expected an object, got a number"},
      {unknown, "t.json: captions[1].colour: unknown key (allowed here: duration_s, on, t_s, text, _comment)"},
      {with("t_s", nullptr), "t.json: captions[1].t_s: missing required key"},
      {with("t_s", -1), "t.json: captions[1].t_s: expected a number >= 0 (simulated seconds), got -1"},
      {with("t_s", "10s"), "t.json: captions[1].t_s: expected a number >= 0 (simulated seconds), got \"10s\""},
      {with("text", nullptr), "t.json: captions[1].text: missing required key"},
      {with("text", ""), "t.json: captions[1].text: " + one_line + ", got an empty text"},
      {with("text", "   "), "t.json: captions[1].text: " + one_line + ", got an empty text"},
      {with("text", 5), "t.json: captions[1].text: " + one_line + ", got 5"},
      {with("text", "two\nlines"), "t.json: captions[1].text: " + one_line + ", got a line break"},
      {with("text", std::string(161, 'a')), "t.json: captions[1].text: " + one_line + ", got 161 characters"},
      {with("duration_s", nullptr), "t.json: captions[1].duration_s: missing required key"},
      {with("duration_s", 0), "t.json: captions[1].duration_s: expected a number > 0 (simulated seconds), got 0"},
      {with("duration_s", -3), "t.json: captions[1].duration_s: expected a number > 0 (simulated seconds), got -3"},
      {with("duration_s", true), "t.json: captions[1].duration_s: expected a number > 0 (simulated seconds), got true"},
  };
  for (const auto& c : cases) {
    const std::string e = error_of(c.scene);
    EXPECT_EQ(e, c.expected);
    EXPECT_EQ(e.find('\n'), std::string::npos);
  }
  EXPECT_EQ(error_of(with("text", std::string(160, 'a'))), "");  // the limit itself is allowed
}

TEST(Scene, CaptionAtStartInclusiveEndExclusiveLatestStartedWins) {
  const std::vector<Caption> c = {
      {10, "A", 20, ""},   // [10, 30)
      {25, "B", 10, ""},   // [25, 35): overlaps A, started later
      {40, "C", 5, ""},    // [40, 45)
      {40, "D", 2, ""},    // [40, 42): same start as C, later in the list
      {50, "E", 100, ""},  // [50, 150)
      {60, "F", 5, ""},    // [60, 65): inside E
  };
  EXPECT_EQ(caption_at(c, 0), "");
  EXPECT_EQ(caption_at(c, 9.999), "");
  EXPECT_EQ(caption_at(c, 10), "A");  // start inclusive
  EXPECT_EQ(caption_at(c, 24.9), "A");
  EXPECT_EQ(caption_at(c, 25), "B");  // the latest started wins
  EXPECT_EQ(caption_at(c, 30), "B");  // A ended (end exclusive)
  EXPECT_EQ(caption_at(c, 34.999), "B");
  EXPECT_EQ(caption_at(c, 35), "");   // end exclusive
  EXPECT_EQ(caption_at(c, 40), "D");  // equal starts: the later in the list
  EXPECT_EQ(caption_at(c, 42), "C");  // D ended, C still on
  EXPECT_EQ(caption_at(c, 45), "");
  EXPECT_EQ(caption_at(c, 59), "E");
  EXPECT_EQ(caption_at(c, 62), "F");
  EXPECT_EQ(caption_at(c, 65), "E");  // back to the earlier, longer one
  EXPECT_EQ(caption_at(c, 150), "");
  EXPECT_EQ(caption_at({}, 10), "");
  // The order of the list matters only for equal starts.
  std::vector<Caption> r(c.rbegin(), c.rend());
  EXPECT_EQ(caption_at(r, 25), "B");
  EXPECT_EQ(caption_at(r, 62), "F");
  EXPECT_EQ(caption_at(r, 40), "C");
}

TEST(Scene, CheckCommandValidatesShippedScenesAndFailsCleanly) {
  const auto dir = test::scratch_dir("world_check");
  for (const char* n : {"exp1", "exp2_new", "exp2_exhausted", "exp3_danger", "exp3_nodanger", "exp3_tmaze_1",
                        "exp3_tmaze_1.5", "exp3_tmaze_2"}) {
    const auto r = test::run_animat(std::string("check '") + ANIMAT_SOURCE_DIR + "/scenes/" + n + ".json'", dir);
    EXPECT_EQ(r.exit_code, 0) << n << ": " << r.err;
    EXPECT_NE(r.out.find("valid"), std::string::npos) << n;
    EXPECT_EQ(r.out.find("NOT REACHABLE"), std::string::npos) << n;
    EXPECT_NE(r.out.find("m from the start"), std::string::npos) << n;
  }
  // A resource walled in: valid, but reported unreachable.
  json boxed = box();
  boxed["walls"].push_back({{"points", {{0.5, 0.5}, {1.5, 0.5}, {1.5, 1.5}, {0.5, 1.5}, {0.5, 0.5}}}, {"gray", 60}});
  test::write_file(dir / "boxed.json", boxed.dump());
  const auto rb = test::run_animat("check '" + (dir / "boxed.json").string() + "'", dir);
  EXPECT_EQ(rb.exit_code, 0) << rb.err;
  EXPECT_NE(rb.out.find("NOT REACHABLE"), std::string::npos) << rb.out;
  json j = box();
  j["walls"][1]["gray"] = 300;
  test::write_file(dir / "bad.json", j.dump(2));
  const auto r = test::run_animat("check '" + (dir / "bad.json").string() + "'", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("bad.json: walls[1].gray: expected an integer 0..255, got 300"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

// ---------------------------------------------------------------- kinematics

TEST(World, DrivesStraightAtFortyCentimetresPerSecond) {
  World w(parse_scene(kBox, "box"));
  for (int i = 0; i < 25; ++i) w.step(0.1, {true, 0.0});
  EXPECT_NEAR(w.pose().x_m, 3.0, 1e-4);
  EXPECT_NEAR(w.pose().y_m, 2.0, 1e-4);
  EXPECT_NEAR(w.distance_travelled_m(), 1.0, 1e-4);
  EXPECT_NEAR(w.time_s(), 2.5, 1e-12);
  EXPECT_FALSE(w.in_contact());
}

TEST(World, TurnsAtTenDegreesPerSecondWithoutOvershoot) {
  World w(parse_scene(kBox, "box"));
  const double target = deg_to_rad(90);
  for (int i = 0; i < 45; ++i) w.step(0.1, {false, target});
  EXPECT_NEAR(rad_to_deg(w.pose().heading_rad), 45.0, 1e-9);
  EXPECT_NEAR(w.pose().x_m, 2.0, 1e-6);  // stood still
  for (int i = 0; i < 100; ++i) w.step(0.1, {false, target});
  EXPECT_NEAR(rad_to_deg(w.pose().heading_rad), 90.0, 1e-9);
  // The short way round: from 90 deg to -170 deg is 100 deg counter-clockwise (through 180).
  w.step(1.0, {false, deg_to_rad(-170)});
  EXPECT_NEAR(rad_to_deg(w.pose().heading_rad), 100.0, 1e-9);
  // rotate = false keeps the heading.
  w.step(1.0, {false, 0.0, false});
  EXPECT_NEAR(rad_to_deg(w.pose().heading_rad), 100.0, 1e-9);
}

TEST(World, TurningInPlaceKeepsItsSideWhenCommitted) {
  World w(parse_scene(kBox, "box"));
  // Off (the default): from 10 deg, -150 deg is the short way clockwise.
  w.step(1.0, {false, deg_to_rad(150)});
  EXPECT_NEAR(rad_to_deg(w.pose().heading_rad), 10.0, 1e-9);
  w.step(1.0, {false, deg_to_rad(-150)});
  EXPECT_NEAR(rad_to_deg(w.pose().heading_rad), 0.0, 1e-9);
  World c(parse_scene(kBox, "box"));
  c.set_turn_commit(true);
  c.step(1.0, {false, deg_to_rad(150)});
  EXPECT_NEAR(rad_to_deg(c.pose().heading_rad), 10.0, 1e-9);
  c.step(1.0, {false, deg_to_rad(-150)});  // still more than 90 deg away: keeps turning left
  EXPECT_NEAR(rad_to_deg(c.pose().heading_rad), 20.0, 1e-9);
  c.step(1.0, {false, deg_to_rad(-20)});   // within 90 deg: the short way again (clockwise)
  EXPECT_NEAR(rad_to_deg(c.pose().heading_rad), 10.0, 1e-9);
}

TEST(World, SlowsWhileTurningByTheCosineOfTheRemainingError) {
  World w(parse_scene(kBox, "box"));
  w.step(0.1, {true, deg_to_rad(60)});  // turns 1 deg, 59 deg left
  EXPECT_NEAR(w.last_speed_mps(), 0.4 * std::cos(deg_to_rad(59)), 1e-12);
  EXPECT_NEAR(rad_to_deg(w.pose().heading_rad), 1.0, 1e-9);
  World b(parse_scene(kBox, "box"));
  b.step(0.1, {true, deg_to_rad(150)});  // 149 deg left: turns in place
  EXPECT_EQ(b.last_speed_mps(), 0.0);
  EXPECT_NEAR(b.pose().x_m, 2.0, 1e-6);
}

TEST(World, NeverPassesThroughAWallAndReportsContact) {
  World w(parse_scene(kBox, "box"));
  for (int i = 0; i < 200; ++i) {  // 20 s pushing east into the wall at x = 4
    w.step(0.1, {true, 0.0});
    ASSERT_LT(w.pose().x_m, 4.0 - 0.15 + 0.01) << "step " << i;
  }
  EXPECT_GT(w.pose().x_m, 4.0 - 0.15 - 0.02);
  EXPECT_TRUE(w.in_contact());
  EXPECT_GT(w.contact_duration_s(), 10.0);
  for (int i = 0; i < 180; ++i) w.step(0.1, {true, kPi});  // turn away (18 s) and leave
  EXPECT_LT(w.pose().x_m, 4.0 - 0.15 - 0.05);
  EXPECT_FALSE(w.in_contact());
  EXPECT_EQ(w.contact_duration_s(), 0.0);
  // Along a diagonal into the corner: slides, stays inside.
  World c(parse_scene(kBox, "box"));
  for (int i = 0; i < 300; ++i) {
    c.step(0.05, {true, deg_to_rad(-45)});
    ASSERT_GT(c.pose().y_m, 0.15 - 0.01);
    ASSERT_LT(c.pose().x_m, 4.0 - 0.15 + 0.01);
  }
}

TEST(World, StepIsDeterministic) {
  auto run = [] {
    World w(parse_scene(kBox, "box"));
    double h = 0;
    for (int i = 0; i < 2000; ++i) {
      w.step(0.05, {i % 300 < 250, std::sin(i * 0.013) * 3.0});
      h = h * 1.000001 + w.pose().x_m * 3 + w.pose().y_m * 7 + w.pose().heading_rad;
    }
    return h;
  };
  EXPECT_EQ(run(), run());
}

// world.cpp replaces Box2D's profiling timer with one that reads no clock: a step whose contact
// callback sleeps 5 ms is still timed 0 ms (the library's timer would give >= 5).
TEST(World, Box2DTimerReadsNoClock) {
  struct Slow : b2ContactListener {
    int calls = 0;
    void PreSolve(b2Contact*, const b2Manifold*) override {
      ++calls;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  } slow;
  b2World b(b2Vec2(0.0f, 0.0f));
  b.SetContactListener(&slow);
  b2CircleShape c;
  c.m_radius = 0.5f;
  for (const float x : {0.0f, 0.5f}) {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(x, 0.0f);
    b.CreateBody(&bd)->CreateFixture(&c, 1.0f);
  }
  b.Step(0.05f, 8, 3);
  b.Step(0.05f, 8, 3);
  ASSERT_GT(slow.calls, 0);
  EXPECT_EQ(b.GetProfile().collide, 0.0f);
  EXPECT_EQ(b.GetProfile().step, 0.0f);
}

// World::step_alone against Box2D's step: every shipped scene driven at random headings (into
// the walls and along them, standing still, turning, set_pose to free places) by a world that
// takes it and one that never does; every pose, contact state and distance the same bits.
TEST(World, AloneStepsAreBox2DSteps) {
  auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  for (const char* n : {"exp1", "exp2_new", "exp2_exhausted", "exp3_danger", "exp3_nodanger", "exp3_tmaze_1",
                        "exp3_tmaze_1.5", "exp3_tmaze_2"}) {
    const Scene s = load_scene(std::string(ANIMAT_SOURCE_DIR) + "/scenes/" + n + ".json");
    const FreeSpace fs(s);
    World w(s), box2d(s);
    box2d.set_alone_steps(false);
    RandomStream rng(3, std::string("alone steps ") + n);
    MotorCommand cmd{true, 0.0};
    long contacts = 0;
    for (int i = 0; i < 6000; ++i) {
      if (i % 150 == 0) cmd = {rng.uniform(0, 1) < 0.8, rng.uniform(-kPi, kPi), rng.uniform(0, 1) < 0.9};
      if (i % 2000 == 1999) {  // now and then to a free place
        const Vec2 q{rng.uniform(0, s.width_m), rng.uniform(0, s.height_m)};
        if (fs.free(q)) w.set_pose({q.x, q.y, 0.0}), box2d.set_pose({q.x, q.y, 0.0});
      }
      w.step(0.05, cmd);
      box2d.step(0.05, cmd);
      ASSERT_EQ(bits(w.pose().x_m), bits(box2d.pose().x_m)) << n << " step " << i;
      ASSERT_EQ(bits(w.pose().y_m), bits(box2d.pose().y_m)) << n << " step " << i;
      ASSERT_EQ(bits(w.pose().heading_rad), bits(box2d.pose().heading_rad)) << n << " step " << i;
      ASSERT_EQ(w.in_contact(), box2d.in_contact()) << n << " step " << i;
      ASSERT_EQ(bits(w.contact_duration_s()), bits(box2d.contact_duration_s())) << n << " step " << i;
      ASSERT_EQ(bits(w.distance_travelled_m()), bits(box2d.distance_travelled_m())) << n << " step " << i;
      contacts += w.in_contact();
    }
    EXPECT_GT(w.alone_steps(), 100) << n;
    EXPECT_GT(contacts, 100) << n;
    EXPECT_EQ(box2d.alone_steps(), 0) << n;
  }
}

TEST(World, RejectsNonFiniteCommands) {
  World w(parse_scene(kBox, "box"));
  EXPECT_THROW(w.step(0.1, {true, std::nan("")}), std::runtime_error);
  EXPECT_THROW(w.step(0.0, {true, 0.0}), std::invalid_argument);
}

// ---------------------------------------------------------------- resources

TEST(World, ResourceScheduleAndPhasesAndRemoval) {
  json j = box();
  j["resources"] = {{{"type", "Ep"}, {"centre_m", {1, 1}}, {"appear_s", 1.0}, {"disappear_s", 2.0}},
                    {{"type", "E"}, {"centre_m", {1, 3}}, {"present_in", {{"mapping", false}}}},
                    {{"type", "DA"}, {"centre_m", {2, 3}}, {"present_in", {{"test", false}}}}};
  const Scene s = parse_scene(j.dump(), "s");
  World test(s, Phase::Test);
  EXPECT_EQ(test.resources()[0].state, ResourceState::Absent);
  EXPECT_EQ(test.resources()[1].state, ResourceState::Present);
  EXPECT_EQ(test.resources()[2].state, ResourceState::Absent);
  EXPECT_EQ(test.visual_segments().size(), s.walls.size() + 4);
  const auto v0 = test.visual_version();
  for (int i = 0; i < 10; ++i) test.step(0.1, {false, 0});
  EXPECT_EQ(test.resources()[0].state, ResourceState::Present);  // at t = 1 s
  EXPECT_NE(test.visual_version(), v0);
  EXPECT_EQ(test.visual_segments().size(), s.walls.size() + 8);
  for (int i = 0; i < 10; ++i) test.step(0.1, {false, 0});
  EXPECT_EQ(test.resources()[0].state, ResourceState::Absent);  // from t = 2 s on
  World mapping(s, Phase::Mapping);
  EXPECT_EQ(mapping.resources()[1].state, ResourceState::Absent);
  EXPECT_EQ(mapping.resources()[2].state, ResourceState::Present);
  World removed(s, Phase::Test, {"E1"});
  EXPECT_EQ(removed.resources()[1].state, ResourceState::Absent);
  removed.set_removed(1, false);
  EXPECT_EQ(removed.resources()[1].state, ResourceState::Present);
}

TEST(World, CapacityExhaustsAResource) {
  json j = box();
  j["resources"][0]["capacity"] = 0.3;
  World w(parse_scene(j.dump(), "s"));
  EXPECT_DOUBLE_EQ(w.consume(0, 0.2), 0.2);
  EXPECT_EQ(w.resources()[0].state, ResourceState::Present);
  EXPECT_NEAR(w.consume(0, 0.2), 0.1, 1e-15);
  EXPECT_EQ(w.resources()[0].state, ResourceState::Exhausted);
  EXPECT_EQ(w.consume(0, 0.2), 0.0);
  EXPECT_EQ(w.visual_segments().size(), w.walls().size());  // no longer seen
}

TEST(World, UsableBelowSeventyCentimetresAndNotThroughWalls) {
  json j = box();
  j["resources"] = {{{"type", "Ep"}, {"centre_m", {1, 1}}}, {{"type", "E"}, {"centre_m", {3.4, 3.4}}}};
  World w(parse_scene(j.dump(), "s"));
  w.set_pose({1.69, 1.0, 0});
  EXPECT_EQ(w.usable_resource(ResourceType::Ep), 0);
  EXPECT_EQ(w.usable_resource(ResourceType::E), -1);
  w.set_pose({1.71, 1.0, 0});
  EXPECT_EQ(w.usable_resource(ResourceType::Ep), -1);
  // The E square at (3.4, 3.4) is behind the inner wall x = 3 for an animat at (2.8, 3.4).
  w.set_pose({2.8, 3.4, 0});
  EXPECT_EQ(w.usable_resource(ResourceType::E), -1);
  w.set_pose({3.4, 2.8, 0});
  EXPECT_EQ(w.usable_resource(ResourceType::E), 1);
}

// ---------------------------------------------------------------- metabolism

TEST(Metabolism, EnergyRunsOutIn1980SecondsUntouched) {
  Metabolism m(MetabolismParams{}, 1.0, 1.0);
  double t = 0;
  const double dt = 0.01;
  while (!m.dead() && t < 3000) {
    m.step(dt, ConsummatoryAct::None, false);
    t += dt;
  }
  EXPECT_NEAR(t, 1980.0, 0.02);
  EXPECT_EQ(m.state().E, 0.0);
  EXPECT_EQ(m.state().Ep, 1.0);
  const double e = m.state().E;
  m.step(1.0, ConsummatoryAct::ReloadE, true);
  EXPECT_EQ(m.state().E, e);  // dead stays dead
}

TEST(Metabolism, ReloadingNeedsAUsableResourceAndRespectsLimits) {
  MetabolismParams p;
  Metabolism m(p, 0.5, 0.2);
  EXPECT_EQ(m.step(1.0, ConsummatoryAct::ReloadEp, false), 0.0);
  EXPECT_NEAR(m.state().Ep, 0.2, 1e-15);
  EXPECT_NEAR(m.step(1.0, ConsummatoryAct::ReloadEp, true), 0.05, 1e-15);
  EXPECT_NEAR(m.state().Ep, 0.25, 1e-15);
  EXPECT_NEAR(m.state().E, 0.5 - 2.0 / 1980, 1e-15);
  // Conversion E_P -> E one for one, net of the decay.
  const double e0 = m.state().E, ep0 = m.state().Ep;
  EXPECT_NEAR(m.step(2.0, ConsummatoryAct::ReloadE, true), 0.1, 1e-15);
  EXPECT_NEAR(m.state().E, e0 + 0.1 - 2.0 / 1980, 1e-15);
  EXPECT_NEAR(m.state().Ep, ep0 - 0.1, 1e-15);
  // Limited by the E_P available, by the room below 1, and by what the resource still has.
  Metabolism low(p, 0.5, 0.01);
  EXPECT_NEAR(low.step(1.0, ConsummatoryAct::ReloadE, true), 0.01, 1e-15);
  EXPECT_EQ(low.state().Ep, 0.0);
  Metabolism full(p, 1.0, 0.99);
  EXPECT_NEAR(full.step(1.0, ConsummatoryAct::ReloadEp, true), 0.01, 1e-12);
  EXPECT_EQ(full.state().Ep, 1.0);
  Metabolism cap(p, 1.0, 0.0);
  EXPECT_NEAR(cap.step(1.0, ConsummatoryAct::ReloadEp, true, 0.02), 0.02, 1e-15);
}

TEST(Metabolism, StepsWithTheWorldsResourcesAndDepletesThem) {
  json j = box();
  j["resources"] = {{{"type", "Ep"}, {"centre_m", {1, 1}}, {"capacity", 0.12}}, {{"type", "E"}, {"centre_m", {3.4, 1}}}};
  World w(parse_scene(j.dump(), "s"));
  Metabolism m(MetabolismParams{}, 0.5, 0.0);
  EXPECT_EQ(step_metabolism(w, m, 1.0, ConsummatoryAct::ReloadEp), -1);  // at (2, 2): 1.41 m away
  EXPECT_EQ(m.state().Ep, 0.0);
  w.set_pose({1.5, 1.0, 0});
  for (int i = 0; i < 3; ++i) EXPECT_EQ(step_metabolism(w, m, 1.0, ConsummatoryAct::ReloadEp), 0);
  EXPECT_NEAR(m.state().Ep, 0.12, 1e-15);  // 0.05 + 0.05 + the 0.02 left
  EXPECT_EQ(w.resources()[0].state, ResourceState::Exhausted);
  EXPECT_EQ(step_metabolism(w, m, 1.0, ConsummatoryAct::ReloadEp), -1);
  EXPECT_EQ(step_metabolism(w, m, 1.0, ConsummatoryAct::ReloadE), -1);  // E is 1.9 m away
  w.set_pose({2.9, 1.0, 0});
  const double e0 = m.state().E;
  EXPECT_EQ(step_metabolism(w, m, 1.0, ConsummatoryAct::ReloadE), 1);
  EXPECT_NEAR(m.state().E, e0 + 0.05 - 1.0 / 1980, 1e-15);
  EXPECT_NEAR(m.state().Ep, 0.07, 1e-15);
  EXPECT_TRUE(std::isinf(w.resources()[1].remaining));
}

// The scene's name, a resource's label and a region's name are words: they make file names (an
// experiment's maps/<name>.map.json) and script words. "../x" had put a map outside maps/.
TEST(Scene, NamesAndLabelsAreWords) {
  const std::string expected = "expected a name of 1 to 64 letters, digits, '_', '.' or '-', beginning with a letter, digit or '_', got ";
  auto error = [](const json& j) {
    try {
      parse_scene(j.dump(), "w.json");
      return std::string("accepted");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
  };
  for (const std::string& bad : std::vector<std::string>{"", "../x", "a b", ".hidden", "-x", "a\nb", std::string(65, 'a')}) {
    json j = box();
    j["name"] = bad;
    EXPECT_EQ(error(j).rfind("w.json: name: " + expected, 0), 0u) << error(j);
  }
  json j = box();
  j["name"] = "exp3_tmaze_1.5";
  EXPECT_EQ(error(j), "accepted");
  j["regions"] = {{{"name", "left branch"}, {"min_m", {0.5, 0.5}}, {"max_m", {1, 1}}}};
  EXPECT_EQ(error(j), "w.json: regions[0].name: " + expected + "\"left branch\"");
  j.erase("regions");
  j["resources"][0]["label"] = "E/1";
  EXPECT_EQ(error(j), "w.json: resources[0].label: " + expected + "\"E/1\"");
}
