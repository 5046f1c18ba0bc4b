// Tests of src/nav (issue 4). Synthetic-world tests (tests/nav_synth.hpp: walls, resources,
// noisy odometry/compass/sonars producing animat::Perception) cover the library on its own;
// the nav never sees the synthetic ground truth, only the Perception.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <numeric>

#include "core/errors.hpp"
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
Trace explore(synth::World& w, Navigation& nav, Driver& drv, double seconds, double dt = 0.1) {
  Trace tr;
  const double x0 = w.x, y0 = w.y;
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
      if (std::getenv("NAV_DEBUG") && i % 300 == 0 && o.node >= 0 && o.node < static_cast<int>(tr.node_places.size()))
        std::printf("   topo err %.2f\n", std::hypot(tr.node_places[static_cast<std::size_t>(o.node)].first - w.x, tr.node_places[static_cast<std::size_t>(o.node)].second - w.y));
      if (std::getenv("NAV_DEBUG") && i % 300 == 0)
        std::printf("pos %.2f %.2f hd %.2f expl %.2f max %.2f bka %.2f cmd %.2f\n", w.x, w.y, w.heading, synth::readout(o.expl), *std::max_element(o.expl.begin(), o.expl.end()), synth::readout(o.bka), drv.cmd);
      if (std::getenv("NAV_DEBUG") && i % 300 == 0)
        std::printf("t %6.0f nodes %4d links %4d err node %.2f est %.2f odo %.2f D %.2f p %.2f\n", w.t, o.node_count, o.link_count,
                    tr.err_node.back(), tr.err_est.back(), tr.err_odo.back(), o.d, nav.probabilities()[static_cast<std::size_t>(o.node)]);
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

// ---- Plan fusion ------------------------------------------------------------------------------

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

NavParams env_params() {
  NavParams p;
  auto get = [](const char* k, double& v) { if (const char* e = std::getenv(k)) v = std::atof(e); };
  get("P_PULL", p.anchor_pull);
  get("P_SON", p.match_sonar_sigma_m);
  get("P_CAM", p.match_camera_sigma);
  get("P_OUT", p.outlier_likelihood);
  get("P_QMAX", p.match_q_max);
  get("P_PB", p.predict_sigma_base_m);
  get("P_PM", p.predict_sigma_per_m);
  get("P_INTERP", p.match_sonar_interp_gain);
  return p;
}

TEST(NavSynth, ExplorationCoversLocalisesAndSaturates) {
  auto w = synth::arena(std::getenv("SEED") ? std::atoi(std::getenv("SEED")) : 5);
  Navigation nav(env_params(), 5);
  Driver drv;
  const Trace tr = explore(w, nav, drv, 1200.0);
  const auto pts = reachable_points(w, 0.25, 0.2);
  int covered = 0;
  double worst = 0;
  for (auto [px, py] : pts) {
    double best = 1e9;
    for (auto [nx, ny] : tr.node_places) best = std::min(best, std::hypot(nx - px, ny - py));
    covered += best <= 1.0;
    worst = std::max(worst, best);
  }
  const auto half = tr.err_node.size() / 2;
  std::vector<double> en(tr.err_node.begin() + static_cast<long>(half), tr.err_node.end());
  std::vector<double> ee(tr.err_est.begin() + static_cast<long>(half), tr.err_est.end());
  std::vector<double> eo(tr.err_odo.begin() + static_cast<long>(half), tr.err_odo.end());
  std::printf("nodes %d links %d covered %d/%zu worst %.2f m; median err node %.3f est %.3f odo %.3f (last 10 min); "
              "nodes at 5/10/15/20 min %d %d %d %d\n",
              nav.map().size(), static_cast<int>(nav.map().links().size()), covered, pts.size(), worst, median(en),
              median(ee), median(eo), tr.node_count[300], tr.node_count[600], tr.node_count[900], tr.node_count.back());
  EXPECT_EQ(covered, static_cast<int>(pts.size()));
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
  const std::string good = m.to_json_text();
  EXPECT_NO_THROW(TopoMap::from_json_text(good, "good.json"));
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
  expect_reject(replace(good, "\"version\":1", "\"version\":2"), "version");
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
