// Tests of src/animat: the camera (against hand-computed geometry and against the brute-force
// ray cast), Prox / mProx / A, the sonars, the noise of every sensor, determinism of the
// sensor stream, and the avoidance reflex (unit cases and 10 simulated minutes of random
// commands in every shipped scene).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "animat/reflex.hpp"
#include "animat/senses.hpp"
#include "core/random_stream.hpp"
#include "test_util.hpp"
#include "world/free_space.hpp"
#include "world/scene.hpp"
#include "world/world.hpp"

using namespace animat;
using namespace animat::world;
using json = nlohmann::json;

namespace {

// A 4 m x 4 m box with one gray per side: south 10, east 20, north 30, west 40.
json box_scene() {
  return json::parse(R"({
    "name": "box",
    "arena": {"width_m": 4, "height_m": 4},
    "walls": [
      {"points": [[0, 0], [4, 0]], "gray": 10},
      {"points": [[4, 0], [4, 4]], "gray": 20},
      {"points": [[4, 4], [0, 4]], "gray": 30},
      {"points": [[0, 4], [0, 0]], "gray": 40}
    ],
    "resources": [],
    "start": {"x_m": 2, "y_m": 2, "heading_deg": 0},
    "saliences": {"preset": "exp1_2"},
    "seed": 3
  })");
}

Scene scene_of(const json& j) { return parse_scene(j.dump(), "test"); }

const char* kShipped[] = {"exp1",         "exp2_new",       "exp2_exhausted", "exp3_danger",
                          "exp3_nodanger", "exp3_tmaze_1", "exp3_tmaze_1.5", "exp3_tmaze_2"};

Scene shipped(const std::string& n) { return load_scene(std::string(ANIMAT_SOURCE_DIR) + "/scenes/" + n + ".json"); }

// Sectors whose rays (8 per sector, at -5 + (j + 0.5) * 1.25 deg) fall inside the angular
// interval [lo_deg, hi_deg] (allocentric, lo < hi, possibly beyond 360): the independent
// hand computation of which pixels an unoccluded object covers.
// The sectors one of whose `rays` rays (one every 10 / rays deg, the first half a step inside the
// sector's edge) falls in [lo, hi] deg: 8 for the map's image, 1 (the centre) for Prox's.
std::array<bool, 36> sectors_covering(double lo_deg, double hi_deg, int rays) {
  std::array<bool, 36> on{};
  for (int r = 0; r < 36 * rays; ++r) {
    const double a = -5.0 + (r + 0.5) * 10.0 / rays;
    for (double shift : {0.0, 360.0, -360.0})
      if (a + shift >= lo_deg && a + shift <= hi_deg) on[r / rays] = true;
  }
  return on;
}

}  // namespace

// ---------------------------------------------------------------- camera

TEST(Camera, GraysAndDistancesMatchHandGeometry) {
  const Scene s = scene_of(box_scene());
  World w(s);
  Camera cam(8);
  CameraImage im;
  cam.capture(w.visual_segments(), {2, 2}, im);
  // From the centre, sectors 0..4 (-5..45 deg) see the east wall, 5..13 the north wall,
  // 14..22 the west, 23..31 the south, 32..35 the east again.
  for (int k = 0; k < 36; ++k) {
    const int expected = k <= 4 || k >= 32 ? 20 : k <= 13 ? 30 : k <= 22 ? 40 : 10;
    EXPECT_EQ(im.gray[k], expected) << "sector " << k;
  }
  // Nearest hit in sector 0: the rays at +-0.625 deg, 2 / cos(0.625 deg) m away.
  EXPECT_NEAR(im.distance_m[0], 2.0 / std::cos(deg_to_rad(0.625)), 1e-12);
  // Sector 4 (35..45 deg): nearest ray 35.625 deg on the east wall.
  EXPECT_NEAR(im.distance_m[4], 2.0 / std::cos(deg_to_rad(35.625)), 1e-12);
  // Off-centre: at (1, 3) sector 9 (north) sees the north wall 1 m away.
  cam.capture(w.visual_segments(), {1, 3}, im);
  EXPECT_EQ(im.gray[9], 30);
  EXPECT_NEAR(im.distance_m[9], 1.0 / std::cos(deg_to_rad(0.625)), 1e-12);
  EXPECT_EQ(im.gray[18], 40);
  EXPECT_NEAR(im.distance_m[18], 1.0 / std::cos(deg_to_rad(0.625)), 1e-12);
}

TEST(Camera, RasterEqualsBruteForceBitForBitInEveryScene) {
  RandomStream rng(11, "camera_test");
  for (const char* n : kShipped) {
    const Scene s = shipped(n);
    World w(s);
    const FreeSpace fs(s);
    for (const int rays : {s.sensors.camera_rays_per_sector, s.sensors.prox_rays_per_sector}) {  // 8 and 1
      Camera cam(rays);
      CameraImage a, b;
      int checked = 0;
      while (checked < 300) {
        const Vec2 p{rng.uniform(0, s.width_m), rng.uniform(0, s.height_m)};
        if (!fs.free(p)) continue;
        ++checked;
        cam.capture(w.visual_segments(), p, a);
        camera_brute_force(w.visual_segments(), p, rays, b);
        ASSERT_EQ(a.gray, b.gray) << n << " at " << p.x << ", " << p.y << ", " << rays << " rays";
        ASSERT_EQ(a.resource, b.resource) << n;
        ASSERT_EQ(0, std::memcmp(a.distance_m.data(), b.distance_m.data(), sizeof a.distance_m)) << n;
      }
    }
  }
}

