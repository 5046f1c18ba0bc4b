// Tests of src/nav (issue 4). Synthetic-world tests (tests/nav_synth.hpp: walls, resources,
// noisy odometry/compass/sonars producing animat::Perception) cover the library on its own;
// the nav never sees the synthetic ground truth, only the Perception.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <functional>
#include <numeric>
#include <random>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "nav/internal.hpp"
#include "nav/navigation.hpp"
#include "nav_synth.hpp"
#include "test_util.hpp"

using namespace animat;
using namespace animat::nav;
using animat::synth::kPi;

namespace {

double angdiff(double a, double b) { return std::abs(std::remainder(a - b, 2 * kPi)); }

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Exploration driver: follow the readout of a navigation vector, with an avoidance reflex that
// overrides it near walls (ground-truth clearance, like the world's sonar reflex).
struct Driver {
  double cmd = 0.0, reflex_until = -1.0;
  std::mt19937_64 rng{7};
  double choose(synth::World& w, double wanted, bool blocked = false) {
    if (!std::isnan(wanted) && w.t >= reflex_until) cmd = wanted;
    if (blocked) cmd += std::uniform_real_distribution<double>(-kPi, kPi)(rng);
    if (w.clearance(cmd) < 0.3 || blocked) {
      double best = -1, best_dir = cmd;
      for (int k = 0; k < 36; ++k) {
        const double dir = k * kPi / 18;
        const double c = w.clearance(dir) - 0.3 * angdiff(dir, cmd) + std::uniform_real_distribution<double>(0, 0.3)(rng);
        if (c > best) best = c, best_dir = dir;
      }
      cmd = best_dir;
      reflex_until = w.t + 1.5;
    }
    return cmd;
  }
};

struct Trace {
  std::vector<double> err_node, err_est, err_odo;  // localisation errors (m), sampled every second
  std::vector<std::pair<double, double>> node_places;  // true position where each node was made
  std::vector<int> node_count;                         // per second
  std::vector<double> d;                               // per second
};

// Runs `seconds` of exploration (Expl readout, plus BKA weighted by D as the saliences do).
// (x0, y0): the true start position, origin of the map frame.
Trace explore(synth::World& w, Navigation& nav, Driver& drv, double seconds, double x0, double y0, double dt = 0.1) {
  Trace tr;
  double moved = 0.0;
  const int steps = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < steps; ++i) {
    const NavOutput& o = nav.update(w.sense(moved));
    if (o.created) tr.node_places.push_back({w.x, w.y});
    if (i % static_cast<int>(std::lround(1.0 / dt)) == 0) {
      tr.err_node.push_back(std::hypot(o.node_x_m + x0 - w.x, o.node_y_m + y0 - w.y));
      tr.err_est.push_back(std::hypot(o.x_m + x0 - w.x, o.y_m + y0 - w.y));
      tr.err_odo.push_back(std::hypot(o.odo_x_m + x0 - w.x, o.odo_y_m + y0 - w.y));
      tr.node_count.push_back(o.node_count);
      tr.d.push_back(o.d);
    }
    Vec36 drive{};
    for (int k = 0; k < 36; ++k) drive[static_cast<std::size_t>(k)] = o.expl[static_cast<std::size_t>(k)] * 0.3 + 0.4 * o.d * o.bka[static_cast<std::size_t>(k)];
    moved = w.step(drv.choose(w, synth::readout(drive), moved == 0.0 && i > 0), dt);
  }
  return tr;
}

// Reachable free points of the arena on a grid (flood fill from the start).
std::vector<std::pair<double, double>> reachable_points(const synth::World& w, double step, double clearance) {
  const int nx = static_cast<int>(7.0 / step) + 1, ny = static_cast<int>(9.0 / step) + 1;
  std::vector<char> seen(static_cast<std::size_t>(nx * ny), 0);
  std::vector<std::pair<double, double>> out;
  std::deque<std::pair<int, int>> q;
  const int sx = static_cast<int>(std::lround(w.x / step)), sy = static_cast<int>(std::lround(w.y / step));
  q.push_back({sx, sy});
  seen[static_cast<std::size_t>(sy * nx + sx)] = 1;
  while (!q.empty()) {
    auto [cx, cy] = q.front();
    q.pop_front();
    out.push_back({cx * step, cy * step});
    const int d[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (auto& e : d) {
      const int ax = cx + e[0], ay = cy + e[1];
      if (ax < 0 || ay < 0 || ax >= nx || ay >= ny || seen[static_cast<std::size_t>(ay * nx + ax)]) continue;
      if (!w.free_at(ax * step, ay * step, clearance)) continue;
      // the segment between grid points must not cross a wall
      if (!w.free_at((cx + ax) * step / 2, (cy + ay) * step / 2, clearance)) continue;
      seen[static_cast<std::size_t>(ay * nx + ax)] = 1;
      q.push_back({ax, ay});
    }
  }
  return out;
}

Perception still_perception(synth::World& w) { return w.sense(0.0); }

// One node of a saved map (the map file's format): gray 100 all round, every sonar reading
// sonar_m, associated with E at weight assoc_e.
nlohmann::json map_node(double x_m, double y_m, double sonar_m, double assoc_e) {
  return nlohmann::json{{"assoc", {assoc_e, 0.0, 0.0}}, {"frontier", false}, {"gray", std::vector<int>(36, 100)},
                        {"sonar_heading_rad", 0.0}, {"sonar_m", std::vector<double>(8, sonar_m)}, {"x_m", x_m}, {"y_m", y_m}};
}

// A saved map of the given nodes and links (JSON arrays: a one-element braced list would be the
// element itself) in a scratch folder; returns its path.
std::string saved_map(const char* folder, const nlohmann::json& nodes, const nlohmann::json& links = nlohmann::json::array()) {
  const nlohmann::json m{{"format", "animat-navmap"}, {"version", 1}, {"nodes", nodes}, {"links", links}};
  const std::string path = (test::scratch_dir(folder) / "map.json").string();
  test::write_file(path, m.dump());
  return path;
}

// A still perception: gray 100 all round, every sonar reading sonar_m.
Perception gray_perception(double sonar_m) {
  Perception in;
  in.camera_gray.fill(100);
  in.sonar_m.fill(sonar_m);
  return in;
}

// Scripted motion along ground-truth shortest paths, one navigation update per 0.1 s read.
struct Scripted {
  synth::World& w;
  Navigation& nav;
  synth::GridPaths paths;
  double moved = 0.0;
  std::vector<std::pair<double, double>> node_places;  // true place of each node
  Scripted(synth::World& world, Navigation& n) : w(world), nav(n), paths(world, 7.0, 9.0, 0.3) {}
  const NavOutput& tick(double heading, bool move = true) {
    const NavOutput& o = nav.update(w.sense(moved));
    if (o.created) node_places.push_back({w.x, w.y});
    if (move) {
      moved = w.step(heading, 0.1);
    } else {
      w.t += 0.1;
      moved = 0.0;
    }
    return o;
  }
  // Drives to (gx, gy); calls f(output) after every update.
  template <class F>
  void go_to(double gx, double gy, F&& f, double timeout_s = 300) {
    const auto field = paths.field(gx, gy);
    const double t_end = w.t + timeout_s;
    double escape_until = -1, escape_dir = 0;
    while (std::hypot(w.x - gx, w.y - gy) > 0.2 && w.t < t_end) {
      double dir = paths.direction(field, w.x, w.y, 0.5);
      if (std::isnan(dir)) dir = std::atan2(gy - w.y, gx - w.x);
      if (w.t < escape_until) dir = escape_dir;
      f(tick(dir));
      if (moved == 0.0) {  // blocked against a corner: back off toward the most open direction
        double best = -1;
        for (int k = 0; k < 36; ++k)
          if (const double c = w.clearance(k * kPi / 18); c > best) best = c, escape_dir = k * kPi / 18;
        escape_until = w.t + 1.0;
      }
    }
  }
  void go_to(double gx, double gy) { go_to(gx, gy, [](const NavOutput&) {}); }
  template <class F>
  void stay(double seconds, F&& f) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / 0.1)); ++i) f(tick(w.heading, false));
  }
};

}  // namespace

// ---- Matching --------------------------------------------------------------------------------

TEST(NavMatch, SamePlaceMatchesWhateverTheHeading) {
  auto w = synth::arena(1);
  w.noise = false;
  w.x = 2.0, w.y = 2.0, w.heading = 0.3;
  const Perception a = still_perception(w);
  TopoMap m;
  Node n;
  n.gray = a.camera_gray, n.sonar_m = a.sonar_m, n.sonar_heading_rad = a.compass_heading_rad;
  m.add_node(n);
  NavParams p;
  EXPECT_NEAR(m.match(p, 0, a.camera_gray, a.sonar_m, a.compass_heading_rad).q, 0.0, 1e-12);
  w.heading = 0.3 + kPi / 2;  // sonars rotate by two positions: still the same place
  const Perception b = still_perception(w);
  EXPECT_LT(m.match(p, 0, b.camera_gray, b.sonar_m, b.compass_heading_rad).q, 0.05);
  w.heading = 0.3 + 0.4;  // between sonar directions: interpolation keeps it a match
  const Perception c = still_perception(w);
  EXPECT_LT(m.match(p, 0, c.camera_gray, c.sonar_m, c.compass_heading_rad).q, p.match_q_max);
  w.x = 3.2, w.y = 1.2;  // 1.4 m away: no match
  const Perception d = still_perception(w);
  EXPECT_GT(m.match(p, 0, d.camera_gray, d.sonar_m, d.compass_heading_rad).q, p.match_q_max);
}

