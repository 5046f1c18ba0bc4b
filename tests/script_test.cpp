// Tests of src/sim/script.* and src/sim/session.* (issue 7): the script parser's strict
// errors, the checks against the scene and the headless clock, the sub-tick BG step, and a
// session that pauses, changes parameters, steps and edits resources.
#include <gtest/gtest.h>

#include <functional>

#include "core/errors.hpp"
#include "sim/script.hpp"
#include "sim/session.hpp"
#include "sim/simulation.hpp"
#include "world/scene.hpp"

using namespace animat;
using namespace animat::sim;

namespace {

world::Scene room() {
  return world::parse_scene(R"({
    "name": "room", "arena": {"width_m": 4, "height_m": 3},
    "walls": [
      {"points": [[0,0],[4,0]], "gray": 60}, {"points": [[4,0],[4,3]], "gray": 90},
      {"points": [[4,3],[0,3]], "gray": 150}, {"points": [[0,3],[0,0]], "gray": 200}],
    "resources": [{"type": "E", "label": "E1", "centre_m": [0.6, 0.6]}, {"type": "Ep", "label": "Ep1", "centre_m": [3.4, 2.4]}],
    "start": {"x_m": 2.0, "y_m": 1.5, "heading_deg": 0},
    "internal": {"E": 0.8, "Ep": 0.7, "fear": 0},
    "saliences": {"preset": "exp1_2"},
    "seed": 3
  })", "room.json");
}

void no_layers_known(const std::string& name, const std::string& where) {
  if (name != "sonar" && name != "map") throw InputError(where, "unknown layer '" + name + "'");
}

