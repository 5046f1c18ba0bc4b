// Tests of the navigation traps (issue "The paper's five results, robust on any seed"): the
// trap meters of src/sim/traps.hpp, and that no map link crosses a wall in maps built in every
// shipped scene. Links are checked against ground truth: the true positions at which their two
// nodes were created (the navigation never sees them). ANIMAT_TRAP_SEEDS (default 1) sets how
// many mapping seeds per scene the crossing test runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>

#include "sim/experiment.hpp"
#include "sim/runner.hpp"
#include "sim/simulation.hpp"
#include "sim/traps.hpp"
#include "test_util.hpp"
#include "world/geometry.hpp"
#include "world/scene.hpp"

using namespace animat;
using namespace animat::sim;

namespace {

world::Scene shipped(const std::string& file) {
  return world::load_scene(std::string(ANIMAT_SOURCE_DIR) + "/scenes/" + file);
}

// Runs a simulation to duration_s and returns how many of its map's links cross a wall, with
// their count.
std::pair<int, int> crossing_links(Simulation& sim, const world::Scene& scene, double duration_s) {
  std::map<int, world::Vec2> born;  // node index -> true position at creation
  while (sim.state().t_s < duration_s) {
    sim.tick();
    for (const SimEvent& e : sim.state().events)
      if (e.kind == EventKind::NodeCreated) born[std::stoi(e.detail)] = {sim.state().pose.x_m, sim.state().pose.y_m};
  }
  int crossings = 0;
  const auto& links = sim.navigation().map().links();
  for (const auto& l : links) {
    const world::Vec2 a = born.at(l.a), b = born.at(l.b);
    for (const world::Wall& w : scene.walls)
      if (world::segments_intersect(a, b, w.a, w.b)) {
        ++crossings;
        break;
      }
  }
  return {crossings, static_cast<int>(links.size())};
}

// ...a mapping run of the scene.
std::pair<int, int> crossing_links(const world::Scene& scene, std::uint64_t seed, double duration_s) {
  const auto owned = mapping_simulation(scene, seed);
  return crossing_links(*owned, scene, duration_s);
}

}  // namespace

TEST(TrapMeter, CountsTimeWithinHalfAMetreAfterAMinuteAndTheReflex) {
  const world::Scene scene = shipped("exp1.json");
  Simulation sim(scene, SimParams{});
  SimState s = sim.state();
  TrapMeter m;
  const double dt = 0.05;
  s.pose.x_m = 1.0, s.pose.y_m = 1.0, s.dorsal_act = -1;
  for (int k = 0; k <= 2000; ++k) {  // 100 s standing (small jitter inside the disc)
    s.t_s = k * dt;
    s.pose.x_m = 1.0 + 0.1 * (k % 2);
    s.reflex = k < 200;              // the first 10 s under the reflex
    m.observe(s, dt);
  }
  EXPECT_NEAR(m.stuck_s(), 100.0, 1e-6);  // the whole stay, once it lasted 60 s
  EXPECT_NEAR(m.reflex_s(), 10.0, 1e-6);
  double left = 0.0;
  for (int k = 2001; k <= 3000; ++k) {  // walks away at 0.4 m/s for 50 s
    s.t_s = k * dt;
    s.pose.x_m += 0.02;
    m.observe(s, dt);
    if (k == 2030) left = m.stuck_s();  // out of the disc after 25 ticks (0.5 m)
  }
  EXPECT_NEAR(left, 101.25, 0.06);     // the last 1.25 s inside the disc still count
  EXPECT_EQ(m.stuck_s(), left);        // walking is never stuck
  // Reloading restarts the clock: 50 s standing, 5 s reloading, 50 s standing is never stuck.
  TrapMeter r;
  for (int k = 0; k <= 2100; ++k) {
    s.t_s = 200 + k * dt;
    const bool reload = k >= 1000 && k < 1100;
    s.dorsal_act = reload ? control::kReloadE : -1;
    s.perception.usable[static_cast<int>(ResourceType::E)] = reload;
    r.observe(s, dt);
  }
  EXPECT_EQ(r.stuck_s(), 0.0);
}