// any_within and nearest_distance read a grid of every node (map.hpp) that is rebuilt at each
// add_node, while for_each_within's grid lags behind by the nodes added since; all three must
// agree with a scan of every node, at query points inside, on the edges of and outside the
// nodes' bounding box (past its last column and row too), after every node added and after a
// rebuild. nearest_d2 gives nearest_distance's square and the nearest node's position.
// pull_string's mapped-space test answers a point of the line from (x, y) to a path node T, at r
// along it, without any_within when len - r <= corridor - kCorridorMarginM: T itself is then
// within the corridor of the rounded point, whose distance from T is len - r within 1e-10 m.
// Lines ending at that bound (within 1e-9 m of it), at coordinates up to the 1e4 m the shortcut
// allows, corridors of 0.05-2 m.
TEST(NavMap, LinePointsNearTheirTargetAreInItsCorridor) {
  using detail::kCorridorMarginM, detail::kMappedStepM;
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int tested = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const double scale = trial % 2 ? 10.0 : 9.9e3;
    const double x = (2 * unit(rng) - 1) * scale, y = (2 * unit(rng) - 1) * scale;
    const double c = 0.05 + 1.95 * unit(rng), a = 2 * kPi * unit(rng);
    const int steps = 1 + static_cast<int>(40 * unit(rng));  // the point tested is r = steps * kMappedStepM
    double r = 0.0;
    for (int k = 0; k < steps; ++k) r += kMappedStepM;  // as the test's loop accumulates it
    const double want = r + c - kCorridorMarginM - 1e-9 * unit(rng);
    TopoMap m;
    Node t;
    t.x_m = x + want * std::cos(a), t.y_m = y + want * std::sin(a);
    m.add_node(t);
    const double lx = t.x_m - x, ly = t.y_m - y, len = std::hypot(lx, ly);
    if (!(r < len && len - r <= c - kCorridorMarginM)) continue;  // the rounding moved it past the bound
    ++tested;
    const double px = x + lx * r / len, py = y + ly * r / len;
    ASSERT_LE(std::hypot(t.x_m - px, t.y_m - py), len - r + 1e-10) << "trial " << trial;  // the rounding
    ASSERT_TRUE(m.any_within(px, py, c)) << "trial " << trial;
  }
  EXPECT_GT(tested, 3000);
}

TEST(NavMap, GridQueriesAgreeWithAScanOfEveryNode) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pos(-1.0, 6.0), query(-3.0, 8.0), radius(0.05, 2.0);
  TopoMap m;
  auto check = [&](int queries) {
    for (int q = 0; q < queries; ++q) {
      const double x = query(rng), y = query(rng), r = radius(rng);
      bool any = false;
      double best2 = r * r;
      std::vector<int> within;
      for (int i = 0; i < m.size(); ++i) {
        const Node& n = m.nodes()[static_cast<std::size_t>(i)];
        const double dx = n.x_m - x, dy = n.y_m - y, d2 = dx * dx + dy * dy;
        if (d2 <= r * r) any = true, best2 = std::min(best2, d2), within.push_back(i);
      }
      ASSERT_EQ(m.any_within(x, y, r), any) << m.size() << " nodes, at " << x << ", " << y << " r " << r;
      ASSERT_EQ(m.nearest_distance(x, y, r), std::sqrt(best2)) << m.size() << " nodes";
      std::array<double, 2> at{std::nan(""), std::nan("")};  // nearest_d2: the same square, and where
      ASSERT_EQ(m.nearest_d2(x, y, r, at), best2) << m.size() << " nodes";
      if (best2 < r * r) {  // a node nearer than r: `at` is one at that distance
        const double dx = at[0] - x, dy = at[1] - y;
        ASSERT_EQ(dx * dx + dy * dy, best2) << m.size() << " nodes";
      } else {
        ASSERT_TRUE(std::isnan(at[0]) && std::isnan(at[1])) << m.size() << " nodes";
      }
      std::vector<int> seen;
      m.for_each_within(x, y, r, [&](int i, double) { seen.push_back(i); });
      std::sort(seen.begin(), seen.end());
      ASSERT_EQ(seen, within) << m.size() << " nodes";
    }
  };
  check(20);  // no node yet
  for (int k = 0; k < 80; ++k) {
    Node n;
    n.x_m = pos(rng), n.y_m = pos(rng);
    m.add_node(n);
    check(50);
  }
  m.rebuild_grid();
  check(2000);
}

// ---- Plan fusion ------------------------------------------------------------------------------

// The dense-link test's free range (SonarView::chord_at): one straight wall 0.4 m north of the
// animat, seen by 8 noiseless sonars at any body heading. The chord through the two echoes either
// side of a direction meets the wall where the true ray does, whatever the heading; linear
// interpolation between a beam across the wall and one along it sees far beyond it (the exp1
// link 26-54 through the upper cross wall).
TEST(NavSonar, ChordThroughTwoEchoesFindsAStraightWallAtAnyHeading) {
  const double wall_m = 0.4, far_m = 5.0;
  auto range = [&](double dir) { return std::sin(dir) > 1e-9 ? std::min(far_m, wall_m / std::sin(dir)) : far_m; };
  double worst_chord = 0.0, worst_lerp = 0.0;
  for (double heading = 0.0; heading < 2 * kPi; heading += 0.05) {
    SonarView v;
    v.heading_rad = heading;
    for (int k = 0; k < kSonars; ++k) v.range_m[static_cast<std::size_t>(k)] = range(heading + k * kPi / 4);
    for (double dir = 0.6; dir <= kPi - 0.6; dir += 0.1) {  // rays that meet the wall within 0.7 m
      worst_chord = std::max(worst_chord, std::abs(v.chord_at(dir) - range(dir)));
      worst_lerp = std::max(worst_lerp, v.at(dir) - range(dir));
    }
  }
  EXPECT_LT(worst_chord, 0.03);  // exact but where a beam beyond 5 m is cut at the sonar range
  EXPECT_GT(worst_lerp, 0.5);
  // On a beam, every reading is that beam's.
  SonarView v;
  v.range_m = {1, 2, 3, 4, 5, 1, 2, 3};
  for (int k = 0; k < kSonars; ++k) EXPECT_NEAR(v.chord_at(k * kPi / 4), v.range_m[static_cast<std::size_t>(k)], 1e-12);
}

TEST(NavPlan, FusionFollowsModelFormula) {
  std::array<Vec36, kResourceTypes> p{};
  p[0].fill(0.5), p[1].fill(0.4), p[2].fill(0.0);
  p[2][3] = 1.0;
  p[0][5] = 1.0;
  const PlanMotivations m{0.8, 0.5, 0.2};
  const Vec36 plan = fuse_plan(p, m);
  EXPECT_DOUBLE_EQ(plan[0], 1.0 - (1.0 - 0.4) * (1.0 - 0.2));
  EXPECT_DOUBLE_EQ(plan[3], 1.0 - (1.0 - 0.4) * (1.0 - 0.2) - 0.2);
  EXPECT_DOUBLE_EQ(plan[5], 1.0 - (1.0 - 0.8) * (1.0 - 0.2));
  // clamp at 0: danger alone
  std::array<Vec36, kResourceTypes> q{};
  q[2].fill(1.0);
  for (double v : fuse_plan(q, m)) EXPECT_EQ(v, 0.0);
  // no motivation, no plan
  for (double v : fuse_plan(p, PlanMotivations{})) EXPECT_EQ(v, 0.0);
}

// ---- No-map mode ------------------------------------------------------------------------------

TEST(NavNoMap, RandomWalkOnlyAndSeeded) {
  NavParams p;
  p.use_map = false;
  auto run = [&](uint64_t seed) {
    auto w = synth::arena(3);
    Navigation nav(p, seed);
    Driver drv;
    std::vector<double> dirs;
    double moved = 0;
    for (int i = 0; i < 600; ++i) {
      const NavOutput& o = nav.update(w.sense(moved));
      EXPECT_EQ(o.node_count, 0);
      EXPECT_EQ(o.d, 0.0);
      for (int k = 0; k < 36; ++k) {
        EXPECT_EQ(o.bka[static_cast<std::size_t>(k)], 0.0);
        for (int r = 0; r < 3; ++r) EXPECT_EQ(o.p[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)], 0.0);
      }
      const double dir = synth::readout(o.expl);
      EXPECT_FALSE(std::isnan(dir));
      dirs.push_back(dir);
      moved = w.step(drv.choose(w, dir, moved == 0.0 && i > 0), 0.1);
    }
    return dirs;
  };
  const auto a = run(11), b = run(11), c = run(12);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // it is a walk: the direction wanders over the whole circle within a minute
  double lo = 10, hi = -10;
  for (double d : a) lo = std::min(lo, d), hi = std::max(hi, d);
  EXPECT_GT(hi - lo, kPi);
}

// ---- Exploration, coverage, localisation, growth, D ---------------------------------------------

TEST(NavSynth, ExplorationCoversLocalisesAndSaturates) {
  // Two simulated hours of exploration with the paper's noise (odometry +-5 %, compass +-10 deg,
  // sonars +-5 deg / +-0.10 m): coverage after 20 min; localisation error of the estimate versus
  // pure dead reckoning, at 10-20 min and at 100-120 min; node count growth.
  auto w = synth::arena(5);
  Navigation nav(NavParams{}, 5);
  Driver drv;
  const double x0 = w.x, y0 = w.y;
  Trace tr = explore(w, nav, drv, 1200.0, x0, y0);
  const auto pts = reachable_points(w, 0.25, 0.2);
  int covered = 0;
  double worst = 0;
  for (auto [px, py] : pts) {
    double best = 1e9;
    for (auto [nx, ny] : tr.node_places) best = std::min(best, std::hypot(nx - px, ny - py));
    covered += best <= 1.0;
    worst = std::max(worst, best);
  }
  auto window = [](const std::vector<double>& v, std::size_t a, std::size_t b) {
    return median(std::vector<double>(v.begin() + static_cast<long>(a), v.begin() + static_cast<long>(std::min(b, v.size()))));
  };
  const double est20 = window(tr.err_est, 600, 1200), odo20 = window(tr.err_odo, 600, 1200);
  const double node20 = window(tr.err_node, 600, 1200);
  const int n15 = tr.node_count[900], n20 = tr.node_count.back();
  const Trace late = explore(w, nav, drv, 6000.0, x0, y0);
  const double est120 = window(late.err_est, 4800, 6000), odo120 = window(late.err_odo, 4800, 6000);
  std::printf("covered %d/%zu reachable points (worst %.2f m); median error 10-20 min: estimate %.3f m, most probable "
              "node %.3f m, odometry %.3f m; 100-120 min: estimate %.3f m, odometry %.3f m; nodes at 15/20/120 min "
              "%d %d %d\n",
              covered, pts.size(), worst, est20, node20, odo20, est120, odo120, n15, n20, nav.map().size());
  EXPECT_EQ(covered, static_cast<int>(pts.size()));
  EXPECT_LT(est20, 0.3);    // measured 0.12-0.15 m over seeds 5-8 (odometry alone 0.14-0.38 m)
  EXPECT_LT(node20, 0.5);   // + the node spacing
  EXPECT_LT(est120, 0.3);   // the map keeps it bounded (0.11-0.21 m)...
  EXPECT_LT(est120, odo120);  // ...while dead reckoning drifts (measured 0.30-1.9 m at 2 h)
  EXPECT_LE(n20 - n15, 5);
  EXPECT_LE(nav.map().size(), n20 + n20 / 4);  // 100 more minutes add little
}