// Both images cast together (Senses::read's), along a walk of small steps as in a run (the
// last order re-sorted) and at random jumps, against the brute force of each.
TEST(Camera, BothImagesCastTogetherEqualBruteForceBitForBit) {
  RandomStream rng(12, "camera_both_test");
  for (const char* n : kShipped) {
    const Scene s = shipped(n);
    World w(s);
    const FreeSpace fs(s);
    Camera map_cam(s.sensors.camera_rays_per_sector), prox_cam(s.sensors.prox_rays_per_sector);
    CameraImage a, b, ra, rb;
    Vec2 p{0, 0};
    int checked = 0;
    while (checked < 300) {
      const bool walk = checked % 50 != 0;
      const Vec2 q = walk ? Vec2{p.x + rng.uniform(-0.02, 0.02), p.y + rng.uniform(-0.02, 0.02)}
                          : Vec2{rng.uniform(0, s.width_m), rng.uniform(0, s.height_m)};
      if (!fs.free(q)) {
        if (walk) p = {rng.uniform(0, s.width_m), rng.uniform(0, s.height_m)};
        continue;
      }
      p = q;
      ++checked;
      Camera::capture_both(w.visual_segments(), p, map_cam, a, prox_cam, b);
      camera_brute_force(w.visual_segments(), p, s.sensors.camera_rays_per_sector, ra);
      camera_brute_force(w.visual_segments(), p, s.sensors.prox_rays_per_sector, rb);
      ASSERT_EQ(a.gray, ra.gray) << n << " at " << p.x << ", " << p.y;
      ASSERT_EQ(b.gray, rb.gray) << n << " at " << p.x << ", " << p.y;
      ASSERT_EQ(a.resource, ra.resource) << n;
      ASSERT_EQ(b.resource, rb.resource) << n;
      ASSERT_EQ(0, std::memcmp(a.distance_m.data(), ra.distance_m.data(), sizeof a.distance_m)) << n;
      ASSERT_EQ(0, std::memcmp(b.distance_m.data(), rb.distance_m.data(), sizeof b.distance_m)) << n;
    }
  }
}

// Senses::read casts the images, sorts the sonars' walls and computes Prox again only when the
// place, a segment, a wall or a gray of Prox's image changed: along reads that stay in place
// (turning), move, and remove or restore a resource in place, each read equals a fresh Senses's
// read, bit for bit.
TEST(Senses, ReadsKeptInPlaceEqualAFreshRead) {
  for (const char* n : kShipped) {
    const Scene s = shipped(n);
    Senses kept(s);
    kept.set_noise(false);
    RandomStream rng(13, std::string("senses_kept_test ") + n);
    World w(s);
    const FreeSpace fs(s);
    Vec2 p{s.start.x_m, s.start.y_m};
    for (int i = 0; i < 200; ++i) {
      const double u = rng.uniform(0, 1);
      if (u < 0.3) {  // a move
        const Vec2 q{p.x + rng.uniform(-0.05, 0.05), p.y + rng.uniform(-0.05, 0.05)};
        if (fs.free(q)) p = q;
      } else if (u < 0.4 && !w.resources().empty()) {  // a resource removed or restored in place
        const int r = static_cast<int>(rng.uniform(0, 1) * static_cast<double>(w.resources().size())) %
                      static_cast<int>(w.resources().size());
        w.set_removed(r, !w.resources()[static_cast<std::size_t>(r)].removed);
      }
      w.set_pose({p.x, p.y, rng.uniform(-kPi, kPi)});  // in place, another heading
      Perception a, b;
      kept.read(w, a);
      Senses fresh(s);
      fresh.set_noise(false);
      fresh.reset_odometry(w);
      fresh.read(w, b);
      ASSERT_EQ(kept.camera_image().gray, fresh.camera_image().gray) << n << " read " << i;
      ASSERT_EQ(kept.camera_image().resource, fresh.camera_image().resource) << n << " read " << i;
      ASSERT_EQ(0, std::memcmp(kept.camera_image().distance_m.data(), fresh.camera_image().distance_m.data(),
                               sizeof(double) * kCameraSectors))
          << n << " read " << i;
      ASSERT_EQ(0, std::memcmp(a.prox.data(), b.prox.data(), sizeof a.prox)) << n << " read " << i;
      ASSERT_EQ(0, std::memcmp(a.mprox.data(), b.mprox.data(), sizeof a.mprox)) << n << " read " << i;
      ASSERT_EQ(0, std::memcmp(a.sonar_m.data(), b.sonar_m.data(), sizeof a.sonar_m)) << n << " read " << i;
      ASSERT_EQ(a.camera_gray, b.camera_gray) << n << " read " << i;
    }
  }
}