TEST(TrapMeter, InRunSummaryAndRunsCsv) {
  Simulation sim(shipped("exp1.json"), SimParams{});
  StopRule rule;
  rule.max_duration_s = 120;
  const RunSummary s = run_to_end(sim, rule, nullptr, nullptr);
  const std::string js = summary_json(s);
  EXPECT_NE(js.find("\"stuck_s\""), std::string::npos);
  EXPECT_NE(js.find("\"reflex_s\""), std::string::npos);
  EXPECT_NE(js.find("\"blocked_links\""), std::string::npos);
  EXPECT_GE(s.stuck_s, 0.0);
  EXPECT_LE(s.stuck_s, s.survival_s);
  EXPECT_LE(s.reflex_s, s.survival_s);
}

TEST(MapLinks, NoLinkCrossesAWallInAnyShippedScene) {
  const char* env = std::getenv("ANIMAT_TRAP_SEEDS");
  const int seeds = env ? std::max(1, std::atoi(env)) : 1;
  int total = 0;
  for (const char* f : {"exp1.json", "exp2_new.json", "exp3_danger.json", "exp3_tmaze_1.json", "exp3_tmaze_2.json"}) {
    const world::Scene scene = shipped(f);
    for (int k = 0; k < seeds; ++k) {
      const auto [crossing, links] = crossing_links(scene, derive_seed(scene.seed + static_cast<std::uint64_t>(k), "trap-test"), 300.0);
      EXPECT_EQ(crossing, 0) << f << " seed index " << k << ": " << crossing << " of " << links << " links cross a wall";
      EXPECT_GT(links, 20) << f << ": the map hardly grew";
      total += links;
    }
  }
  RecordProperty("links_checked", total);
}

// An exp 1 animat (condition A, run seed 15378213387034612978, session 15) died at 2272 s after
// 900 s of pushing at the upper cross wall from the top room, 66 % of the time under the reflex:
// its route ran along link 26-82 through that wall. Node 82 was made at 655.75 s in the top room,
// 0.43 m above the wall; no checked link joined it, and link_isolated_to_anchor linked it to its
// anchor, 26, in the corridor below (the animat had gone round). The fallback now takes only a
// node either sonar sees free along the link (link_isolated_seen_free).
TEST(MapLinks, TheExp1FallbackAcrossTheUpperCrossWallIsGone) {
  const world::Scene scene = shipped("exp1.json");
  auto crossings = [&](const nav::NavParams& nav) {
    SimParams p;
    p.run.seed = 15378213387034612978ull;
    p.model.nav = nav;
    Simulation sim(scene, p);
    return crossing_links(sim, scene, 700.0).first;
  };
  // Traced before frontier_sonar_axes (session 17), which takes this run elsewhere.
  nav::NavParams traced = ModelParams{}.nav;
  traced.frontier_sonar_axes = false;
  nav::NavParams before = traced;
  before.link_isolated_seen_free = false;
  EXPECT_GE(crossings(before), 1);  // the trap, reproduced
  EXPECT_EQ(crossings(traced), 0);
  EXPECT_EQ(crossings(ModelParams{}.nav), 0);
}

namespace {

// The share of a map's nodes that a route joins to node 0 (the start) after a mapping run of the
// scene at its own mapping seed (as the experiments build their maps).
double share_joined_to_start(const world::Scene& sc, const nav::NavParams& nav, double duration_s) {
  const auto owned = mapping_simulation(sc, mapping_seed(sc), nav);
  Simulation& sim = *owned;
  while (sim.state().t_s < duration_s) sim.tick();
  const nav::TopoMap& m = sim.navigation().map();
  std::vector<std::vector<int>> adj(static_cast<std::size_t>(m.size()));
  for (const auto& l : m.links()) adj[static_cast<std::size_t>(l.a)].push_back(l.b), adj[static_cast<std::size_t>(l.b)].push_back(l.a);
  std::vector<char> seen(adj.size(), 0);
  std::vector<int> todo{0};
  seen[0] = 1;
  int joined = 1;
  while (!todo.empty()) {
    const int u = todo.back();
    todo.pop_back();
    for (int v : adj[static_cast<std::size_t>(u)])
      if (!seen[static_cast<std::size_t>(v)]) seen[static_cast<std::size_t>(v)] = 1, ++joined, todo.push_back(v);
  }
  return static_cast<double>(joined) / m.size();
}

}  // namespace