// ---- Save / load ------------------------------------------------------------------------------

TEST(NavFile, CorruptMapsAreRejected) {
  auto dir = test::scratch_dir("nav_corrupt");
  TopoMap m;
  Node n;
  n.gray.fill(100), n.sonar_m.fill(1.0);
  m.add_node(n);
  n.x_m = 0.5;
  m.add_node(n);
  m.add_link(0, 1, 0.5, 0.0);
  m.visited_mut().mark(0.25, 0.0, 0.25);  // cells (0, -1), (1, -1), (0, 0), (1, 0) and more
  const std::string good = m.to_json_text({"exp1", "0123456789abcdef"});
  EXPECT_NO_THROW(TopoMap::from_json_text(good, "good.json"));
  // The visited grid comes back cell for cell; a version 1 map (no "visited") loads with none.
  const TopoMap back = TopoMap::from_json_text(good, "good.json");
  EXPECT_FALSE(m.visited().marked_cells().empty());
  EXPECT_EQ(back.visited().marked_cells(), m.visited().marked_cells());
  EXPECT_TRUE(back.visited().marked(0.25, 0.0));
  EXPECT_FALSE(back.visited().marked(3.0, 0.0));
  // The origin comes back; a version 2 map (no "scene") loads with an unknown one, a version 1
  // map (nor "visited") also with no visited cell.
  EXPECT_EQ(back.origin().scene, "exp1");
  EXPECT_EQ(back.origin().layout, "0123456789abcdef");
  const std::string scene_key = ",\"scene\":{\"layout\":\"0123456789abcdef\",\"name\":\"exp1\"}";
  ASSERT_NE(good.find(scene_key), std::string::npos) << good;
  std::string v2 = good;
  v2.erase(v2.find(scene_key), scene_key.size());
  v2.replace(v2.find("\"version\":3"), 11, "\"version\":2");
  const TopoMap back2 = TopoMap::from_json_text(v2, "v2.json");
  EXPECT_TRUE(back2.origin().layout.empty());
  EXPECT_EQ(back2.visited().marked_cells(), m.visited().marked_cells());
  const auto at = v2.find(",\"visited\":");
  ASSERT_NE(at, std::string::npos);
  std::string v1 = v2.substr(0, at) + "}\n";
  v1.replace(v1.find("\"version\":2"), 11, "\"version\":1");
  EXPECT_TRUE(TopoMap::from_json_text(v1, "v1.json").visited().marked_cells().empty());
  auto expect_reject = [&](const std::string& text, const std::string& needle) {
    const auto path = dir / "bad.json";
    test::write_file(path, text);
    try {
      TopoMap::load(path.string());
      ADD_FAILURE() << "accepted: " << needle;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(path.string()), std::string::npos) << msg;
      EXPECT_NE(msg.find(needle), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  };
  auto replace = [&](std::string s, const std::string& a, const std::string& b) {
    const auto pos = s.find(a);
    EXPECT_NE(pos, std::string::npos) << a;
    if (pos != std::string::npos) s.replace(pos, a.size(), b);
    return s;
  };
  expect_reject(good.substr(0, good.size() / 2), "not a valid JSON map file");
  expect_reject("", "not a valid JSON map file");
  expect_reject(replace(good, "\"version\":3", "\"version\":4"), "version");
  expect_reject(replace(good, "\"version\":3", "\"version\":0"), "version");
  expect_reject(replace(good, "\"version\":3", "\"version\":2"), "scene");  // unknown in version 2
  expect_reject(replace(v2, "\"version\":2", "\"version\":1"), "visited");  // unknown in version 1
  expect_reject(replace(good, scene_key, ""), "scene");                       // required in version 3
  EXPECT_TRUE(TopoMap::from_json_text(m.to_json_text({}), "none.json").origin().layout.empty());  // outside a scene
  expect_reject(replace(good, "\"0123456789abcdef\"", "\"0123\""), "scene.layout");
  expect_reject(replace(good, "\"0123456789abcdef\"", "null"), "scene.layout");
  expect_reject(replace(good, "\"0123456789abcdef\"", "\"0123456789ABCDEF\""), "scene.layout");
  expect_reject(replace(good, "\"name\":\"exp1\"", "\"name\":1"), "scene.name");
  expect_reject(replace(good, "\"name\":\"exp1\"", "\"name\":\"exp1\",\"seed\":3"), "scene.seed");
  expect_reject(replace(good, "\"visited\":[", "\"visited\":[[0,0],"), "listed twice");
  expect_reject(replace(good, "\"visited\":[", "\"visited\":[[200,0],"), "visited[0]");
  expect_reject(replace(good, "\"visited\":[", "\"visited\":[[0.5,0],"), "visited[0]");
  expect_reject(replace(good, "\"visited\":[", "\"visited\":[[1],"), "visited[0]");
  expect_reject(v2.substr(0, at) + ",\"visited\":{}}\n", "visited");
  expect_reject(replace(good, "\"animat-navmap\"", "\"something-else\""), "format");
  expect_reject(replace(good, "\"b\":1", "\"b\":7"), "links[0].b");
  expect_reject(replace(good, "\"b\":1", "\"b\":0"), "links[0].b");
  expect_reject(replace(good, "\"x_m\":0.5", "\"x_m\":\"far\""), "nodes[1].x_m");
  expect_reject(replace(good, "\"frontier\":false", "\"frontier\":false,\"colour\":3"), "nodes[0].colour");
  expect_reject(replace(good, "\"gray\":[100.0,", "\"gray\":["), "nodes[0].gray");
  expect_reject(replace(good, "\"gray\":[100.0,", "\"gray\":[300.0,"), "nodes[0].gray[0]");
  expect_reject(replace(good, "\"assoc\":[0.0,", "\"assoc\":[1.5,"), "nodes[0].assoc[0]");
  expect_reject(replace(good, "\"links\":", "\"linkz\":"), "linkz");
  try {
    TopoMap::load((dir / "missing.json").string());
    ADD_FAILURE() << "missing file accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

// ---- D, growth saturation -----------------------------------------------------------------------

TEST(NavSynth, DisorientationRisesInNewPlacesAndFallsAfterReturn) {
  auto w = synth::arena(21);
  Navigation nav(NavParams{}, 21);
  Scripted s(w, nav);
  // Map the bottom corridor, then circulate in it until it is known.
  for (int k = 0; k < 8; ++k) s.go_to(k % 2 ? 1.0 : 6.0, 1.2);
  s.go_to(3.0, 1.2);
  const double d_known = nav.output().d;
  const int nodes_known = nav.output().node_count;
  // Enter the unmapped left side and the top.
  double d_peak = 0;
  int created = 0;
  auto watch = [&](const NavOutput& o) { d_peak = std::max(d_peak, o.d), created += o.created; };
  s.go_to(1.0, 5.0, watch);
  s.go_to(2.0, 7.5, watch);
  s.go_to(5.5, 7.5, watch);
  // Back to the known corridor and circulate there.
  double d_end = 0;
  s.go_to(1.0, 1.2, [&](const NavOutput& o) { d_end = o.d; });
  for (int k = 0; k < 4; ++k) s.go_to(k % 2 ? 1.0 : 6.0, 1.2, [&](const NavOutput& o) { d_end = o.d; });
  std::printf("D known %.3f (%d nodes), peak in new region %.3f (%d nodes created), after return %.3f\n", d_known,
              nodes_known, d_peak, created, d_end);
  EXPECT_LT(d_known, 0.1);
  EXPECT_GT(created, 10);
  EXPECT_GT(d_peak, d_known + 0.3);
  EXPECT_LT(d_end, 0.5 * d_peak);
}

TEST(NavSynth, SameSeedSameMapBitForBit) {
  auto run = [](uint64_t seed) {
    auto w = synth::arena(seed);
    Navigation nav(NavParams{}, seed);
    Scripted s(w, nav);
    s.go_to(6.0, 1.2);
    s.go_to(6.0, 8.0);
    return nav.map().to_json_text({}) + std::to_string(nav.output().x_m) + std::to_string(nav.output().d);
  };
  const std::string a = run(3), b = run(3), c = run(4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(NavSynth, NodeCountSaturatesWhileCirculating) {
  auto w = synth::arena(22);
  Navigation nav(NavParams{}, 22);
  Scripted s(w, nav);
  const double loop[4][2] = {{1.2, 1.5}, {5.5, 1.5}, {5.5, 7.5}, {1.2, 7.5}};  // around the block
  auto lap = [&] {
    for (auto& p : loop) s.go_to(p[0], p[1]);
  };
  std::vector<int> counts;
  for (int k = 0; k < 8; ++k) {
    lap();
    counts.push_back(nav.output().node_count);
  }
  std::printf("nodes after each lap:");
  for (int c : counts) std::printf(" %d", c);
  std::printf("\n");
  EXPECT_GT(counts[0], 20);
  EXPECT_LE(counts.back() - counts[3], 3);  // laps 5..8 add (almost) nothing
}

// ---- Resource memory ----------------------------------------------------------------------------

namespace {
double max_assoc(const Navigation& nav, ResourceType r) {
  double m = 0;
  for (const Node& n : nav.map().nodes()) m = std::max(m, n.assoc[static_cast<std::size_t>(r)]);
  return m;
}

struct ForgetRun {
  double learnt = 0, before = 0, after = 0, ep = 0, present_after = 0;
};

ForgetRun forget_run(double gain) {
  auto w = synth::arena(31);
  NavParams p;
  p.hebb_forget_rate_per_s = gain;
  Navigation nav(p, 31);
  Scripted s(w, nav);
  s.go_to(1.0, 7.45);  // 0.55 m from E's centre: usable
  ForgetRun r;
  s.stay(10.0, [](const NavOutput&) {});
  r.learnt = max_assoc(nav, ResourceType::E);
  r.ep = max_assoc(nav, ResourceType::Ep);
  s.stay(20.0, [](const NavOutput&) {});  // present: no forgetting
  r.present_after = max_assoc(nav, ResourceType::E);
  w.resources[0].present = false;  // E exhausted
  r.before = max_assoc(nav, ResourceType::E);
  s.stay(60.0, [](const NavOutput&) {});
  r.after = max_assoc(nav, ResourceType::E);
  return r;
}
}  // namespace

TEST(NavMemory, LearnsWhereTheResourceIsAndForgetsAtTheGainsRate) {
  const ForgetRun a = forget_run(0.02), b = forget_run(0.04);
  const double ra = std::log(a.before / a.after) / 60.0, rb = std::log(b.before / b.after) / 60.0;
  std::printf("learnt %.3f, Ep %.3f, present after 20 s %.3f; decay rate %.4f /s at gain 0.02, %.4f /s at gain 0.04\n",
              a.learnt, a.ep, a.present_after, ra, rb);
  EXPECT_GT(a.learnt, 0.9);
  EXPECT_EQ(a.ep, 0.0);
  EXPECT_GE(a.present_after, a.learnt);  // no forgetting while the resource is there
  // w decays as exp(-gain * a * t) with the node's activity a in (0, 1]:
  EXPECT_GT(ra, 0.5 * 0.02);
  EXPECT_LE(ra, 0.02 * (1 + 1e-9));
  EXPECT_NEAR(rb / ra, 2.0, 0.05);
}

// ---- Planning -----------------------------------------------------------------------------------

namespace {
// Maps the arena along a lawnmower tour, then learns E and Ep by visiting them.
void map_and_learn(Scripted& s) {
  const double rows[] = {1.0, 2.0, 3.0, 4.5, 6.0, 7.2, 8.3};
  bool right = true;
  for (double y : rows) {
    s.go_to(right ? 0.8 : 6.2, y);
    s.go_to(right ? 6.2 : 0.8, y);
    right = !right;
  }
  s.go_to(1.0, 7.45);
  s.stay(5.0, [](const NavOutput&) {});
  s.go_to(6.2, 1.4);
  s.stay(5.0, [](const NavOutput&) {});
}
}  // namespace

TEST(NavPlanning, PointsAlongTheShortestPathAndSurvivesSaveLoad) {
  auto w = synth::arena(41);
  Navigation nav(NavParams{}, 41);
  Scripted s(w, nav);
  map_and_learn(s);
  ASSERT_GT(max_assoc(nav, ResourceType::E), 0.9);
  ASSERT_GT(max_assoc(nav, ResourceType::Ep), 0.9);
  const auto field_e = s.paths.field(1.0, 8.0);
  int samples = 0, good = 0;
  std::vector<double> errs;
  // The sampled positions on a 1 m grid: a first tour completes the map, the second measures.
  std::vector<std::pair<double, double>> sample_points;
  for (double y = 0.5; y < 9.0; y += 1.0)
    for (double x = 0.5; x < 7.0; x += 1.0)
      if (s.paths.free_point(x, y)) sample_points.push_back({x, y}), s.go_to(x, y);
  for (auto [x, y] : sample_points)
    {
      s.go_to(x, y);
      if (std::hypot(w.x - x, w.y - y) > 0.2) continue;  // not reached
      const NavOutput& o = s.tick(w.heading, false);
      if (w.sense(0.0).mprox[static_cast<std::size_t>(ResourceType::E)] > 0) continue;  // E visible
      const double truth = s.paths.direction(field_e, w.x, w.y, 3.0);
      const double got = synth::peak(o.p[static_cast<std::size_t>(ResourceType::E)]);
      ++samples;
      const double e = std::isnan(got) ? kPi : angdiff(got, truth);
      errs.push_back(e * 180 / kPi);
      good += e <= 20 * kPi / 180;
    }
  std::printf("P(E) within 20 deg of the shortest path at %d of %d sampled positions (median error %.1f deg)\n", good,
              samples, median(errs));
  EXPECT_GE(samples, 25);
  EXPECT_GE(good, 0.8 * samples);

  // Save, load: identical planner output from every node.
  const auto dir = test::scratch_dir("nav_saveload");
  const std::string path = (dir / "map.json").string();
  nav.save_map(path, {});
  Navigation loaded(NavParams{}, 99);
  loaded.load_map(path);
  ASSERT_EQ(loaded.map().size(), nav.map().size());
  ASSERT_EQ(loaded.map().links().size(), nav.map().links().size());
  int nonzero = 0;
  for (int j = 0; j < nav.map().size(); ++j) {
    const Node& n = nav.map().nodes()[static_cast<std::size_t>(j)];
    const auto a = nav.planner_from(j, n.x_m + 0.1, n.y_m - 0.1);
    const auto b = loaded.planner_from(j, n.x_m + 0.1, n.y_m - 0.1);
    ASSERT_EQ(a, b) << "node " << j;
    nonzero += *std::max_element(a[0].begin(), a[0].end()) > 0;
  }
  EXPECT_GT(nonzero, nav.map().size() / 2);
  // The loaded map localises the animat globally from its perception, then plans the same way.
  const NavOutput& lo = loaded.update(w.sense(0.0));
  EXPECT_LT(std::hypot(lo.node_x_m - nav.output().node_x_m, lo.node_y_m - nav.output().node_y_m), 1.0);
  EXPECT_EQ(lo.d, 0.0);
}

// A place of three goal nodes in a row; the animat stands on the first one. Its path is that
// node alone, so string pulling gives no direction and P(E) had no bump: the plan vanished on a
// goal node 1.1 m from its resource (exp 3.1), where the taxon alone selected nothing. With
// plan_goal_centre, the bump points at the place's weighted centre.
TEST(NavPlanning, OnTheLastNodeOfAPlaceTheBumpPointsAtItsCentre) {
  auto node = [](double x, double w) { return map_node(x, 0.0, 5.0, w); };
  const std::string path =
      saved_map("nav_goal_centre", {node(0.0, 1.0), node(0.5, 1.0), node(1.0, 0.5)},
                {{{"a", 0}, {"b", 1}, {"dx_m", 0.5}, {"dy_m", 0.0}}, {{"a", 1}, {"b", 2}, {"dx_m", 0.5}, {"dy_m", 0.0}}});
  for (const bool centre : {false, true}) {
    NavParams p;
    p.plan_goal_centre = centre;
    Navigation nav(p, 1);
    nav.load_map(path);
    const Vec36 e = nav.planner_from(0, 0.0, 0.0)[static_cast<std::size_t>(ResourceType::E)];
    const double peak = *std::max_element(e.begin(), e.end());
    if (!centre) {
      EXPECT_EQ(peak, 0.0);  // the trap: no direction at all
      continue;
    }
    EXPECT_NEAR(peak, 1.0, 1e-12);  // on the goal: exp(-0 / decay)
    EXPECT_NEAR(synth::peak(e), 0.0, 1e-9);  // east, toward the centre (0.4, 0)
  }
  // A loaded map starts lost without an anchor: the first update searches every node even with
  // a lost radius (it once read the anchor -1's position: caught under ASan).
  NavParams p;
  p.lost_radius_m = 1.5;
  Navigation nav(p, 1);
  nav.load_map(path);
  Perception in;
  in.camera_gray.fill(100);
  in.sonar_m.fill(5.0);
  const NavOutput& o = nav.update(in);
  EXPECT_GE(o.node, 0);
  EXPECT_LT(o.node, 3);
}

// The route toward a dangerous area and a route past it aim at nodes 20 deg apart (exp 3.1: the
// DA place at the danger corridor's mouth, the E_P1 route's aim deeper in it). A bump of the
// goal's width (0.35 rad) inhibited the route past it by 0.61 of its height; across the 32 maps of
// a screen, P(DA) inhibited the E_P1 route by 0.25-0.85 and the map, not the need, chose the
// resource. With plan_danger_sigma_rad 0.6 (the simulation's), P(DA) keeps 0.84 of its height 20 deg
// off; P(E) keeps its own width.
TEST(NavPlanning, TheDangerBumpIsWideEnoughToInhibitTheRoutePastIt) {
  nlohmann::json da = map_node(1.0, 0.0, 5.0, 0.0), e = map_node(1.0, std::tan(20.0 * kPi / 180.0), 5.0, 1.0);
  da["assoc"] = {0.0, 0.0, 1.0};
  const std::string path = saved_map(
      "nav_danger_width", {map_node(0.0, 0.0, 5.0, 0.0), da, e},
      {{{"a", 0}, {"b", 1}, {"dx_m", 1.0}, {"dy_m", 0.0}}, {{"a", 0}, {"b", 2}, {"dx_m", 1.0}, {"dy_m", e["y_m"]}}});
  for (const double sigma : {0.0, 0.6}) {
    NavParams p;
    p.plan_danger_sigma_rad = sigma;
    Navigation nav(p, 1);
    nav.load_map(path);
    const auto v = nav.planner_from(0, 0.0, 0.0);
    const Vec36& pda = v[static_cast<std::size_t>(ResourceType::DA)];
    const Vec36& pe = v[static_cast<std::size_t>(ResourceType::E)];
    EXPECT_NEAR(synth::peak(pda), 0.0, 1e-9);  // the danger east
    EXPECT_NEAR(pe[2] / *std::max_element(pe.begin(), pe.end()), 1.0, 1e-9);  // E at 20 deg, narrow
    EXPECT_NEAR(pe[4] / pe[2], std::exp(-0.5 * std::pow(20.0 * kPi / 180.0 / 0.35, 2)), 1e-9);
    const double width = sigma > 0.0 ? sigma : p.plan_bump_sigma_rad;
    EXPECT_NEAR(pda[2] / pda[0], std::exp(-0.5 * std::pow(20.0 * kPi / 180.0 / width, 2)), 1e-9);
  }
}

// The danger's bump points at the dangerous area, not at its nearest node. A DA place of two
// nodes, (1, 0) and (1, 1.5), linked in a row from the animat's node at the origin: the route
// aims at the nearest, east; with plan_danger_at_centre the bump points at their centre (1,
// 0.75), 36.9 deg, at the same height (exp(-path / decay): the danger's distance along the map).
TEST(NavPlanning, TheDangerBumpPointsAtTheDangerousArea) {
  nlohmann::json d1 = map_node(1.0, 0.0, 5.0, 0.0), d2 = map_node(1.0, 1.5, 5.0, 0.0);
  d1["assoc"] = d2["assoc"] = {0.0, 0.0, 1.0};
  const std::string path =
      saved_map("nav_danger_centre", {map_node(0.0, 0.0, 5.0, 0.0), d1, d2},
                {{{"a", 0}, {"b", 1}, {"dx_m", 1.0}, {"dy_m", 0.0}}, {{"a", 1}, {"b", 2}, {"dx_m", 0.0}, {"dy_m", 1.5}}});
  double height[2] = {0.0, 0.0};
  for (const bool centre : {false, true}) {
    NavParams p;
    p.plan_danger_at_centre = centre;
    Navigation nav(p, 1);
    nav.load_map(path);
    const Vec36 pda = nav.planner_from(0, 0.0, 0.0)[static_cast<std::size_t>(ResourceType::DA)];
    const double dir = centre ? std::atan2(0.75, 1.0) : 0.0, s = p.plan_bump_sigma_rad;
    const auto shape = [&](int k) { return std::exp(-0.5 * std::pow((k * kPi / 18 - dir) / s, 2)); };
    EXPECT_NEAR(pda[3] / pda[4], shape(3) / shape(4), 1e-9) << "centre " << centre;  // a bump at dir
    EXPECT_NEAR(pda[1] / pda[0], shape(1) / shape(0), 1e-9) << "centre " << centre;
    height[centre] = pda[0] / shape(0);
  }
  EXPECT_GT(height[0], 0.0);
  EXPECT_NEAR(height[1], height[0], 1e-9 * height[0]);  // the same height: the path to the danger
}

// A path whose start the animat has walked past. Five nodes in a row 0.5 m apart, the goal at
// the east end; the animat stands at x = 0.3, between nodes 0 and 1, and its east sonar reads
// 0.1 m, so the start (a node near it that the sonars see) is node 0, behind it. Every node
// ahead fails the visibility test (their stored sonars read 0.3 m looking back west), and the
// fallback was the path's first node: the bump pointed back west, the way the animat came (the
// T-maze stem). Node 0 is passed (the animat is nearer node 1 than node 0 is): with
// plan_skip_passed the fallback is node 1, east.
TEST(NavPlanning, TheAimIsNeverANodeThePathHasPassed) {
  nlohmann::json nodes = nlohmann::json::array(), links = nlohmann::json::array();
  for (int i = 0; i < 5; ++i) {
    nlohmann::json n = map_node(0.5 * i, 0.0, 5.0, i == 4 ? 1.0 : 0.0);
    if (i > 0) n["sonar_m"][4] = 0.3;  // the beam at 180 deg (sonar heading 0)
    nodes.push_back(n);
    if (i > 0) links.push_back({{"a", i - 1}, {"b", i}, {"dx_m", 0.5}, {"dy_m", 0.0}});
  }
  const std::string path = saved_map("nav_skip_passed", nodes, links);
  SonarView sonar;
  sonar.range_m.fill(5.0);
  sonar.range_m[0] = 0.1;  // east
  for (const bool skip : {false, true}) {
    NavParams p;
    p.plan_visibility_from_target = true;
    p.plan_skip_passed = skip;
    Navigation nav(p, 1);
    nav.load_map(path);
    const Vec36 e = nav.planner_from(0, 0.3, 0.0, sonar)[static_cast<std::size_t>(ResourceType::E)];
    ASSERT_GT(*std::max_element(e.begin(), e.end()), 0.0) << "skip " << skip;
    EXPECT_NEAR(std::abs(synth::peak(e)), skip ? 0.0 : kPi, 1e-9) << "skip " << skip;
  }
}

// A kept exploration direction survives the sonars' noise. One node; the only novel point is
// 1 m east, and the east sonar reads 1.35 or 1.25 m (reach 1.05 or 0.95 m past the 0.3 m
// clearance). Without a reach margin the point came and went at every read, the focus with it
// (an exp1 animat turned on the spot between it and a frontier until it died).
TEST(NavExpl, AKeptDirectionSurvivesTheSonarNoise) {
  const std::string path = saved_map("nav_expl_keep", nlohmann::json::array({map_node(0.0, 0.0, 0.5, 0.0)}));
  for (const double margin : {0.0, 0.25}) {
    NavParams p;
    p.expl_focus = true;
    p.expl_random_height_mapped = 0.0;  // no random walk: Expl is the novelty alone
    p.expl_keep_reach_margin_m = margin;
    Navigation nav(p, 1);
    nav.load_map(path);
    Perception in = gray_perception(0.5);
    for (int i = 0; i < 4; ++i) {
      in.sonar_m[0] = i % 2 == 0 ? 1.35 : 1.25;
      const NavOutput& o = nav.update(in);
      const double peak = *std::max_element(o.expl.begin(), o.expl.end());
      if (i % 2 == 0 || margin > 0.0) {
        EXPECT_NEAR(peak, 1.0, 1e-12) << "read " << i << ", margin " << margin;
        EXPECT_NEAR(synth::peak(o.expl), 0.0, 1e-12) << "read " << i << ", margin " << margin;  // east
      } else {
        EXPECT_EQ(peak, 0.0) << "read " << i;  // the point is out of reach: the focus is lost
      }
    }
  }
}

// A kept exploration direction remembers its free range. One node; the only novel point is
// 1 m east. The east sonar reads 3 m for 10 s, then 0.7 m (a beam grazing a wall end as the body
// turns by 0.5 deg): the reach, 0.65 m with the margin, misses the point. Without the memory the
// focus goes at the first short read (in exp1 it came back at the next long one, tick after
// tick, and the animat stood until it died); with it the focus stays while the last 3 m read is
// younger than expl_keep_free_memory_s, once the animat has been on the spot for
// expl_keep_free_after_s.
TEST(NavExpl, AKeptDirectionRemembersItsFreeRange) {
  const std::string path = saved_map("nav_expl_memory", nlohmann::json::array({map_node(0.0, 0.0, 0.5, 0.0)}));
  struct Case {
    double memory_s, after_s, last_kept_s;
  };
  for (const Case c : {Case{0.0, 0.0, 10.0}, Case{5.0, 0.0, 15.0}, Case{5.0, 20.0, 10.0}}) {
    NavParams p;
    p.expl_focus = true;
    p.expl_random_height_mapped = 0.0;  // no random walk: Expl is the novelty alone
    p.expl_keep_reach_margin_m = 0.25;
    p.expl_keep_free_memory_s = c.memory_s;
    p.expl_keep_free_after_s = c.after_s;
    Navigation nav(p, 1);
    nav.load_map(path);
    Perception in = gray_perception(0.5);
    for (int i = 0; i <= 400; ++i) {  // a read every 0.05 s on the spot
      in.t_s = 0.05 * i;
      in.sonar_m[0] = i <= 200 ? 3.0 : 0.7;
      const NavOutput& o = nav.update(in);
      const double peak = *std::max_element(o.expl.begin(), o.expl.end());
      const std::string what = "t " + std::to_string(in.t_s) + ", memory " + std::to_string(c.memory_s) + ", after " + std::to_string(c.after_s);
      if (in.t_s <= c.last_kept_s + 1e-9) {
        ASSERT_NEAR(peak, 1.0, 1e-12) << what;
        ASSERT_NEAR(synth::peak(o.expl), 0.0, 1e-12) << what;  // east
      } else {
        ASSERT_EQ(peak, 0.0) << what;  // out of reach: lost
      }
    }
  }
}

// A node is a frontier when its own stored sonars see a free, unmapped point. One node, flagged
// a frontier, whose stored sonars read 0.6 m all round but 5 m along the 45 deg beam (a wall
// corner with a gap seen by one beam). Interpolated, the 30 and 60 deg directions reach 3.5 m,
// past the corner into space no node maps, and the flag stays; the lesser of the two beams
// (frontier_sonar_min) reaches 0.3 m and clears it. Mapping runs stood for 500 s in a corridor
// corner, the frontier bump swinging round a node that saw the walled-off block behind it.
TEST(NavExpl, AFrontierIsNotSeenPastAWallCorner) {
  nlohmann::json node = map_node(0.0, 0.0, 0.6, 0.0);
  node["frontier"] = true;
  node["sonar_m"][1] = 5.0;
  const std::string path = saved_map("nav_frontier_corner", nlohmann::json::array({node}));
  for (const bool sonar_min : {false, true}) {
    NavParams p;
    p.expl_focus = true;  // the current sonars see novelty east: Expl keeps the anchor's flag alone
    p.frontier_sonar_min = sonar_min;
    Navigation nav(p, 1);
    nav.load_map(path);
    Perception in = gray_perception(0.5);
    in.sonar_m[0] = 3.0;
    nav.update(in);
    EXPECT_EQ(nav.map().nodes()[0].frontier, !sonar_min) << "frontier_sonar_min " << sonar_min;
  }
}

TEST(VisitedGrid, MarksCellsWithinTheRadiusOnly) {
  VisitedGrid g;
  EXPECT_FALSE(g.marked(0.0, 0.0));  // nothing marked before the first visit
  g.mark(0.0, 0.0, 0.5);
  EXPECT_TRUE(g.marked(0.0, 0.0));
  EXPECT_TRUE(g.marked(0.3, -0.3));   // its cell's centre (0.3, -0.3) is 0.42 m away
  EXPECT_FALSE(g.marked(0.7, 0.0));   // centre 0.7 m away
  EXPECT_FALSE(g.marked(0.5, 0.5));   // centre 0.71 m away
  EXPECT_FALSE(g.marked(100.0, 0.0));  // off the grid: never marked
  g.mark(100.0, 0.0, 0.5);            // marking off the grid is a no-op
  EXPECT_FALSE(g.marked(100.0, 0.0));
  g.clear();
  EXPECT_FALSE(g.marked(0.0, 0.0));
}

// mark's squared-distance band (visited.hpp) marks exactly the cells whose centre hypot puts
// within the radius: random positions and radii, radii that put a cell centre on the edge.
TEST(VisitedGrid, MarksTheCellsHypotPutsWithinTheRadius) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), radius(0.05, 1.0);
  auto centre = [](int i) { return (i + 0.5) * VisitedGrid::kCellM; };
  for (int q = 0; q < 400; ++q) {
    VisitedGrid g;
    const double x = pos(rng), y = pos(rng);
    const int ci = static_cast<int>(std::floor(x / VisitedGrid::kCellM)) + 2;
    const int cj = static_cast<int>(std::floor(y / VisitedGrid::kCellM)) - 1;
    const double r = q % 2 ? radius(rng) : std::hypot(centre(ci) - x, centre(cj) - y);  // on the edge
    g.mark(x, y, r);
    for (int j = -12; j < 12; ++j)
      for (int i = -12; i < 12; ++i) {
        const int gi = static_cast<int>(std::floor(x / VisitedGrid::kCellM)) + i;
        const int gj = static_cast<int>(std::floor(y / VisitedGrid::kCellM)) + j;
        const bool within = std::hypot(centre(gi) - x, centre(gj) - y) <= r;
        ASSERT_EQ(g.marked_cell(gi, gj), within) << x << ", " << y << " r " << r << " cell " << gi << ", " << gj;
      }
  }
}

// mark() returns at once when called again with the same position and radius. Over calls that
// repeat (in a row, after a clear, after a mark_cell) the grid is the one the definition gives:
// every cell within a call's radius since the last clear, and the cells set one by one.
TEST(VisitedGrid, ARepeatedMarkMarksWhatTheDefinitionDoes) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto centre = [](int i) { return (i + 0.5) * VisitedGrid::kCellM; };
  VisitedGrid g;
  std::vector<std::array<double, 3>> calls;  // since the last clear
  std::vector<std::array<int, 2>> set_cells;
  double x = 0.0, y = 0.0, r = 0.5;
  for (int step = 0; step < 600; ++step) {
    const double u = unit(rng);
    if (u < 0.03) {
      g.clear(), calls.clear(), set_cells.clear();
    } else if (u < 0.06) {
      const std::array<int, 2> c{static_cast<int>(unit(rng) * 20) - 10, static_cast<int>(unit(rng) * 20) - 10};
      g.mark_cell(c[0], c[1]), set_cells.push_back(c);
    } else if (u < 0.5) {  // a new place (else the last one again)
      x += unit(rng) * 0.2 - 0.1, y += unit(rng) * 0.2 - 0.1, r = 0.2 + 0.5 * unit(rng);
    }
    if (u >= 0.03) g.mark(x, y, r), calls.push_back({x, y, r});
    for (int j = -12; j < 12; ++j)
      for (int i = -12; i < 12; ++i) {
        bool want = std::find(set_cells.begin(), set_cells.end(), std::array{i, j}) != set_cells.end();
        for (const auto& c : calls) want = want || std::hypot(centre(i) - c[0], centre(j) - c[1]) <= c[2];
        ASSERT_EQ(g.marked_cell(i, j), want) << "step " << step << " cell " << i << ", " << j;
      }
  }
}

// A place the animat has been is not novel (expl_visited_m). One node; a point 1 m east is novel
// (the east sonar reaches 1.05 m). The estimate goes there and back by odometry, no node is
// created on the way (the perception matches the node within 1 m), and the point stays novel
// without the visited memory: exp1 animats died at 1,980 s turning toward such points along a
// wall, between nodes 1.2 m apart, for 1,200 s.
TEST(NavExpl, APlaceVisitedIsNoLongerNovel) {
  nlohmann::json node = map_node(0.0, 0.0, 0.5, 0.0);
  node["sonar_m"][0] = 1.35;
  const std::string path = saved_map("nav_expl_visited", nlohmann::json::array({node}));
  for (const double visited : {0.0, 0.5}) {
    NavParams p;
    p.expl_focus = true;
    p.expl_random_height_mapped = 0.0;  // no random walk: Expl is the novelty alone
    p.expl_visited_m = visited;
    Navigation nav(p, 1);
    nav.load_map(path);
    Perception in = gray_perception(0.5);
    in.sonar_m[0] = 1.35;
    const NavOutput& first = nav.update(in);
    EXPECT_NEAR(*std::max_element(first.expl.begin(), first.expl.end()), 1.0, 1e-12);  // novel east
    const std::pair<double, double> legs[] = {{1.0, 0.0}, {1.0, kPi}};  // 1 m east, then back
    for (const auto& [d, heading] : legs) {
      in.t_s += 2.5;
      in.odometry_distance_m = d;
      in.compass_heading_rad = heading;
      nav.update(in);
    }
    in.t_s += 0.05;
    in.odometry_distance_m = 0.0;
    in.compass_heading_rad = 0.0;
    const NavOutput& o = nav.update(in);
    ASSERT_EQ(o.node_count, 1) << "visited " << visited;
    EXPECT_NEAR(o.x_m, 0.0, 1e-9);
    const double peak = *std::max_element(o.expl.begin(), o.expl.end());
    if (visited > 0.0)
      EXPECT_EQ(peak, 0.0);  // been there
    else
      EXPECT_NEAR(peak, 1.0, 1e-12);
  }
}

// =================================================================================================
// Scene tests: the shipped exp1.json with the real World, Senses (noise on, seeded) and the
// avoidance reflex. Ground truth (world pose, FreeSpace shortest paths) stays on the test side.
// =================================================================================================

#include "animat/reflex.hpp"
#include "animat/senses.hpp"
#include "world/free_space.hpp"
#include "world/world.hpp"

namespace {

using world::FreeSpace;
using world::MotorCommand;
using world::Vec2;

constexpr double kWorldDt = 0.05;  // world step (s)
constexpr int kStepsPerRead = 2;   // navigation at 10 Hz

world::Scene exp1() { return world::load_scene(std::string(ANIMAT_SOURCE_DIR) + "/scenes/exp1.json"); }

// Shortest-path directions in the scene's free space (the FreeSpace grid, string-pulled).
struct TruePaths {
  FreeSpace fs;
  explicit TruePaths(const world::Scene& s) : fs(s, 0.1, 0.25) {}
  bool visible(Vec2 a, Vec2 b) const {
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    for (double r = 0; r <= len; r += 0.05)
      if (!fs.free(Vec2{a.x + (b.x - a.x) * r / len, a.y + (b.y - a.y) * r / len})) return false;
    return true;
  }
  // Direction of the Euclidean shortest path from p toward the field's source: follow the
  // grid descent up to ahead_m, aim at the farthest point of it in line of sight.
  double direction(const std::vector<double>& d, Vec2 p, double ahead_m) const {
    int c = fs.index_of(p);
    if (!(d[static_cast<std::size_t>(c)] < 1e300)) return std::nan("");
    std::vector<int> path;
    double travelled = 0;
    const int nx = fs.nx(), ny = fs.ny();
    while (travelled < ahead_m && d[static_cast<std::size_t>(c)] > 0) {
      const int i = c % nx, j = c / nx;
      int best = c;
      double best_slope = 0;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx || b >= ny) continue;
          const int k = b * nx + a;
          const double slope = (d[static_cast<std::size_t>(c)] - d[static_cast<std::size_t>(k)]) / std::hypot(di, dj);
          if (slope > best_slope) best_slope = slope, best = k;
        }
      if (best == c) break;
      travelled += fs.cell_m() * std::hypot(best % nx - i, best / nx - j);
      c = best;
      path.push_back(c);
    }
    if (path.empty()) return std::nan("");
    Vec2 target = fs.centre_of(path.front());
    for (auto it = path.rbegin(); it != path.rend(); ++it)
      if (visible(p, fs.centre_of(*it))) {
        target = fs.centre_of(*it);
        break;
      }
    return std::atan2(target.y - p.y, target.x - p.x);
  }
};

// One animat in exp1: world, senses, reflex, navigation; drives at 20 Hz, navigation at 10 Hz.
struct SceneRun {
  world::Scene scene;
  world::World w;
  Senses senses;
  Navigation nav;
  ReflexState rs;
  Perception p;
  Vec2 start;
  TruePaths truth;
  std::vector<Vec2> node_places;  // true position where each node was made
  int step_count = 0;
  // With `shadow`, a second Navigation reads every perception too, its caches dropped first.
  Navigation* shadow = nullptr;
  std::function<void(Perception&)> edit;  // with it, changes each read before the updates
  explicit SceneRun(uint64_t seed, const NavParams& params = NavParams{}, Navigation* shadow_nav = nullptr)
      : scene(exp1()), w(scene), senses(scene, seed), nav(params, seed), start(w.position()), truth(scene),
        shadow(shadow_nav) {
    senses.read(w, p);
    after_read(nav.update(p));
  }
  void after_read(const NavOutput& o) {
    if (o.created) node_places.push_back(w.position());
    if (!shadow) return;
    shadow->forget_caches();
    shadow->update(p);
  }
  // One world step toward `heading` (translate) or standing still; returns true when a
  // navigation update happened.
  int turn_side = 1;
  RandomStream escape_rng{5, "test driver"};
  bool step(double heading, bool translate = true) {
    // A command nearly behind is turned to on a fixed side (else a command flickering across
    // the back would turn the body left and right in turn and never round).
    const double err = std::remainder(heading - w.pose().heading_rad, 2 * kPi);
    if (std::abs(err) > 150 * kPi / 180)
      heading = w.pose().heading_rad + turn_side * kPi / 2;
    else if (std::abs(err) > 0.05)
      turn_side = err > 0 ? 1 : -1;
    MotorCommand cmd{translate, heading, translate};
    const auto r = avoidance_reflex(ReflexParams{}, p.sonar_m, p.compass_heading_rad, cmd, rs);
    rs = r.next;
    w.step(kWorldDt, r.command ? *r.command : cmd);
    if (++step_count % kStepsPerRead) return false;
    senses.read(w, p);
    if (edit) edit(p);
    after_read(nav.update(p));
    return true;
  }
  const NavOutput& out() const { return nav.output(); }
  double err_est() const { return std::hypot(out().x_m + start.x - w.position().x, out().y_m + start.y - w.position().y); }
  double err_node() const {
    return std::hypot(out().node_x_m + start.x - w.position().x, out().node_y_m + start.y - w.position().y);
  }
  double err_odo() const { return std::hypot(out().odo_x_m + start.x - w.position().x, out().odo_y_m + start.y - w.position().y); }
  // Exploration: follow Expl (plus BKA weighted by D, as the saliences do) for `seconds`.
  template <class F>
  void explore(double seconds, F&& each_read) {
    const int steps = static_cast<int>(std::lround(seconds / kWorldDt));
    double heading = w.pose().heading_rad;
    // Stuck (less than 0.1 m in 5 s, e.g. the reflex and a command behind it cancelling): a
    // random heading for 3 s.
    Vec2 last_pos = w.position();
    double last_check = w.time_s(), escape_until = -1;
    for (int i = 0; i < steps; ++i) {
      if (step(heading)) {
        const NavOutput& o = out();
        Vec36 drive{};
        for (std::size_t k = 0; k < 36; ++k) drive[k] = 0.3 * o.expl[k] + 0.4 * o.d * o.bka[k];
        const double dir = synth::readout(drive);
        if (!std::isnan(dir) && w.time_s() >= escape_until) heading = dir;
        if (w.time_s() - last_check >= 5.0) {
          if (std::hypot(w.position().x - last_pos.x, w.position().y - last_pos.y) < 0.1) {
            heading = escape_rng.uniform(-kPi, kPi);
            escape_until = w.time_s() + 3.0;
          }
          last_pos = w.position(), last_check = w.time_s();
        }
        each_read(o);
      }
    }
  }
  // Drive along the true shortest path to `goal` (within 0.25 m or timeout).
  template <class F>
  bool go_to(Vec2 goal, F&& each_read, double timeout_s = 240) {
    const auto d = truth.fs.distances_from(goal);
    const double t_end = w.time_s() + timeout_s;
    while (std::hypot(w.position().x - goal.x, w.position().y - goal.y) > 0.25 && w.time_s() < t_end) {
      double dir = truth.direction(d, w.position(), 0.6);
      if (std::isnan(dir)) dir = std::atan2(goal.y - w.position().y, goal.x - w.position().x);
      if (step(dir)) each_read(out());
    }
    return std::hypot(w.position().x - goal.x, w.position().y - goal.y) <= 0.25;
  }
  bool go_to(Vec2 goal) { return go_to(goal, [](const NavOutput&) {}); }
  void stay(double seconds) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / kWorldDt)); ++i) step(w.pose().heading_rad, false);
  }
};

}  // namespace

