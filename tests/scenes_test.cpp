// Tests of the shipped scenes (scenes/*.json): each satisfies the constraints of the paper's
// text that its _comment claims (scenes/README.md, "The shipped scenes").
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "world/free_space.hpp"
#include "world/scene.hpp"
#include "world/world.hpp"

using namespace animat;
using namespace animat::world;

namespace {

Scene shipped(const std::string& n) { return load_scene(std::string(ANIMAT_SOURCE_DIR) + "/scenes/" + n + ".json"); }

const ResourceSpec& res(const Scene& s, const std::string& label) {
  const int i = s.resource_index(label);
  EXPECT_GE(i, 0) << s.name << " has no " << label;
  return s.resources.at(static_cast<std::size_t>(i));
}

Vec2 region_centre(const Scene& s, const std::string& name) {
  const Region* r = s.region(name);
  EXPECT_NE(r, nullptr) << s.name << " has no region " << name;
  return 0.5 * (r->min + r->max);
}

// Whether some ray from p reaches resource `target`'s square before any other visual segment
// (walls and the other present resources): 400 rays spread over the square's angular extent,
// which is always less than 180 deg from outside it.
bool sees(const World& w, Vec2 p, int target) {
  const auto& segs = w.visual_segments();
  const auto& spec = w.resources()[static_cast<std::size_t>(target)].spec;
  const double h = spec.size_m / 2;
  const Vec2 c = spec.centre;
  const Vec2 corners[4] = {{c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}};
  const double base = std::atan2(c.y - p.y, c.x - p.x);
  double lo = 1e9, hi = -1e9;
  for (const Vec2& q : corners) {
    const double a = wrap_pi(std::atan2(q.y - p.y, q.x - p.x) - base);
    lo = std::min(lo, a), hi = std::max(hi, a);
  }
  for (int k = 0; k <= 400; ++k) {
    const Vec2 d = unit(base + lo + (hi - lo) * k / 400.0);
    double best = 1e300;
    int who = -2;
    for (const auto& sg : segs) {
      const double t = ray_segment(p, d, sg.a, sg.b);
      if (t >= 0 && t < best) best = t, who = sg.resource;
    }
    if (who == target) return true;
  }
  return false;
}

// Free cells from which resource r is usable (centre within 0.70 m, no wall between).
std::vector<int> usable_cells(const Scene& s, const FreeSpace& fs, const ResourceSpec& r) {
  std::vector<int> out;
  for (int i = 0; i < fs.cells(); ++i) {
    if (!fs.free(i)) continue;
    const Vec2 c = fs.centre_of(i);
    if (norm(c - r.centre) >= s.sensors.usable_distance_m) continue;
    bool blocked = false;
    for (const auto& w : s.walls) blocked = blocked || segments_intersect(c, r.centre, w.a, w.b);
    if (!blocked) out.push_back(i);
  }
  return out;
}

// Shortest path (m) from `from` to where r becomes usable; infinity if it cannot.
double path_to_usable(const Scene& s, const FreeSpace& fs, Vec2 from, const ResourceSpec& r) {
  const auto d = fs.distances_from(from);
  double best = INFINITY;
  for (int i : usable_cells(s, fs, r)) best = std::min(best, d[static_cast<std::size_t>(i)]);
  return best;
}

Vec2 start_of(const Scene& s) { return {s.start.x_m, s.start.y_m}; }

const char* kAll[] = {"exp1",         "exp2_new",       "exp2_exhausted", "exp3_danger",
                      "exp3_nodanger", "exp3_tmaze_1", "exp3_tmaze_1.5", "exp3_tmaze_2"};

}  // namespace

TEST(Scenes, EveryResourceIsReachableAndTheWallsAreLandmarks) {
  for (const char* n : kAll) {
    const Scene s = shipped(n);
    const FreeSpace fs(s);
    for (const auto& r : s.resources)
      EXPECT_TRUE(std::isfinite(path_to_usable(s, fs, start_of(s), r))) << n << ": " << r.label << " unreachable";
    std::set<int> grays;
    for (const auto& w : s.walls) grays.insert(w.gray);
    EXPECT_GE(grays.size(), 10u) << n << ": too few distinct wall grays for place recognition";
    EXPECT_FALSE(s.comment.empty()) << n << ": no _comment saying which constraints it satisfies";
    EXPECT_EQ(s.name, n);
  }
}