TEST(Camera, AResourceAtACorridorsEndIsSeenThoughItsSideWallIsNearerAtTheSectorsEdge) {
  // The T-maze at ratio 1.5, from the junction (a position an animat passed on its way left,
  // session 9's trace): the right branch's E (3.74 m) fills most of sector 1 (5..15 deg), whose
  // far edge grazes the branch's top wall at 3.54 m. One ray per sector, at its centre, sees E;
  // the closest hit among 8 rays is the wall, and the two resources on the right never add.
  json j = json::parse(std::ifstream(std::string(ANIMAT_SOURCE_DIR) + "/scenes/exp3_tmaze_1.5.json"));
  j["start"] = {{"x_m", 3.07}, {"y_m", 3.02}, {"heading_deg", 90}};
  const int e = static_cast<int>(ResourceType::E), ep = static_cast<int>(ResourceType::Ep);
  auto read = [&](int rays) {
    j["sensors"] = {{"prox_rays_per_sector", rays}};
    World w(scene_of(j));
    Senses senses(w.scene());
    Perception p;
    senses.read(w, p);
    return p;
  };
  const Perception one = read(1), eight = read(8);
  EXPECT_GT(one.prox[e][1], 0.0);   // E, east
  EXPECT_GT(one.prox[ep][0], 0.0);  // E_P2, east
  EXPECT_EQ(eight.mprox[e], 0.0);   // E hidden behind the wall's nearer edge hit
  EXPECT_EQ(scene_of(json::parse(std::ifstream(std::string(ANIMAT_SOURCE_DIR) + "/scenes/exp3_tmaze_1.5.json")))
                .sensors.prox_rays_per_sector, 1);  // the default
}

TEST(Camera, EightRaysPerSectorDoNotMissAFarResource) {
  // A 12 m x 2 m hall; a 0.5 m E square 10.5 m away, at every lateral offset.
  json j = box_scene();
  j["arena"] = {{"width_m", 12}, {"height_m", 2}};
  j["walls"] = {{{"points", {{0, 0}, {12, 0}, {12, 2}, {0, 2}, {0, 0}}}, {"gray", 90}}};
  j["start"] = {{"x_m", 0.5}, {"y_m", 1}, {"heading_deg", 0}};
  j["sensors"] = {{"prox_rays_per_sector", 8}};
  for (double y = 0.3; y <= 1.7; y += 0.01) {
    j["resources"] = {{{"type", "E"}, {"centre_m", {11.0, y}}}};
    World w(scene_of(j));
    Senses senses(w.scene());
    Perception p;
    senses.read(w, p);
    EXPECT_GT(p.mprox[static_cast<int>(ResourceType::E)], 0.0) << "y " << y;
  }
  // One ray per sector (the default) does miss it at some offsets: 0.5 m at 10.5 m is 2.7 deg
  // of a 10 deg pixel, seen only when the pixel's centre falls on it.
  int missed = 0;
  for (double y = 0.3; y <= 1.7; y += 0.01) {
    j["resources"] = {{{"type", "E"}, {"centre_m", {11.0, y}}}};
    j["sensors"] = {{"prox_rays_per_sector", 1}};
    World w(scene_of(j));
    Senses senses(w.scene());
    Perception p;
    senses.read(w, p);
    missed += p.mprox[static_cast<int>(ResourceType::E)] == 0.0;
  }
  EXPECT_GT(missed, 0);
}

TEST(Camera, ProxWindowsWrapAroundTheRing) {
  // compute_prox against the 7-window's definition (sectors k-3..k+3 modulo 36, the longest run
  // over full sectors, capped at 1) on random patterns, most of them across sector 0, for every
  // normalisation 1..7.
  RandomStream rng(11, "prox");
  const int ep = static_cast<int>(ResourceType::Ep);
  for (int trial = 0; trial < 700; ++trial) {
    const int full = 1 + trial % 7;
    std::array<double, kCameraSectors> gray{};
    std::array<bool, kCameraSectors> on{};
    const int first = trial % 2 == 0 ? 30 + trial % 6 : static_cast<int>(rng.uniform(0.0, 36.0)) % 36;
    for (int k = 0; k < kCameraSectors; ++k) {
      const int j = (first + k) % kCameraSectors;
      on[j] = k < 10 && rng.uniform(0.0, 1.0) < 0.7;
      gray[j] = on[j] ? resource_gray(ResourceType::Ep) : 50.0;
    }
    Perception p;
    compute_prox(gray, full, p);
    double m = 0.0;
    for (int k = 0; k < kCameraSectors; ++k) {
      int best = 0, run = 0;
      for (int w7 = -3; w7 <= 3; ++w7) {
        run = on[(k + w7 + 36) % 36] ? run + 1 : 0;
        best = std::max(best, run);
      }
      const double want = best >= full ? 1.0 : static_cast<double>(best) / full;
      ASSERT_EQ(p.prox[ep][k], want) << "trial " << trial << " sector " << k << " full " << full;
      m = std::max(m, want);
    }
    EXPECT_EQ(p.mprox[ep], m);
  }
}