namespace {

// One 2-hour Expl-driven exploration of exp1 (the test driver, NavParams' defaults): coverage
// after 20 min, the errors of the estimate, the most probable node and dead reckoning at 10-20
// min and 100-120 min, and the map's growth over the last 30 min.
struct ExplorationStats {
  double covered = 0, worst_m = 0;  // share of reachable points within 1 m of a node; the farthest
  double est = 0, node = 0, odo = 0, est_late = 0, odo_late = 0;  // median errors (m)
  int late_growth = 0;
};

ExplorationStats explore_exp1(std::uint64_t seed) {
  SceneRun run(seed);
  std::vector<double> en, ee, eo, ee_late, eo_late;
  double t_read = 0;
  std::vector<int> counts;
  auto record = [&](const NavOutput& o) {
    if (run.w.time_s() < t_read) return;
    t_read += 1.0;
    counts.push_back(o.node_count);
    const double t = run.w.time_s();
    if (t >= 600 && t < 1200) en.push_back(run.err_node()), ee.push_back(run.err_est()), eo.push_back(run.err_odo());
    if (t >= 6000) ee_late.push_back(run.err_est()), eo_late.push_back(run.err_odo());
  };
  run.explore(1200.0, record);
  // Coverage of every reachable point (0.25 m grid, reachable from the start).
  const FreeSpace fs(run.scene, 0.25, 0.2);
  const auto reach = fs.distances_from(run.start);
  int points = 0, covered = 0;
  ExplorationStats st;
  for (int c = 0; c < fs.cells(); ++c) {
    if (!(reach[static_cast<std::size_t>(c)] < 1e300)) continue;
    const Vec2 q = fs.centre_of(c);
    double best = 1e9;
    for (const Vec2& n : run.node_places) best = std::min(best, std::hypot(n.x - q.x, n.y - q.y));
    ++points, covered += best <= 1.0, st.worst_m = std::max(st.worst_m, best);
  }
  const int n20 = run.out().node_count;
  run.explore(6000.0, record);
  st.covered = static_cast<double>(covered) / points;
  st.est = median(ee), st.node = median(en), st.odo = median(eo), st.est_late = median(ee_late), st.odo_late = median(eo_late);
  st.late_growth = run.out().node_count - counts[5400];
  std::printf("exp1 seed %llu: covered %d/%d reachable points after 20 min (worst %.2f m); median error 10-20 min: estimate "
              "%.3f m, most probable node %.3f m, odometry %.3f m; 100-120 min: estimate %.3f m, odometry %.3f m; "
              "nodes at 10/20/60/90/120 min %d %d %d %d %d, %d loop closures\n",
              static_cast<unsigned long long>(seed), covered, points, st.worst_m, st.est, st.node, st.odo, st.est_late,
              st.odo_late, counts[600], n20, counts[3600], counts[5400], run.out().node_count, run.out().closures);
  return st;
}

}  // namespace