TEST(Scenes, Exp1EAndEpCannotBeSeenFromEachOthersVicinity) {
  const Scene s = shipped("exp1");
  EXPECT_EQ(s.width_m, 7.0);
  EXPECT_EQ(s.height_m, 9.0);
  ASSERT_EQ(s.resources.size(), 2u);
  World w(s);
  const int e = s.resource_index("E"), ep = s.resource_index("Ep");
  ASSERT_EQ(s.resources[static_cast<std::size_t>(e)].type, ResourceType::E);
  ASSERT_EQ(s.resources[static_cast<std::size_t>(ep)].type, ResourceType::Ep);
  EXPECT_DOUBLE_EQ(s.initial.E, 1.0);
  EXPECT_DOUBLE_EQ(s.initial.Ep, 1.0);
  const FreeSpace fs(s, 0.1);
  for (auto [from, other] : {std::pair{e, ep}, std::pair{ep, e}}) {
    const Vec2 c = s.resources[static_cast<std::size_t>(from)].centre;
    int points = 0;
    for (int i = 0; i < fs.cells(); ++i) {
      const Vec2 p = fs.centre_of(i);
      if (!fs.free(i) || norm(p - c) > 0.7) continue;
      ++points;
      ASSERT_FALSE(sees(w, p, other)) << "from (" << p.x << ", " << p.y << ")";
    }
    EXPECT_GT(points, 100);
  }
  // Each is visible from somewhere (the test above is not vacuous).
  EXPECT_TRUE(sees(w, {2.5, 1.5}, e));
  EXPECT_TRUE(sees(w, {4.5, 7.0}, ep));
  const FreeSpace fine(s);
  const double between = path_to_usable(s, fine, s.resources[static_cast<std::size_t>(e)].centre, res(s, "Ep"));
  std::printf("exp1: shortest path from E to where E_P is usable: %.1f m\n", between);
  EXPECT_GT(between, 10.0);
}

TEST(Scenes, Exp2NewResourceNearTheFirstIntersection) {
  const Scene nw = shipped("exp2_new"), ex = shipped("exp2_exhausted");
  for (const Scene* s : {&nw, &ex}) {
    EXPECT_EQ(s->width_m, 6.0);
    EXPECT_EQ(s->height_m, 6.0);
    EXPECT_DOUBLE_EQ(s->initial.E, 1.0);
    EXPECT_DOUBLE_EQ(s->initial.Ep, 0.5);
    EXPECT_EQ(s->protocol.stop_on, world::StopOn::ReloadEp);
    EXPECT_GT(s->protocol.mapping_duration_s, 0.0);
  }
  // The same world; E_P2 absent while mapping in one, removed in the tests in the other.
  ASSERT_EQ(nw.walls.size(), ex.walls.size());
  for (std::size_t i = 0; i < nw.walls.size(); ++i) {
    EXPECT_EQ(nw.walls[i].gray, ex.walls[i].gray);
    EXPECT_EQ(norm(nw.walls[i].a - ex.walls[i].a) + norm(nw.walls[i].b - ex.walls[i].b), 0.0);
  }
  EXPECT_FALSE(res(nw, "Ep2").present_mapping);
  EXPECT_TRUE(res(nw, "Ep2").present_test);
  EXPECT_TRUE(res(ex, "Ep2").present_mapping);
  EXPECT_FALSE(res(ex, "Ep2").present_test);
  EXPECT_TRUE(res(nw, "Ep1").present_mapping && res(nw, "Ep1").present_test);
  // Seen in the test phase of exp2_new (both present).
  World w(nw, Phase::Test);
  const int ep1 = nw.resource_index("Ep1"), ep2 = nw.resource_index("Ep2");
  const Vec2 start = start_of(nw), junction = region_centre(nw, "intersection");
  EXPECT_FALSE(sees(w, start, ep2)) << "E_P2 visible from the start";
  EXPECT_FALSE(sees(w, start, ep1)) << "E_P1 visible from the start";
  EXPECT_TRUE(sees(w, junction, ep2)) << "E_P2 not visible from the first intersection";
  EXPECT_FALSE(sees(w, junction, ep1)) << "E_P1 visible from the first intersection";
  // The first intersection is on the way: the start corridor leads only there.
  const FreeSpace fs(nw);
  const double to_ep2 = path_to_usable(nw, fs, start, res(nw, "Ep2"));
  const double to_ep1 = path_to_usable(nw, fs, start, res(nw, "Ep1"));
  EXPECT_LT(to_ep2, 0.5 * to_ep1) << "E_P2 " << to_ep2 << " m, E_P1 " << to_ep1 << " m";
  // The direct path start -> E_P2 -> E_P1 (paper: 46 s).
  double via = INFINITY;
  const auto from_start = fs.distances_from(start);
  for (int c : usable_cells(nw, fs, res(nw, "Ep2")))
    via = std::min(via, from_start[static_cast<std::size_t>(c)] + path_to_usable(nw, fs, fs.centre_of(c), res(nw, "Ep1")));
  std::printf("exp2: start->E_P2 %.1f m, start->E_P1 %.1f m, via E_P2 %.1f m (%.0f s at 0.40 m/s, turns not counted)\n",
              to_ep2, to_ep1, via, via / 0.4);
  EXPECT_GT(via, to_ep1);
}