TEST(Camera, ProxAndUsableAt069And071Metres) {
  json j = box_scene();
  j["resources"] = {{{"type", "Ep"}, {"centre_m", {2.0, 2.0}}}};
  const Scene s = scene_of(j);
  auto read_at = [&](double x) {  // noiseless, east of the square, facing it
    World w(s);
    w.set_pose({x, 2.0, 0.0});
    Senses senses(s);
    senses.set_noise(false);
    Perception p;
    senses.read(w, p);
    return p;
  };
  for (double d : {0.69, 0.71}) {
    const Perception p = read_at(2.0 + d);
    const int ep = static_cast<int>(ResourceType::Ep);
    EXPECT_EQ(p.usable[ep], d < 0.70) << d;
    EXPECT_FALSE(p.usable[static_cast<int>(ResourceType::E)]);
    // The near face x = 1.75..2.25 is at 0.44 or 0.46 m; its corners at +-0.25 m.
    const double half = rad_to_deg(std::atan2(0.25, d - 0.25));
    const auto seen = sectors_covering(180.0 - half, 180.0 + half, s.sensors.camera_rays_per_sector);
    for (int k = 0; k < 36; ++k) EXPECT_EQ(p.camera_gray[k] == kGrayEp, seen[k]) << d << " sector " << k;
    const auto on = sectors_covering(180.0 - half, 180.0 + half, s.sensors.prox_rays_per_sector);
    // Prox: the longest run in the 7-window over prox_full_sectors (4), capped at 1 (the map's
    // image covers sectors 15..21, Prox's 16..20).
    const int full = s.sensors.prox_full_sectors;
    ASSERT_EQ(full, 4);  // the default
    for (int k = 0; k < 36; ++k) {
      int best = 0, run = 0;
      for (int w7 = -3; w7 <= 3; ++w7) {
        run = on[(k + w7 + 36) % 36] ? run + 1 : 0;
        best = std::max(best, run);
      }
      EXPECT_DOUBLE_EQ(p.prox[ep][k], std::min(1.0, best / 4.0)) << d << " sector " << k;
    }
    // One ray per sector: the sectors whose centres fall on the face, 16..20 at both distances
    // (half-angles 29.6 and 28.5 deg), five, over the four that make Prox 1. A is the distance test.
    EXPECT_DOUBLE_EQ(p.mprox[ep], 1.0) << d;
    EXPECT_DOUBLE_EQ(p.prox[ep][18], 1.0);
    EXPECT_DOUBLE_EQ(p.prox[ep][14], 0.5);   // window 11..17 holds sectors 16, 17
    EXPECT_DOUBLE_EQ(p.prox[ep][13], 0.25);  // window 10..16 holds sector 16 only
    EXPECT_DOUBLE_EQ(p.prox[ep][12], 0.0);
  }
  // Face on, the square centred on sector 18's centre covers an odd number of sector centres:
  // five (mProx 1) from 0.937 m in (half-angle 20 deg), three (0.75) out to 1.67 m, then one (0.25).
  const int ep = static_cast<int>(ResourceType::Ep);
  EXPECT_DOUBLE_EQ(read_at(2.65).mprox[ep], 1.0);
  EXPECT_DOUBLE_EQ(read_at(2.9).mprox[ep], 1.0);
  EXPECT_DOUBLE_EQ(read_at(3.0).mprox[ep], 0.75);
  EXPECT_DOUBLE_EQ(read_at(3.5).mprox[ep], 0.75);
  EXPECT_DOUBLE_EQ(read_at(3.8).mprox[ep], 0.25);
}

// ---------------------------------------------------------------- sonars

TEST(Sonar, DistancesMatchHandGeometry) {
  const Scene s = scene_of(box_scene());
  World w(s);
  w.set_pose({1.0, 2.0, 0.0});
  Senses senses(s);
  senses.set_noise(false);
  Perception p;
  senses.read(w, p);
  // Sonar k at k * 45 deg, nearest wall point inside its +-5 deg cone: straight at a wall,
  // the foot of the perpendicular; at 45 deg, the cone's edge nearer to that wall's normal.
  const double c40 = std::cos(deg_to_rad(40)), s50 = std::sin(deg_to_rad(50));
  const double expected[8] = {3.0, 2 / s50, 2.0, 1 / c40, 1.0, 1 / c40, 2.0, 2 / s50};
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(p.sonar_m[k], expected[k], 1e-12) << "sonar " << k;
  // Heading 90 deg rotates the sonars: sonar 0 now looks north (2 m), sonar 2 west (1 m).
  w.set_pose({1.0, 2.0, kPi / 2});
  senses.read(w, p);
  EXPECT_NEAR(p.sonar_m[0], 2.0, 1e-12);
  EXPECT_NEAR(p.sonar_m[2], 1.0, 1e-12);
  EXPECT_NEAR(p.sonar_m[6], 3.0, 1e-12);
  // Beyond the 5 m range the reading is the range; resources are not seen by sonars.
  json j = box_scene();
  j["arena"] = {{"width_m", 12}, {"height_m", 2}};
  j["walls"] = {{{"points", {{0, 0}, {12, 0}, {12, 2}, {0, 2}, {0, 0}}}, {"gray", 90}}};
  j["resources"] = {{{"type", "E"}, {"centre_m", {3.0, 1.0}}}};
  j["start"] = {{"x_m", 1}, {"y_m", 1}, {"heading_deg", 0}};
  const Scene h = scene_of(j);
  World wh(h);
  Senses sh(h);
  sh.set_noise(false);
  sh.read(wh, p);
  EXPECT_EQ(p.sonar_m[0], 5.0);
  EXPECT_NEAR(p.sonar_m[4], 1.0, 1e-6);
  EXPECT_GT(p.mprox[static_cast<int>(ResourceType::E)], 0.0);  // the camera does see it
}