// The caches the update keeps only to save work (forget_caches) change no bit: 10 min of exp1
// exploration under the simulation's Expl and frontier choices, with and without the visited
// grid, beside a Navigation that drops them before every update.
namespace {
// The simulation's Expl and frontier choices (sim::simulation_nav_params; nav_test does not link
// src/sim), with the visited grid's cell.
NavParams exploring_params(double visited) {
  NavParams params;
  params.expl_focus = true;
  params.expl_local_keep_min = 0.05;
  params.expl_keep_reach_margin_m = 0.25;
  params.expl_keep_free_memory_s = 5.0;
  params.expl_keep_free_after_s = 10.0;
  params.expl_visited_m = visited;
  params.frontier_sonar_min = true;
  params.frontier_sonar_axes = true;
  params.links_checked = true;
  return params;
}
}  // namespace

TEST(NavScene, CachesKeptEqualAFreshUpdate) {
  for (const double visited : {0.5, 0.0}) {
    const NavParams params = exploring_params(visited);
    Navigation fresh(params, 3);
    SceneRun run(3, params, &fresh);
    int frontier_reads = 0, reads = 0;
    run.explore(600.0, [&](const NavOutput& o) {
      const NavOutput& f = fresh.output();
      ++reads;
      ASSERT_EQ(o.node_count, f.node_count) << "read " << reads;
      ASSERT_EQ(0, std::memcmp(o.expl.data(), f.expl.data(), sizeof(Vec36))) << "read " << reads;
      ASSERT_EQ(0, std::memcmp(o.bka.data(), f.bka.data(), sizeof(Vec36))) << "read " << reads;
      ASSERT_EQ(0, std::memcmp(o.p.data(), f.p.data(), sizeof(o.p))) << "read " << reads;
      ASSERT_EQ(o.x_m, f.x_m) << "read " << reads;
      ASSERT_EQ(o.y_m, f.y_m) << "read " << reads;
      for (int i = 0; i < o.node_count; ++i) {
        const bool a = run.nav.map().nodes()[static_cast<std::size_t>(i)].frontier;
        ASSERT_EQ(a, fresh.map().nodes()[static_cast<std::size_t>(i)].frontier) << "node " << i << ", read " << reads;
        frontier_reads += a;
      }
    });
    std::printf("visited %.1f m: %d reads, %d nodes, %d frontier flags read true\n", visited, reads,
                run.out().node_count, frontier_reads);
    EXPECT_GT(run.out().node_count, 30);
    EXPECT_GT(frontier_reads, 1000);  // frontiers stayed frontiers (re-tested, or skipped) for a while
  }
}