std::string parse_error(const std::string& text) {
  try {
    parse_script(text, "s.txt", no_layers_known);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string check_error(const std::string& text, bool headless = true) {
  try {
    check_script(parse_script(text, "s.txt", no_layers_known), room(), 0.05, 50, headless);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool same_state(const Simulation& a, const Simulation& b) {
  const SimState &x = a.state(), &y = b.state();
  if (x.tick != y.tick || x.t_s != y.t_s || x.pose.x_m != y.pose.x_m || x.pose.y_m != y.pose.y_m ||
      x.pose.heading_rad != y.pose.heading_rad || x.internal.energy != y.internal.energy || x.dorsal_act != y.dorsal_act ||
      x.motor.heading_rad != y.motor.heading_rad || x.motor.translate != y.motor.translate)
    return false;
  for (int n = 0; n < bg::kNucleusCount; ++n)
    if (!(x.bg.dorsal.y[n] == y.bg.dorsal.y[n]).all() || !(x.bg.ventral.y[n] == y.bg.ventral.y[n]).all()) return false;
  return true;
}

}  // namespace

TEST(Script, ParsesEveryAction) {
  const Script s = parse_script(R"(# a demo
at 0 speed max
at 12.5 pause      # comment after an action
at 12.5s set W_plan 0.45
at 12.5 set E_P 0.2
at 12.5 step
at 12.5 step 3 bg
at 12.5 step 2 tick
at 13 layer sonar off
at 13 screenshot out.png
at 13 record start a.mp4
at 14 record stop
at 14 move Ep1 1.5 2
at 14 remove E1
at 14 restore E1
at 14 add Ep Ep9 3 1
at 15 plot ventral 35
at 15 resume
at 16 jump 1min
at 2min speed 0.5
at 2min quit
)", "demo.txt", no_layers_known);
  ASSERT_EQ(s.actions.size(), 20u);
  EXPECT_EQ(s.actions[0].kind, ActionKind::Speed);
  EXPECT_TRUE(std::isinf(s.actions[0].value));
  EXPECT_EQ(s.actions[1].line, 3);
  EXPECT_DOUBLE_EQ(s.actions[1].at_s, 12.5);
  EXPECT_EQ(s.actions[2].param, LiveParam::WPlan);
  EXPECT_DOUBLE_EQ(s.actions[2].value, 0.45);
  EXPECT_EQ(s.actions[3].param, LiveParam::Ep);
  EXPECT_EQ(s.actions[4].count, 1);
  EXPECT_EQ(s.actions[4].unit, StepUnit::Tick);
  EXPECT_EQ(s.actions[5].count, 3);
  EXPECT_EQ(s.actions[5].unit, StepUnit::Bg);
  EXPECT_EQ(s.actions[6].count, 2);
  EXPECT_FALSE(s.actions[7].on);
  EXPECT_EQ(s.actions[7].text, "sonar");
  EXPECT_EQ(s.actions[8].text, "out.png");
  EXPECT_EQ(s.actions[9].kind, ActionKind::RecordStart);
  EXPECT_EQ(s.actions[10].kind, ActionKind::RecordStop);
  EXPECT_DOUBLE_EQ(s.actions[11].x_m, 1.5);
  EXPECT_EQ(s.actions[13].kind, ActionKind::Restore);
  EXPECT_EQ(s.actions[14].type, ResourceType::Ep);
  EXPECT_EQ(s.actions[14].text, "Ep9");
  EXPECT_EQ(s.actions[15].channel, 35);
  EXPECT_DOUBLE_EQ(s.actions[17].value, 60);
  EXPECT_DOUBLE_EQ(s.actions[19].at_s, 120);
}

TEST(Script, BadLinesAreOneLineErrorsNamingTheLine) {
  EXPECT_EQ(parse_error("at 1 pause\n\nat 2 jmp\n").substr(0, 32), "s.txt:3: unknown action 'jmp' (e");
  EXPECT_EQ(parse_error("pause\n"), "s.txt:1: expected 'at TIME ACTION ...', got 'pause'");
  EXPECT_NE(parse_error("at soon pause\n").find("s.txt:1: expected a duration"), std::string::npos);
  EXPECT_EQ(parse_error("at 2 pause\nat 1 resume\n"), "s.txt:2: times must not decrease: at 1 comes after a later action");
  EXPECT_EQ(parse_error("at 1 set W_plan\n"), "s.txt:1: expected a number after 'W_plan'");
  EXPECT_EQ(parse_error("at 1 set W_plan x\n"), "s.txt:1: expected a number, got 'x'");
  EXPECT_EQ(parse_error("at 1 set E 1.5\n"), "s.txt:1: E: expected a number in (0, 1], got 1.5");
  EXPECT_EQ(parse_error("at 1 set E 0\n"), "s.txt:1: E: expected a number in (0, 1], got 0");  // death
  EXPECT_EQ(parse_error("at 1 set Fear 1.5\n"), "s.txt:1: Fear: expected a number in [0, 1], got 1.5");  // the scene's range
  EXPECT_EQ(parse_error("at 1 set W_plan 11\n"), "s.txt:1: W_plan: expected a number in [0, 10], got 11");
  EXPECT_EQ(parse_error("at 1 set Fear -1\n"), "s.txt:1: Fear: expected a number in [0, 1], got -1");
  EXPECT_EQ(parse_error("at 1 set gain -1\n"), "s.txt:1: gain: expected a number >= 0, got -1");
  EXPECT_EQ(parse_error("at 1 set W_tax 1\n"), "s.txt:1: unknown parameter 'W_tax' (expected W_plan, W_taxon, Fear, E, Ep or gain)");
  EXPECT_EQ(parse_error("at 1 jmp\n"), "s.txt:1: unknown action 'jmp' (expected pause, resume, quit, step, speed, jump, set, "
                                       "screenshot, record, layer, move, remove, restore, add, plot)");
  EXPECT_EQ(parse_error("at 1 speed 0.01\n"), "s.txt:1: expected a speed in [0.1, 1000] or max, got 0.01");
  EXPECT_EQ(parse_error("at 1 step 0\n"), "s.txt:1: expected a whole step count in [1, 10000000], got 0");
  EXPECT_EQ(parse_error("at 1 step 2 frames\n"), "s.txt:1: expected tick or bg, got 'frames'");
  EXPECT_EQ(parse_error("at 1 pause now\n"), "s.txt:1: unexpected 'now' after the action 'pause'");
  EXPECT_EQ(parse_error("at 1 layer camera off\n"), "s.txt:1: unknown layer 'camera'");
  EXPECT_EQ(parse_error("at 1 layer map dim\n"), "s.txt:1: expected on or off, got 'dim'");
  EXPECT_EQ(parse_error("at 1 plot ventral 36\n"), "s.txt:1: expected a ventral channel in 0..35, got 36");
  EXPECT_EQ(parse_error("at 1 record pause\n"), "s.txt:1: expected 'record start FILE' or 'record stop', got 'pause'");
  EXPECT_EQ(parse_error("at 5 jump 4\n"), "s.txt:1: jump goes forward only: 4 is before the action's time");
  EXPECT_EQ(parse_error("at 1 add Food F1 1 1\n"), "s.txt:1: unknown resource type 'Food' (expected E, Ep or DA)");
  // A new label is a word as a scene's labels are (runs.csv, a script's `move`).
  EXPECT_EQ(parse_error("at 1 add Ep ../x 1 1\n"),
            "s.txt:1: expected a name of 1 to 64 letters, digits, '_', '.' or '-', beginning with a letter, digit or '_' as the new label, got '../x'");
  EXPECT_EQ(parse_error("at 1 add Ep " + std::string(65, 'a') + " 1 1\n").substr(0, 26), "s.txt:1: expected a name o");
  EXPECT_EQ(parse_error("at 1 add Ep _E.p-2 1 1\n"), "");
  EXPECT_EQ(parse_error("at 1 screenshot\n"), "s.txt:1: expected a PNG file name after 'screenshot'");
  EXPECT_EQ(parse_error(""), "");
}

TEST(Script, ChecksLabelsAgainstTheSceneAndAWaitWhilePausedHeadless) {
  EXPECT_EQ(check_error("at 1 move Ep2 1 1\n"), "s.txt:1: no resource labelled 'Ep2' in the scene or added before this line");
  EXPECT_EQ(check_error("at 1 add Ep Ep2 1 1\nat 2 move Ep2 1 1\n"), "");
  EXPECT_EQ(check_error("at 1 add E E1 1 1\n"), "s.txt:1: a resource labelled 'E1' exists already");
  // Outputs are what their names say: a PNG screenshot, a video container.
  EXPECT_EQ(check_error("at 1 screenshot a.jpg\n"), "s.txt:1: 'a.jpg': expected a name ending in .png (a PNG image)");
  EXPECT_NE(check_error("at 1 record start a.webm\n").find("s.txt:1: 'a.webm': expected a name ending in .mp4, .mkv, .mov"),
            std::string::npos);
  EXPECT_EQ(check_error("at 1 screenshot A.PNG\n"), "");
  // Paused at 1 s: an action at 2 s would wait for ever headless, not in the window.
  EXPECT_NE(check_error("at 1 pause\nat 2 screenshot a.png\n").find("s.txt:2: this action waits for t = 2 s while the run is paused"),
            std::string::npos);
  EXPECT_EQ(check_error("at 1 pause\nat 2 screenshot a.png\n", /*headless=*/false), "");
  // Steps and jumps move the paused clock exactly: 20 ticks of 50 ms reach 2 s, 19 do not;
  // the first BG step of a tick moves the world (1.05 s), the next 49 do not.
  EXPECT_EQ(check_error("at 1 pause\nat 1 step 20\nat 2 quit\n"), "");
  EXPECT_NE(check_error("at 1 pause\nat 1 step 19\nat 2 quit\n"), "");
  EXPECT_EQ(check_error("at 1 pause\nat 1 step bg\nat 1.05 quit\n"), "");
  EXPECT_NE(check_error("at 1 pause\nat 1 step 50 bg\nat 1.1 quit\n"), "");
  EXPECT_EQ(check_error("at 1 pause\nat 1 step 51 bg\nat 1.1 quit\n"), "");
  EXPECT_EQ(check_error("at 1 pause\nat 1 jump 5\nat 5 quit\n"), "");
  EXPECT_EQ(check_error("at 1 pause\nat 1 resume\nat 9 quit\n"), "");
}

TEST(Simulation, FiftyBgStepsEqualOneTick) {
  const world::Scene scene = room();
  Simulation a(scene, SimParams{}), b(scene, SimParams{});
  for (int t = 0; t < 30; ++t) {
    a.tick();
    for (int k = 0; k < b.bg_substeps(); ++k) {
      const bool done = b.step_bg();
      EXPECT_EQ(done, k == b.bg_substeps() - 1);
      if (k == 0) {
        EXPECT_EQ(b.state().tick, a.state().tick);  // the world moved with the first BG step
      }
      if (!done) {
        EXPECT_EQ(b.bg_step_in_tick(), k + 1);
      }
    }
    ASSERT_TRUE(same_state(a, b)) << "tick " << t;
  }
  // tick() in the middle of a tick finishes it without moving the world again.
  for (int k = 0; k < 7; ++k) b.step_bg();
  const long tick = b.state().tick;
  b.tick();
  a.tick();
  EXPECT_EQ(b.state().tick, tick);
  EXPECT_EQ(b.bg_step_in_tick(), 0);
  EXPECT_TRUE(same_state(a, b));
  // A BG step inside the tick changes the loops only.
  const double x = b.state().pose.x_m;
  const Eigen::ArrayXd before = b.state().bg.ventral.y[bg::EP];
  b.step_bg();
  b.step_bg();
  EXPECT_NE(b.state().pose.x_m, x);  // the first BG step moved the world
  const double x2 = b.state().pose.x_m;
  b.step_bg();
  EXPECT_EQ(b.state().pose.x_m, x2);
  EXPECT_FALSE((b.state().bg.ventral.y[bg::EP] == before).all());
}

TEST(Session, ScriptPausesSetsStepsAndEditsResources) {
  const world::Scene scene = room();
  Simulation sim(scene, SimParams{});
  std::vector<std::string> shots;
  std::vector<std::pair<std::string, bool>> layers;
  long ticks_seen = 0;
  SessionHooks h;
  h.on_tick = [&] { ++ticks_seen; };
  h.screenshot = [&](const std::string& p) { shots.push_back(p + "@" + std::to_string(sim.state().tick)); };
  h.layer = [&](const std::string& n, bool on) { layers.push_back({n, on}); };
  Script script = parse_script(R"(at 0.5 pause
at 0.5 set W_plan 0.45
at 0.5 set W_taxon 0.3
at 0.5 set Fear 0.25
at 0.5 set E 0.4
at 0.5 set Ep 0.3
at 0.5 set gain 0.5
at 0.5 step
at 0.5 step 2 bg
at 0.5 screenshot a.png
at 0.5 layer map off
at 0.5 move Ep1 1 2
at 0.5 remove E1
at 0.5 add Ep Ep2 3 1
at 0.5 resume
at 0.62 quit
)", "s.txt", no_layers_known);
  check_script(script, scene, 0.05, 50, true);
  Session ses(sim, script, h);
  int loops = 0;
  while (!ses.ended() && ++loops < 1000) {
    ses.fire_due();
    if (ses.running()) ses.advance();
  }
  EXPECT_EQ(ses.cause(), EndCause::Quit);
  EXPECT_EQ(sim.salience_weights().ventral.plan, 0.45);
  EXPECT_EQ(sim.salience_weights().ventral.taxon_ep, 0.3);
  EXPECT_EQ(sim.state().internal.fear, 0.25);
  EXPECT_EQ(sim.navigation().params().hebb_forget_rate_per_s, 0.5);
  // Paused at tick 10 (0.5 s); one tick (11), then two BG steps start tick 12.
  ASSERT_EQ(shots.size(), 1u);
  EXPECT_EQ(shots[0], "a.png@12");
  ASSERT_EQ(layers.size(), 1u);
  EXPECT_EQ(layers[0], std::make_pair(std::string("map"), false));
  // Resumed: tick 12 is finished, then 13 (0.65 s >= 0.62 s): quit there.
  EXPECT_EQ(sim.state().tick, 13);
  EXPECT_EQ(ticks_seen, 13);
  const auto& res = sim.world().resources();
  ASSERT_EQ(res.size(), 3u);
  EXPECT_EQ(res[1].spec.centre.x, 1);
  EXPECT_EQ(res[0].state, world::ResourceState::Absent);
  EXPECT_EQ(res[2].spec.label, "Ep2");
  EXPECT_EQ(res[2].state, world::ResourceState::Present);
  // E was set to 0.4 at 0.5 s and falls from there (no reload in 0.15 s).
  EXPECT_LT(sim.state().internal.energy, 0.4);
  EXPECT_GT(sim.state().internal.energy, 0.39);
}

TEST(Session, AScriptedSessionReplaysTheSameStates) {
  // The window and the headless run drive the same Session: two replays are identical, and a
  // replay differs from the unscripted run once W_plan changed.
  const world::Scene scene = room();
  const std::string text = "at 0.3 set W_plan 0\nat 0.3 set W_taxon 0\nat 2 quit\n";
  auto replay = [&](const std::string& t, Simulation& sim) {
    Session ses(sim, parse_script(t, "s.txt", no_layers_known), {});
    while (!ses.ended()) {
      ses.fire_due();
      ses.advance();
    }
  };
  Simulation a(scene, SimParams{}), b(scene, SimParams{}), c(scene, SimParams{});
  replay(text, a);
  replay(text, b);
  replay("at 2 quit\n", c);
  EXPECT_TRUE(same_state(a, b));
  EXPECT_FALSE(same_state(a, c));
  EXPECT_EQ(a.state().tick, 40);
}

TEST(World, AddResourceIsSeenAndStrict) {
  world::World w(room());
  world::ResourceSpec r;
  r.type = ResourceType::E;
  r.label = "E2";
  r.centre = {2.3, 1.5};  // 0.3 m ahead of the start: usable at once
  const auto before = w.visual_version();
  const int i = w.add_resource(r);
  EXPECT_EQ(i, 2);
  EXPECT_EQ(w.resource_index("E2"), 2);
  EXPECT_NE(w.visual_version(), before);
  EXPECT_EQ(w.usable_resource(ResourceType::E), 2);
  EXPECT_THROW(w.add_resource(r), std::invalid_argument);  // same label
  r.label = "E3";
  r.size_m = 0;
  EXPECT_THROW(w.add_resource(r), std::invalid_argument);
  w.move_resource(2, {0.5, 2.5});
  EXPECT_EQ(w.usable_resource(ResourceType::E), -1);
}

TEST(Script, FormattedActionsParseBackToThemselves) {
  const Script s = parse_script(R"(at 0 speed max
at 0.05 speed 0.3
at 1 pause
at 1 step 3 bg
at 1 step 2 tick
at 1 jump 61.25
at 1 set W_taxon 0.123456789
at 1 set Ep 0.5
at 1 screenshot a.png
at 1 record start b.mp4
at 1 record stop
at 1 layer map on
at 1 move Ep1 1.0000001 2
at 1 remove E1
at 1 restore E1
at 1 add DA D7 3 1
at 1 plot dorsal 1
at 1 resume
at 2 quit
)", "s.txt", no_layers_known);
  std::string text;
  for (const auto& a : s.actions) text += format_action(a, a.at_s) + "\n";
  const Script back = parse_script(text, "log.txt", no_layers_known);
  ASSERT_EQ(back.actions.size(), s.actions.size());
  for (std::size_t i = 0; i < s.actions.size(); ++i) {
    const ScriptAction &a = s.actions[i], &b = back.actions[i];
    EXPECT_EQ(format_action(b, b.at_s), format_action(a, a.at_s));
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.at_s, b.at_s);
    EXPECT_EQ(a.value, b.value) << i;
    EXPECT_EQ(a.x_m, b.x_m);
    EXPECT_EQ(a.text, b.text);
  }
}