// ---------------------------------------------------------------- noise

namespace {
struct Stats {
  double n = 0, sum = 0, sum2 = 0, lo = 1e300, hi = -1e300;
  void add(double v) { n += 1, sum += v, sum2 += v * v, lo = std::min(lo, v), hi = std::max(hi, v); }
  double mean() const { return sum / n; }
  double sd() const { return std::sqrt(sum2 / n - mean() * mean()); }
};
// Uniform in +-a: mean 0 (tolerance 4 standard errors), sd a / sqrt 3 (tolerance 3 %), every
// sample within the bound and the extremes within 1 % of it.
void expect_uniform(const Stats& s, double a, const char* what) {
  const double sd = a / std::sqrt(3.0);
  EXPECT_NEAR(s.mean(), 0.0, 4 * sd / std::sqrt(s.n)) << what;
  EXPECT_NEAR(s.sd(), sd, 0.03 * sd) << what;
  EXPECT_GE(s.lo, -a) << what;
  EXPECT_LE(s.hi, a) << what;
  EXPECT_LT(s.lo, -0.99 * a) << what;
  EXPECT_GT(s.hi, 0.99 * a) << what;
}
}  // namespace

TEST(Noise, EverySensorWithinItsBoundWithTheStatedSpread) {
  json jn = box_scene();
  jn["noise"] = {{"sonar_direction_deg", 5}};  // the axis error (the default since session 15)
  const Scene s = scene_of(jn);
  World w(s);
  w.set_pose({1.0, 2.0, 0.3});
  Senses senses(s);
  Perception p;
  Stats compass, sonar_dir, sonar_dist;
  for (int i = 0; i < 10000; ++i) {
    senses.read(w, p);
    compass.add(wrap_pi(p.compass_heading_rad - 0.3));
    for (int k = 0; k < 8; ++k) {
      const auto& ray = senses.sonar_rays()[k];
      sonar_dir.add(wrap_pi(ray.direction_rad - (0.3 + k * kPi / 4)));
      if (k == 0) sonar_dist.add(ray.measured_m - ray.true_m);
    }
  }
  expect_uniform(compass, deg_to_rad(10), "compass");
  expect_uniform(sonar_dir, deg_to_rad(5), "sonar direction");
  expect_uniform(sonar_dist, 0.10, "sonar distance");
  // Odometry: 10,000 reads of 0.04 m of straight travel each.
  json j = box_scene();
  j["arena"] = {{"width_m", 500}, {"height_m", 2}};
  j["walls"] = {{{"points", {{0, 0}, {500, 0}, {500, 2}, {0, 2}, {0, 0}}}, {"gray", 90}}};
  j["start"] = {{"x_m", 1}, {"y_m", 1}, {"heading_deg", 0}};
  const Scene h = scene_of(j);
  World wh(h);
  Senses so(h);
  Stats odo;
  for (int i = 0; i < 10000; ++i) {
    const double before = wh.distance_travelled_m();
    wh.step(0.1, {true, 0.0});
    so.read(wh, p);
    const double truth = wh.distance_travelled_m() - before;
    odo.add(p.odometry_distance_m / truth - 1.0);
  }
  expect_uniform(odo, 0.05, "odometry");
  // Noise off: the truth.
  senses.set_noise(false);
  senses.read(w, p);
  EXPECT_EQ(p.compass_heading_rad, 0.3);
  EXPECT_NEAR(p.sonar_m[0], 3.0 / std::cos(0.3 - deg_to_rad(5)), 1e-12);  // cone edge nearer the normal
}