// The same for the planner's caches (the goal fields built again only for a type whose inputs
// changed, the places' bumps): 10 min of exp1 exploration under the simulation's Expl and
// planning choices, each resource type usable in turn for 5 s of every 60 s wherever the
// animat is (learning at the nodes near it, forgetting at the others), beside a Navigation that
// drops its caches before every update; the plans (P of every type) equal at every read.
TEST(NavScene, PlanCachesKeptEqualAFreshUpdate) {
  NavParams params = exploring_params(0.5);
  params.closure_link_checked = true;
  params.link_sonar_chord = true;
  params.plan_sonar_min = true;
  params.hebb_learn_radius_m = 0.5;
  params.hebb_forget_rate_per_s = 0.06;
  params.plan_arrive_m = 1.0;
  params.plan_visibility_from_target = true;
  params.plan_start_keep_m = 0.5;
  params.plan_goal_centre = true;
  params.plan_skip_passed = true;
  params.plan_danger_sigma_rad = 0.6;
  params.route_block_after_s = 30.0;
  Navigation fresh(params, 3);
  SceneRun run(3, params, &fresh);
  int reads = 0, planned = 0;
  run.edit = [&](Perception& p) {
    const int slot = (reads / 50) % 12;  // 5 s slots of 60 s: type slot / 4 usable in the first of four
    p.usable.fill(false);
    if (slot % 4 == 0) p.usable[static_cast<std::size_t>(slot / 4)] = true;
  };
  run.explore(600.0, [&](const NavOutput& o) {
    const NavOutput& f = fresh.output();
    ++reads;
    ASSERT_EQ(o.node_count, f.node_count) << "read " << reads;
    ASSERT_EQ(0, std::memcmp(o.p.data(), f.p.data(), sizeof(o.p))) << "read " << reads;
    ASSERT_EQ(0, std::memcmp(o.expl.data(), f.expl.data(), sizeof(Vec36))) << "read " << reads;
    ASSERT_EQ(0, std::memcmp(o.bka.data(), f.bka.data(), sizeof(Vec36))) << "read " << reads;
    for (const Vec36& v : o.p) planned += *std::max_element(v.begin(), v.end()) > 0.0;
  });
  int goals = 0;
  for (const Node& n : run.nav.map().nodes())
    for (double w : n.assoc) goals += w >= params.plan_min_weight;
  std::printf("%d reads, %d nodes, %d goal associations at the end, %d plans read nonzero\n", reads,
              run.out().node_count, goals, planned);
  EXPECT_GT(goals, 5);
  EXPECT_GT(planned, 3000);
}