TEST(Scenes, Exp3DangerBlocksTheDirectAccessToTheNearerResource) {
  const Scene dg = shipped("exp3_danger"), nd = shipped("exp3_nodanger");
  for (const Scene* s : {&dg, &nd}) {
    EXPECT_EQ(s->width_m, 10.0);
    EXPECT_EQ(s->height_m, 6.0);
    EXPECT_DOUBLE_EQ(s->initial.fear, 0.2);
    EXPECT_EQ(s->saliences.preset, "exp3_1");
  }
  // Same walls and E_P resources; the DA only in exp3_danger.
  ASSERT_EQ(dg.walls.size(), nd.walls.size());
  for (std::size_t i = 0; i < dg.walls.size(); ++i)
    EXPECT_EQ(norm(dg.walls[i].a - nd.walls[i].a) + norm(dg.walls[i].b - nd.walls[i].b) + std::abs(dg.walls[i].gray - nd.walls[i].gray), 0.0);
  EXPECT_LT(nd.resource_index("DA"), 0);
  const ResourceSpec& da = res(dg, "DA");
  EXPECT_EQ(da.type, ResourceType::DA);
  for (const char* l : {"Ep1", "Ep2"}) EXPECT_EQ(norm(res(dg, l).centre - res(nd, l).centre), 0.0);
  const FreeSpace fs(dg);
  const Vec2 start = start_of(dg);
  const double to1 = path_to_usable(dg, fs, start, res(dg, "Ep1")), to2 = path_to_usable(dg, fs, start, res(dg, "Ep2"));
  std::printf("exp3: start->E_P1 %.1f m, start->E_P2 %.1f m\n", to1, to2);
  EXPECT_LT(to1, 0.7 * to2) << "E_P1 is not clearly the nearer";
  // Keeping the animat's centre 0.7 m or more from the DA's centre cuts E_P1 off, not E_P2.
  const FreeSpace avoid(dg, 0.05, -1, {Disc{da.centre, dg.sensors.usable_distance_m}});
  EXPECT_FALSE(std::isfinite(path_to_usable(dg, avoid, start, res(dg, "Ep1"))));
  EXPECT_TRUE(std::isfinite(path_to_usable(dg, avoid, start, res(dg, "Ep2"))));
  World w(dg);
  EXPECT_FALSE(sees(w, start, dg.resource_index("Ep1")));
  EXPECT_FALSE(sees(w, start, dg.resource_index("Ep2")));
  EXPECT_TRUE(sees(w, start, dg.resource_index("DA")));
  ASSERT_EQ(dg.protocol.rows.size(), 2u);
  EXPECT_EQ(*dg.protocol.rows[0].overrides.Ep, 0.5);
  EXPECT_EQ(*dg.protocol.rows[1].overrides.Ep, 0.1);
}