// The tests' maps fell apart: a new node whose link to its anchor and dense links all failed the
// sonar test (a doorway or a wall corner between the beams) was joined to nothing, and of 224
// maps of the test experiments (scene seeds 101-132) 123 had every goal node on a route from
// the start. A node no test joins keeps the way the animat came (link_isolated_to_anchor).
TEST(MapLinks, EveryNodeIsOnARouteFromTheStart) {
  nav::NavParams before = ModelParams{}.nav;
  before.link_isolated_to_anchor = false;
  int apart_before = 0;
  for (const char* f : {"exp2_exhausted.json", "exp2_new.json", "exp3_danger.json", "exp3_nodanger.json", "exp3_tmaze_1.5.json"}) {
    const world::Scene scene = shipped(f);
    EXPECT_EQ(share_joined_to_start(scene, ModelParams{}.nav, 600.0), 1.0) << f;
    apart_before += share_joined_to_start(scene, before, 600.0) < 1.0;
  }
  EXPECT_GT(apart_before, 0);  // the maps in pieces, reproduced
}

namespace {

// The largest distance between the navigation's estimate and the truth over a mapping run of
// the scene at its own mapping seed (as the experiments build their maps).
double worst_estimate_error(const world::Scene& sc, const nav::NavParams& nav, double duration_s) {
  const auto owned = mapping_simulation(sc, mapping_seed(sc), nav);
  Simulation& sim = *owned;
  double worst = 0.0;
  while (sim.state().t_s < duration_s) {
    sim.tick();
    const auto& s = sim.state();
    const double ex = sc.start.x_m + s.nav.x_m - s.pose.x_m, ey = sc.start.y_m + s.nav.y_m - s.pose.y_m;
    worst = std::max(worst, std::hypot(ex, ey));
  }
  return worst;
}

}  // namespace

// The T-maze's two dead ends look alike: at the scene's own mapping seed, a global search after a
// sustained mismatch (standing on the right branch's E) re-localised the animat onto the left
// end, 5.7 m away, at t = 460 s, and the map it then built was a mirror image (E associated on
// the left). Searching only near the estimate (lost_radius_m, the simulation's 1.5 m) keeps it.
TEST(MapLocalisation, TMazeMappingIsNotMirroredByAGlobalRelocalisation) {
  const world::Scene scene = shipped("exp3_tmaze_1.5.json");
  ASSERT_EQ(scene.seed, 1u);  // the case traced
  nav::NavParams before = ModelParams{}.nav;  // the model when the trap was traced
  before.lost_radius_m = 0.0, before.plan_goal_centre = false, before.hebb_forget_rate_per_s = 0.02;
  before.expl_keep_reach_margin_m = 0.0, before.frontier_sonar_min = false, before.expl_keep_free_memory_s = 0.0;
  before.link_isolated_to_anchor = false, before.expl_visited_m = 0.0, before.plan_skip_passed = false;
  before.plan_danger_sigma_rad = 0.0, before.random_walk_blocked_mapped_m = 0.6;
  world::Scene then = scene;  // ...and its senses: Prox from the closest hit among 8 rays per
  then.sensors.prox_rays_per_sector = 8;  // sector, the longest run over 7, and sonars without
  then.sensors.prox_full_sectors = 7;     // the axis error (the scenes' default since session 15)
  then.noise.sonar_direction_rad = 0.0;
  EXPECT_GT(worst_estimate_error(then, before, 500.0), 5.0);  // the trap, reproduced
  nav::NavParams radius_only = before;
  radius_only.lost_radius_m = ModelParams{}.nav.lost_radius_m;
  EXPECT_LT(worst_estimate_error(then, radius_only, 500.0), 1.0);
  EXPECT_LT(worst_estimate_error(scene, ModelParams{}.nav, 900.0), 1.0);  // the model now, the whole mapping run
}