TEST(NavScene, Exp1ExplorationCoversLocalisesAndSaturates) {
  // 20 min of Expl-driven exploration: coverage and localisation; then on to 2 h: the estimate
  // stays bounded while dead reckoning drifts, and the map stops growing. Over 8 seeds, as
  // medians: at one seed each of these failed on some seed with either sonar (measured over
  // seeds 11-18, session 15: without the sonar's axis error, full coverage at 5 of 8 seeds, the
  // late estimate below dead reckoning at 6; with it, 6 and 7; src/nav/README.md).
  std::vector<double> covered, worst, est, node, est_late, odo_late, growth;
  for (std::uint64_t seed = 11; seed <= 18; ++seed) {
    const ExplorationStats s = explore_exp1(seed);
    covered.push_back(s.covered), worst.push_back(s.worst_m), est.push_back(s.est), node.push_back(s.node);
    est_late.push_back(s.est_late), odo_late.push_back(s.odo_late), growth.push_back(s.late_growth);
  }
  EXPECT_GE(median(covered), 1.0);  // every reachable point within 1 m of a node on most seeds
  EXPECT_LT(median(worst), 1.2);
  EXPECT_GT(*std::min_element(covered.begin(), covered.end()), 0.8);  // no seed leaves a fifth of it unexplored
  EXPECT_LT(median(est), 0.4);
  EXPECT_LT(median(node), 0.6);  // + the node spacing
  EXPECT_LT(median(est_late), 0.4);  // bounded...
  EXPECT_LT(median(est_late), median(odo_late));  // ...while odometry drifts
  EXPECT_LE(median(growth), 5);  // the last 30 min add (almost) nothing
}