TEST(Scenes, TMazeBranchLengthRatios) {
  for (auto [n, ratio] : {std::pair{"exp3_tmaze_1", 1.0}, std::pair{"exp3_tmaze_1.5", 1.5}, std::pair{"exp3_tmaze_2", 2.0}}) {
    const Scene s = shipped(n);
    EXPECT_DOUBLE_EQ(s.initial.E, 0.5);
    EXPECT_DOUBLE_EQ(s.initial.Ep, 0.5);
    EXPECT_EQ(s.saliences.preset, "exp3_2");
    const Region *left = s.region("left_branch"), *right = s.region("right_branch");
    ASSERT_TRUE(left && right);
    int left_ep = 0, right_ep = 0, right_e = 0, other = 0;
    for (const auto& r : s.resources) {
      if (left->contains(r.centre) && r.type == ResourceType::Ep) ++left_ep;
      else if (right->contains(r.centre) && r.type == ResourceType::Ep) ++right_ep;
      else if (right->contains(r.centre) && r.type == ResourceType::E) ++right_e;
      else ++other;
    }
    EXPECT_EQ(left_ep, 1) << n;
    EXPECT_EQ(right_ep, 1) << n;
    EXPECT_EQ(right_e, 1) << n;
    EXPECT_EQ(other, 0) << n;
    // Branch length: distance along the (straight) branch from the junction centre to its
    // resources; the right pair sits side by side across the corridor.
    const Vec2 j = region_centre(s, "junction");
    const double l = j.x - res(s, "Ep1").centre.x, r_ep = res(s, "Ep2").centre.x - j.x, r_e = res(s, "E").centre.x - j.x;
    EXPECT_NEAR(r_ep / l, ratio, 1e-9) << n;
    EXPECT_NEAR(r_e / l, ratio, 1e-9) << n;
    // The shortest paths in free space agree (within the grid's 8 % and the 0.3 m offsets).
    const FreeSpace fs(s);
    const auto d = fs.distances_from(j);
    auto at = [&](const ResourceSpec& r) { return d[static_cast<std::size_t>(fs.index_of(r.centre))]; };
    EXPECT_NEAR(at(res(s, "Ep2")) / at(res(s, "Ep1")), ratio, 0.08 * ratio) << n;
    EXPECT_NEAR(at(res(s, "E")) / at(res(s, "Ep1")), ratio, 0.08 * ratio) << n;
    EXPECT_NEAR(at(res(s, "Ep1")), l, 0.05 * l) << n;
    // From the start nothing is visible; from the junction everything is.
    World w(s);
    for (std::size_t i = 0; i < s.resources.size(); ++i) {
      EXPECT_FALSE(sees(w, start_of(s), static_cast<int>(i))) << n << " " << s.resources[i].label;
      EXPECT_TRUE(sees(w, j, static_cast<int>(i))) << n << " " << s.resources[i].label;
    }
    EXPECT_TRUE(s.region("stem")->contains(start_of(s)));
  }
}

// A map's layout (nav::MapOrigin): the walls and the start, not the name, the seed or the
// resources. The T-maze's three ratios differ; exp 3.1 with and without its danger are one.
TEST(Scenes, TheLayoutFingerprintIsTheWallsAndTheStart) {
  const Scene t1 = shipped("exp3_tmaze_1");
  const std::string f = layout_fingerprint(t1);
  EXPECT_EQ(f.size(), 16u);
  EXPECT_NE(f, layout_fingerprint(shipped("exp3_tmaze_1.5")));
  EXPECT_NE(layout_fingerprint(shipped("exp3_tmaze_1.5")), layout_fingerprint(shipped("exp3_tmaze_2")));
  EXPECT_EQ(layout_fingerprint(shipped("exp3_danger")), layout_fingerprint(shipped("exp3_nodanger")));
  Scene s = t1;
  s.name = "other", s.seed = 99, s.resources.pop_back();
  EXPECT_EQ(layout_fingerprint(s), f);
  s = t1, s.walls[9].b.x += 0.01;
  EXPECT_NE(layout_fingerprint(s), f);
  s = t1, s.walls[9].gray += 1;
  EXPECT_NE(layout_fingerprint(s), f);
  s = t1, s.start.heading_rad += 0.1;
  EXPECT_NE(layout_fingerprint(s), f);
}