namespace {
// Runs a world and senses for n steps under a fixed pseudo-random command sequence and
// returns the whole perception stream.
std::vector<Perception> stream(const Scene& s, std::uint64_t seed, int n) {
  World w(s);
  Senses senses(s, seed);
  RandomStream cmd(99, "commands");
  std::vector<Perception> out;
  Perception p;
  ReflexState rs;
  double heading = 0;
  for (int i = 0; i < n; ++i) {
    if (i % 60 == 0) heading = cmd.uniform(-kPi, kPi);
    senses.read(w, p);
    out.push_back(p);
    const auto r = avoidance_reflex(ReflexParams{}, p.sonar_m, p.compass_heading_rad, {true, heading}, rs);
    rs = r.next;
    w.step(0.05, r.command ? *r.command : MotorCommand{true, heading});
  }
  return out;
}
bool same_bits(const Perception& a, const Perception& b) {
  return std::memcmp(a.camera_gray.data(), b.camera_gray.data(), sizeof a.camera_gray) == 0 &&
         std::memcmp(a.prox.data(), b.prox.data(), sizeof a.prox) == 0 &&
         std::memcmp(a.mprox.data(), b.mprox.data(), sizeof a.mprox) == 0 && a.usable == b.usable &&
         std::memcmp(a.sonar_m.data(), b.sonar_m.data(), sizeof a.sonar_m) == 0 &&
         std::memcmp(&a.odometry_distance_m, &b.odometry_distance_m, sizeof(double)) == 0 &&
         std::memcmp(&a.compass_heading_rad, &b.compass_heading_rad, sizeof(double)) == 0 &&
         std::memcmp(&a.t_s, &b.t_s, sizeof(double)) == 0;
}
}  // namespace

TEST(Determinism, SameSceneAndSeedGiveTheSameSensorStreamBitForBit) {
  const Scene s = shipped("exp1");
  const auto a = stream(s, 5, 2000), b = stream(s, 5, 2000);
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(same_bits(a[i], b[i])) << "read " << i;
  const auto c = stream(s, 6, 50);
  int differ = 0;
  for (std::size_t i = 0; i < c.size(); ++i) differ += !same_bits(a[i], c[i]);
  EXPECT_GT(differ, 40);  // another seed, other noise
}

TEST(Determinism, OneSensorsNoiseDoesNotDependOnAnothers) {
  // Changing the sonar noise bounds changes the sonar readings but not the compass stream.
  const Scene a = scene_of(box_scene());
  json j = box_scene();
  j["noise"] = {{"sonar_direction_deg", 0}, {"sonar_distance_m", 0}};
  const Scene b = scene_of(j);
  World wa(a), wb(b);
  Senses sa(a), sb(b);
  Perception pa, pb;
  for (int i = 0; i < 100; ++i) {
    sa.read(wa, pa);
    sb.read(wb, pb);
    ASSERT_EQ(pa.compass_heading_rad, pb.compass_heading_rad);
    ASSERT_EQ(pa.odometry_distance_m, pb.odometry_distance_m);
  }
  EXPECT_NE(pa.sonar_m[0], pb.sonar_m[0]);
}

// ---------------------------------------------------------------- reflex