TEST(NavScene, Exp1DisorientationAndGrowthWhileCirculating) {
  SceneRun run(12);
  const Vec2 lap[] = {{2.4, 3.5}, {4.6, 3.5}, {4.6, 5.5}, {2.4, 5.5}};  // around the corridor's pillar
  std::vector<int> counts;
  for (int k = 0; k < 8; ++k) {
    for (const Vec2& p : lap) run.go_to(p);
    counts.push_back(run.out().node_count);
  }
  run.go_to({2.0, 4.5});
  const double d_known = run.out().d;
  // Into the unmapped top room (west gap of the upper wall), then back to the corridor.
  double d_peak = 0;
  int created = 0;
  auto watch = [&](const NavOutput& o) { d_peak = std::max(d_peak, o.d), created += o.created; };
  for (const Vec2& p : {Vec2{1.0, 5.5}, Vec2{1.0, 7.0}, Vec2{3.0, 8.3}, Vec2{5.5, 8.3}, Vec2{6.0, 6.8}}) run.go_to(p, watch);
  // Far into the new region: BKA points back along the way to the known corridor.
  const double bka_dir = synth::peak(run.out().bka);
  const double back = run.truth.direction(run.truth.fs.distances_from({1.0, 5.5}), run.w.position(), 3.0);
  std::printf("exp1: BKA at (%.1f, %.1f): %.0f deg, true way back %.0f deg\n", run.w.position().x, run.w.position().y,
              bka_dir * 180 / kPi, back * 180 / kPi);
  EXPECT_FALSE(std::isnan(bka_dir));
  if (!std::isnan(bka_dir)) {
    EXPECT_LT(angdiff(bka_dir, back), 45 * kPi / 180);  // measured 28 deg (the way back is 3 m wide)
  }
  for (const Vec2& p : {Vec2{3.0, 8.3}, Vec2{1.0, 7.0}, Vec2{1.0, 5.5}}) run.go_to(p);
  for (int k = 0; k < 3; ++k)
    for (const Vec2& p : lap) run.go_to(p);
  const double d_end = run.out().d;
  std::printf("exp1: nodes after each lap of the pillar:");
  for (int c : counts) std::printf(" %d", c);
  std::printf("; D there %.3f, peak in the top room %.3f (%d nodes created), after return %.3f\n", d_known, d_peak,
              created, d_end);
  EXPECT_LE(counts.back() - counts[3], 3);
  EXPECT_LT(d_known, 0.1);
  EXPECT_GT(created, 10);
  EXPECT_GT(d_peak, d_known + 0.3);
  EXPECT_LT(d_end, 0.5 * d_peak);
}

TEST(NavScene, Exp1PlanningForgettingAndSaveLoad) {
  SceneRun run(13);
  run.explore(1200.0, [](const NavOutput&) {});
  const Vec2 e_centre = run.scene.resources[0].centre, ep_centre = run.scene.resources[1].centre;
  ASSERT_EQ(run.scene.resources[0].type, ResourceType::E);
  ASSERT_TRUE(run.go_to({e_centre.x + 0.3, e_centre.y + 0.3}));
  run.stay(5.0);
  ASSERT_TRUE(run.go_to({ep_centre.x - 0.3, ep_centre.y - 0.3}));
  run.stay(5.0);
  ASSERT_GT(max_assoc(run.nav, ResourceType::E), 0.9);
  ASSERT_GT(max_assoc(run.nav, ResourceType::Ep), 0.9);
  // Sampled reachable positions on a 1 m grid; a first tour, then the measuring one.
  const auto to_e = run.truth.fs.distances_from(e_centre);
  std::vector<Vec2> pts;
  for (double y = 0.5; y < 9; y += 1.0)
    for (double x = 0.5; x < 7; x += 1.0)
      if (to_e[static_cast<std::size_t>(run.truth.fs.index_of({x, y}))] < 1e300) pts.push_back({x, y});
  for (const Vec2& q : pts) run.go_to(q);
  int samples = 0, good = 0;
  std::vector<double> errs;
  for (const Vec2& q : pts) {
    if (!run.go_to(q)) continue;
    run.stay(0.2);
    const NavOutput& o = run.out();
    if (run.p.mprox[static_cast<std::size_t>(ResourceType::E)] > 0) continue;  // E visible: taxon's job
    const double truth = run.truth.direction(to_e, run.w.position(), 3.0);
    const double got = synth::peak(o.p[static_cast<std::size_t>(ResourceType::E)]);
    const double e = std::isnan(got) ? kPi : angdiff(got, truth);
    ++samples, good += e <= 20 * kPi / 180;
    errs.push_back(e * 180 / kPi);
  }
  std::printf("exp1: P(E) within 20 deg of the true shortest path at %d of %d sampled positions (%.0f %%, median "
              "error %.1f deg)\n",
              good, samples, 100.0 * good / std::max(samples, 1), median(errs));
  EXPECT_GE(samples, 30);
  EXPECT_GE(good, 0.8 * samples);

  // Save then load: identical planner output from every node.
  const auto dir = test::scratch_dir("nav_scene_map");
  const std::string path = (dir / "exp1_map.json").string();
  run.nav.save_map(path, {});
  Navigation loaded(NavParams{}, 1);
  loaded.load_map(path);
  int nonzero = 0;
  for (int j = 0; j < run.nav.map().size(); ++j) {
    const Node& n = run.nav.map().nodes()[static_cast<std::size_t>(j)];
    const auto a = run.nav.planner_from(j, n.x_m, n.y_m), b = loaded.planner_from(j, n.x_m, n.y_m);
    ASSERT_EQ(a, b) << "node " << j;
    nonzero += *std::max_element(a[0].begin(), a[0].end()) > 0;
  }
  EXPECT_GT(nonzero, run.nav.map().size() / 2);

  // Forgetting: E removed while the animat waits where it was; its association decays at a
  // rate set by the gain (times the node's activity, <= 1).
  ASSERT_TRUE(run.go_to({e_centre.x + 0.3, e_centre.y + 0.3}));
  run.stay(3.0);
  run.w.set_removed(0, true);
  run.stay(1.0);
  const int here = run.out().node;  // the node where E is expected
  auto assoc_here = [&] { return run.nav.map().nodes()[static_cast<std::size_t>(here)].assoc[0]; };
  const double before = assoc_here();
  run.stay(60.0);
  const double after = assoc_here();
  EXPECT_EQ(run.out().node, here);
  const double rate = std::log(before / after) / 60.0, gain = NavParams{}.hebb_forget_rate_per_s;
  std::printf("exp1: E removed: association %.3f -> %.3f in 60 s, rate %.4f /s (gain %.3f /s)\n", before, after, rate,
              gain);
  EXPECT_GT(rate, 0.5 * gain);
  EXPECT_LE(rate, gain * (1 + 1e-9));
}