namespace {

// The true distance an exp1 condition-A run travels between from_s and to_s, with the sonars of
// session 11, when the trap below was traced (no axis error: the scenes' default has it since
// session 15, and the same seed then makes another run).
double distance_travelled(std::uint64_t seed, const nav::NavParams& nav, double from_s, double to_s) {
  SimParams p;
  p.run.seed = seed;
  p.model.nav = nav;
  world::Scene scene = shipped("exp1.json");
  scene.noise.sonar_direction_rad = 0.0;
  Simulation sim(scene, p);
  double d = 0.0, x = 0.0, y = 0.0;
  while (sim.state().t_s < to_s) {
    sim.tick();
    const auto& s = sim.state();
    if (s.t_s > from_s) d += std::hypot(s.pose.x_m - x, s.pose.y_m - y);
    x = s.pose.x_m, y = s.pose.y_m;
  }
  return d;
}

}  // namespace

// An exp1 animat (condition A, run seed 10233933144313515736, traced in session 11) stood from
// about 1100 s until it died at 1980 s (under 0.5 m travelled in 1200-1300 s): a beam grazing a
// wall end read 1.2 or 1.8 m as the body turned by 0.5 deg, the kept Expl focus (160 deg) and a
// frontier behind the animat (320 deg) took turns tick by tick, and the ventral loop selected
// nothing. With the kept direction's free range remembered on the spot
// (expl_keep_free_memory_s) it moves on.
TEST(ExplTraps, TheExp1StandOnTheSpotIsGone) {
  constexpr std::uint64_t kSeed = 10233933144313515736ull;
  // Traced before frontier_sonar_axes (session 17), which takes this run elsewhere.
  nav::NavParams traced = ModelParams{}.nav;
  traced.frontier_sonar_axes = false;
  nav::NavParams before = traced;
  before.expl_keep_free_memory_s = 0.0;
  EXPECT_LT(distance_travelled(kSeed, before, 1200.0, 1300.0), 0.5);  // the trap, reproduced
  EXPECT_GT(distance_travelled(kSeed, traced, 1200.0, 1300.0), 10.0);
  EXPECT_GT(distance_travelled(kSeed, ModelParams{}.nav, 1200.0, 1300.0), 10.0);
}

namespace {

// The least true x the animat reached in a mapping run of exp 3.1's scene at scene seed
// `scene_seed` (as `animat reproduce --scene-seeds` builds its map).
double least_x_while_mapping(int scene_seed, const nav::NavParams& nav, double duration_s) {
  world::Scene scene = shipped("exp3_danger.json");
  scene.seed = static_cast<std::uint64_t>(scene_seed);
  const auto owned = mapping_simulation(scene, mapping_seed(scene), nav);
  double least = owned->state().pose.x_m;
  while (owned->state().t_s < duration_s) {
    owned->tick();
    least = std::min(least, owned->state().pose.x_m);
  }
  return least;
}

}  // namespace

// Exp 3.1's mapping run at scene seed 224 never entered the danger corridor (x < 4) and stood
// in the E_P2 room from 400 s to its end at 1200 s, random-walking: no node was a frontier. From
// the start room the corridor's 1.2 m mouth was seen down one beam, its neighbours 45 deg
// either side on the walls, and the frontier test read the lesser of the two beams either side
// of each direction. With each stored beam also read along its own axis
// (frontier_sonar_axes) the run maps the E_P1 room (x < 2).
TEST(ExplTraps, ACorridorSeenDownOneBeamIsAFrontier) {
  nav::NavParams before = ModelParams{}.nav;
  before.frontier_sonar_axes = false, before.random_walk_blocked_mapped_m = 0.6;
  EXPECT_GT(least_x_while_mapping(224, before, 1200.0), 4.0);  // the trap, reproduced
  EXPECT_LT(least_x_while_mapping(224, ModelParams{}.nav, 1200.0), 2.0);
}