TEST(Reflex, UnitCases) {
  const ReflexParams rp;
  std::array<double, 8> open{};
  open.fill(3.0);
  EXPECT_FALSE(avoidance_reflex(rp, open, 0.0, {true, 1.0}).command);  // nothing near: no override
  // A wall ahead: sonar 0 at 0.25 m, the +-45 deg sonars at 0.35 m (0.25 sqrt 2).
  auto wall = open;
  wall[0] = 0.25;
  wall[1] = wall[7] = 0.35;
  EXPECT_FALSE(avoidance_reflex(rp, wall, 0.0, {false, 0.0}).command);  // standing still: never
  // Command straight on: the push (0.69 + 2 x 0.34 cos 45 deg = 1.18, backwards) beats the
  // command, the wanted direction is behind: turn left in place (capped at 90 deg, remembered).
  auto r = avoidance_reflex(rp, wall, 0.0, {true, 0.0});
  ASSERT_TRUE(r.command);
  EXPECT_FALSE(r.command->translate);  // sonar 0 below front_stop_m
  EXPECT_NEAR(r.command->heading_rad, kPi / 2, 1e-12);
  EXPECT_EQ(r.next.turn_side, 1);
  // Already turning right: keeps turning right.
  r = avoidance_reflex(rp, wall, 0.0, {true, 0.0}, ReflexState{-1});
  EXPECT_NEAR(r.command->heading_rad, -kPi / 2, 1e-12);
  EXPECT_EQ(r.next.turn_side, -1);
  // Allocentric: with the compass at 1 rad, the same turn asks for 1 + pi/2.
  r = avoidance_reflex(rp, wall, 1.0, {true, 1.0});
  EXPECT_NEAR(r.command->heading_rad, 1.0 + kPi / 2, 1e-12);
  // A wall 0.30 m on the left, command 45 deg to the left: pushed to go forward-right,
  // keeps moving. Push: 0.517 from sonar 2, 0.103 from sonars 1 and 3 (0.42 m).
  auto left = open;
  left[2] = 0.30;
  left[1] = left[3] = 0.42;
  r = avoidance_reflex(rp, left, 0.0, {true, kPi / 4});
  ASSERT_TRUE(r.command);
  EXPECT_TRUE(r.command->translate);
  const double c2 = (0.45 - 0.30) / (0.45 - 0.16), c1 = (0.45 - 0.42) / (0.45 - 0.16);
  const double dx = std::cos(kPi / 4), dy = std::sin(kPi / 4) - 2 * (c2 + 2 * c1 * std::sin(kPi / 4));
  EXPECT_NEAR(r.command->heading_rad, std::atan2(dy, dx), 1e-12);
  EXPECT_LT(r.command->heading_rad, 0.0);
  // Push and command cancel: slide along the wall, on the command's side.
  auto ahead = open;
  ahead[0] = 0.45 - 0.5 * (0.45 - 0.16);  // push 0.5: 1 - 2 x 0.5 = 0
  r = avoidance_reflex(rp, ahead, 0.0, {true, 0.0});
  EXPECT_NEAR(r.command->heading_rad, kPi / 2, 1e-12);  // a tie: the left
  r = avoidance_reflex(rp, ahead, 0.0, {true, 0.0}, ReflexState{-1});
  EXPECT_NEAR(r.command->heading_rad, -kPi / 2, 1e-12);
  // Nothing near, but the command points at an obstacle 0.46 m away on the right: head for
  // the open sonar direction nearest to the command instead (sonar 7, -45 deg).
  auto right = open;
  right[6] = 0.46;  // beyond the push, below command_clear_m
  r = avoidance_reflex(rp, right, 0.0, {true, -kPi / 2});
  ASSERT_TRUE(r.command);
  EXPECT_NEAR(r.command->heading_rad, -kPi / 4, 1e-12);
  EXPECT_TRUE(r.next.active);
  // Hysteresis (off by default; release_m = 1 m here): 0.7 m of room in the commanded
  // direction is enough not to override, but not to take back the control from an active
  // override.
  ReflexParams hy;
  hy.release_m = 1.0;
  right[6] = 0.7;
  EXPECT_FALSE(avoidance_reflex(hy, right, 0.0, {true, -kPi / 2}).command);
  EXPECT_FALSE(avoidance_reflex(rp, right, 0.0, {true, -kPi / 2}, ReflexState{0, true}).command);
  r = avoidance_reflex(hy, right, 0.0, {true, -kPi / 2}, ReflexState{0, true});
  ASSERT_TRUE(r.command);
  EXPECT_NEAR(r.command->heading_rad, -kPi / 4, 1e-12);
  right[6] = 1.2;
  EXPECT_FALSE(avoidance_reflex(hy, right, 0.0, {true, -kPi / 2}, ReflexState{0, true}).command);
}

namespace {
struct StuckStats {
  double max_contact_s = 0, min_travel_30s_m = 1e9;
  int overrides = 0;
};
// 10 simulated minutes in scene s: world and senses at 20 Hz, noise on, a uniformly random
// commanded heading held for a random time in [hold_min_s, hold_max_s], the reflex
// overriding it as the simulation does.
StuckStats drive(const Scene& s, const std::string& stream, double hold_min_s, double hold_max_s) {
  World w(s);
  Senses senses(s);
  RandomStream rng(2024, stream);
  Perception p;
  ReflexState rs;
  const FreeSpace inside(s, 0.05, 0.0);
  StuckStats st;
  double heading = s.start.heading_rad, next_change = 0;
  std::vector<double> travelled;  // distance at every second
  for (int i = 0; i < 12000; ++i) {
    if (w.time_s() >= next_change) {
      heading = rng.uniform(-kPi, kPi);
      next_change = w.time_s() + rng.uniform(hold_min_s, hold_max_s);
    }
    senses.read(w, p);
    const MotorCommand cmd{true, heading};
    const auto r = avoidance_reflex(ReflexParams{}, p.sonar_m, p.compass_heading_rad, cmd, rs);
    rs = r.next;
    st.overrides += r.command.has_value();
    w.step(0.05, r.command ? *r.command : cmd);
    st.max_contact_s = std::max(st.max_contact_s, w.contact_duration_s());
    if (i % 20 == 19) travelled.push_back(w.distance_travelled_m());
    EXPECT_TRUE(inside.free(w.position())) << s.name;  // never leaves the arena
  }
  for (std::size_t k = 30; k < travelled.size(); ++k)
    st.min_travel_30s_m = std::min(st.min_travel_30s_m, travelled[k] - travelled[k - 30]);
  return st;
}
}  // namespace

// Headings held 20 to 40 s: long enough for the animat to turn to any of them (18 s for a
// half turn at 10 deg/s), so an unobstructed animat always moves (over 4.5 m in every 30 s,
// measured in an open 200 m arena) and what is tested is the reflex against persistent
// commands into walls. Both criteria of the issue. Measured over 20 other seeds per scene
// (the default parameters): 146 of 160 runs meet both (2 exceed 5 s of contact, 12 move less
// than 0.5 m in some 30 s, hovering at a wall the command points into); with the optional
// hysteresis (ReflexParams::release_m = 1 m) 159 of 160.
TEST(Reflex, KeepsTheAnimatFromGettingStuckInEveryScene) {
  for (const char* n : kShipped) {
    const StuckStats st = drive(shipped(n), n, 20, 40);
    EXPECT_LE(st.max_contact_s, 5.0) << n;
    EXPECT_GE(st.min_travel_30s_m, 0.5) << n << ": moved only " << st.min_travel_30s_m << " m in some 30 s";
    EXPECT_GT(st.overrides, 0) << n;
    std::printf("%-16s headings held 20-40 s: max contact %.2f s, min travel in 30 s %.2f m, reflex in %d of 12000 steps\n",
                n, st.max_contact_s, st.min_travel_30s_m, st.overrides);
  }
}

// Headings changing every 1 to 10 s: contact only. With such commands the animat spends much
// of its time turning (10 deg/s), and even in open space some 30 s hold under 0.5 m of travel
// (0.37 m, measured), so the travel criterion would test the turning law, not the reflex.
// Measured over 20 other seeds per scene: all 160 runs stay under 5 s of contact.
TEST(Reflex, NeverPinsTheAnimatToAWallUnderFastChangingCommands) {
  for (const char* n : kShipped) {
    const StuckStats st = drive(shipped(n), std::string(n) + "/fast", 1, 10);
    EXPECT_LE(st.max_contact_s, 5.0) << n;
    std::printf("%-16s headings held 1-10 s: max contact %.2f s, min travel in 30 s %.2f m\n", n, st.max_contact_s,
                st.min_travel_30s_m);
  }
}

// ---------------------------------------------------------------- animat sense

TEST(SenseCommand, PrintsThePerceptionAsJson) {
  const auto dir = test::scratch_dir("sense");
  const std::string scene = std::string("'") + ANIMAT_SOURCE_DIR + "/scenes/exp1.json'";
  const auto r = test::run_animat("sense " + scene + " --pose 1.8,1.0,0 --noise off", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["camera"].size(), 36u);
  ASSERT_EQ(j["sonar"].size(), 8u);
  for (const char* t : {"E", "Ep", "DA"}) {
    ASSERT_EQ(j["prox"][t].size(), 36u);
    EXPECT_TRUE(j["mprox"][t].is_number());
    EXPECT_TRUE(j["usable"][t].is_boolean());
  }
  // E (at (1, 1), 0.8 m west) fills the sectors around 180 deg; not usable at 0.8 m.
  EXPECT_EQ(j["camera"][18].get<int>(), 255);
  EXPECT_FALSE(j["usable"]["E"].get<bool>());
  EXPECT_GT(j["mprox"]["E"].get<double>(), 0.5);
  EXPECT_EQ(j["mprox"]["Ep"].get<double>(), 0.0);
  EXPECT_NEAR(j["sonar"][4].get<double>(), 1.8, 1e-12);  // west wall, straight behind
  EXPECT_NEAR(j["sonar"][6].get<double>(), 1.0, 1e-12);  // south wall, to the right
  EXPECT_EQ(j["compass_deg"].get<double>(), 0.0);
  // Same as the library at that pose.
  const Scene s = shipped("exp1");
  World w(s);
  w.set_pose({1.8, 1.0, 0});
  Senses senses(s);
  senses.set_noise(false);
  Perception p;
  senses.read(w, p);
  for (int k = 0; k < 36; ++k) EXPECT_EQ(j["camera"][k].get<double>(), p.camera_gray[k]);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(j["sonar"][k].get<double>(), p.sonar_m[k]);
  // With noise: deterministic for a seed, different for another.
  const auto a = test::run_animat("sense " + scene + " --pose 1.8,1.0,30", dir);
  const auto b = test::run_animat("sense " + scene + " --pose 1.8,1.0,30", dir);
  const auto c = test::run_animat("sense " + scene + " --pose 1.8,1.0,30 --seed 9", dir);
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
}

TEST(SenseCommand, BadArgumentsAreOneLineErrors) {
  const auto dir = test::scratch_dir("sense_bad");
  const std::string scene = std::string("'") + ANIMAT_SOURCE_DIR + "/scenes/exp1.json'";
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {"--pose 1,2", "--pose: expected X,Y,HEADING_DEG"},
           {"--pose 1,2,x", "--pose: expected X,Y,HEADING_DEG"},
           {"--pose 3,3.05,0", "--pose: the animat's 0.3 m disc at (3, 3.05) overlaps walls[9]"},
           {"--pose 9,1,0", "--pose: the animat's disc at (9, 1) is not inside the arena"},
           {"--pose 3.5,4.5,0", "--pose: (3.5,4.5,0) is not in the free space reachable from the scene's start"},
           {"--pose 1,1.5,0 --noise maybe", "--noise: expected on or off"},
           {"--pose 1,1.5,0 --phase later", "--phase: expected mapping or test, got 'later'"},
       }) {
    const auto r = test::run_animat("sense " + scene + " " + c.args, dir);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_EQ(test::count_lines(r.err), 1) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(r.out, "") << c.args;
  }
}