namespace {

struct RunEnd {
  bool dead = false;
  double t_s = 0.0;
  int blocked_links = 0;
};

// An exp1 condition-A run of `seed` until `until_s` or its death.
RunEnd exp1_run(std::uint64_t seed, const nav::NavParams& nav, double until_s) {
  SimParams p;
  p.run.seed = seed;
  p.model.nav = nav;
  Simulation sim(shipped("exp1.json"), p);
  while (!sim.state().dead && sim.state().t_s < until_s) sim.tick();
  return {sim.state().dead, sim.state().t_s, sim.state().nav.blocked_links};
}

}  // namespace

// The random walk's redraw distance is the condition's: random_walk_blocked_m without a map
// (condition B: the walk is all of its exploration, and a longer one halved its survival),
// random_walk_blocked_mapped_m with one (src/sim/README.md, "The random walk's redraw distance").
TEST(RouteTraps, EachConditionWalksWithItsOwnRedrawDistance) {
  auto poses = [](Simulation& sim, double until_s) {
    std::vector<double> xy;
    while (sim.state().t_s < until_s) {
      sim.tick();
      xy.push_back(sim.state().pose.x_m), xy.push_back(sim.state().pose.y_m);
    }
    return xy;
  };
  auto no_map = [&](double blocked_m, double blocked_mapped_m) {  // exp1's condition B
    SimParams p;
    p.run.seed = 4, p.run.condition = Condition::B;
    p.model.nav.random_walk_blocked_m = blocked_m, p.model.nav.random_walk_blocked_mapped_m = blocked_mapped_m;
    Simulation sim(shipped("exp1.json"), p);
    return poses(sim, 600.0);
  };
  auto mapping = [&](double blocked_m, double blocked_mapped_m) {  // the T-maze's mapping run
    const world::Scene scene = shipped("exp3_tmaze_1.5.json");
    nav::NavParams nav = ModelParams{}.nav;
    nav.random_walk_blocked_m = blocked_m, nav.random_walk_blocked_mapped_m = blocked_mapped_m;
    const auto owned = mapping_simulation(scene, mapping_seed(scene), nav);
    return poses(*owned, 900.0);
  };
  EXPECT_EQ(no_map(0.6, 0.6), no_map(0.6, 1.2));
  EXPECT_NE(no_map(0.6, 0.6), no_map(1.2, 0.6));
  EXPECT_EQ(mapping(0.6, 0.6), mapping(1.2, 0.6));
  EXPECT_NE(mapping(0.6, 0.6), mapping(0.6, 1.2));
}

// An exp1 animat (condition A, run seed 2442760612981035980, traced in session 18) walked along
// the lower cross wall's north side from about 1,300 s until it died at 2,683 s, E at (1, 1)
// beyond the wall and E_P at 0.93. Nodes made in the bottom room at 500-570 s with the estimate
// 0.6 m north of the truth lay north of the wall in the map, and the nearest of them, the route's
// start, was linked to goal nodes of E: its first link ran through the wall, and its far end
// was aimed at (the first path node needs no sonar test). With a route into a wall losing its
// first link (route_block_after_s) the run lives on.
TEST(RouteTraps, TheExp1WalkAlongTheLowerCrossWallIsGone) {
  constexpr std::uint64_t kSeed = 2442760612981035980ull;
  nav::NavParams before = ModelParams{}.nav;
  before.route_block_after_s = 0.0;
  const RunEnd trapped = exp1_run(kSeed, before, 2700.0);
  EXPECT_TRUE(trapped.dead);  // the trap, reproduced
  EXPECT_GT(trapped.t_s, 2600.0);
  const RunEnd now = exp1_run(kSeed, ModelParams{}.nav, 2700.0);
  EXPECT_FALSE(now.dead);
  EXPECT_GE(now.blocked_links, 1);
}
