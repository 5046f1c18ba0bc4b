// The animat's senses (paper, "The animat"; MODEL.md §4): what it perceives of the world,
// written into an animat::Perception. Only ground truth goes in; only the Perception (and,
// for the renderer, the last sonar rays) comes out.
//
// Camera. Omnidirectional, world-stabilised: sector k covers allocentric directions
// [k*10 - 5, k*10 + 5) deg and reads the gray of the nearest segment in that sector (walls and
// the sides of present resources; no lighting, no noise: the paper's camera has "direct access
// to the colour"). The camera is modelled in the allocentric frame directly, as the paper's BG
// uses its 36 sectors as the ventral loop's 36 allocentric directions; the compass error
// affects only the compass reading (and what navigation integrates from it).
// "Nearest segment in the sector" is computed with `rays_per_sector` rays (default 8, i.e. one
// ray every 1.25 deg, the first 0.625 deg inside the sector's edge): a sector takes the gray of
// the closest hit among its rays. A 0.5 m face subtends 2 atan(0.25 / d), more than 1.25 deg
// up to d = 22.9 m, so no resource in any of our arenas (diagonals under 12 m) falls between
// two rays; 5 rays per sector would be the minimum for 12 m (2.39 deg).
// The rays are cast exactly: each segment is projected to the range of ray indices it spans
// (two polynomial atan2 to 1.2e-5 rad, the range widened by two rays: a superset), and only those
// rays are intersected with it, keeping the nearest hit per ray; segments are cast nearest
// first, and a ray already nearer than a segment skips it.
// The result is identical, bit for bit, to intersecting every ray with every segment
// (camera_brute_force below, used by the tests), at a fraction of the cost.
//
// Prox(res)_k: the longest run of contiguous sectors showing the resource's gray inside the
// 7-sector window centred on k (circular), divided by 7, so Prox = 1 when the resource fills
// the whole 70 deg window (a 0.5 m square fills 54 to 58 deg at 0.70 m, hence touches 6 or 7
// sectors). mProx(res) = max_k Prox_k. A(res) = 1 when a present resource of that type has
// its centre within 0.70 m of the animat's centre with no wall between (World::usable_resource):
// MODEL.md pins A by distance; the paper's "mProx = 1" is the same condition to a sector.
//
// Sonars. Sonar i points at true heading + i * 45 deg and measures the distance from the
// animat's centre to the nearest wall inside its cone of +-5 deg about that axis (the paper's
// "directional incertitude of +-5 deg": an echo comes from somewhere in the beam, and the
// nearest one wins, as with a real sonar; computed exactly by clipping each wall to the
// cone), plus an error uniform in +-0.10 m, clamped to [0, range]; nothing within the 5 m
// range reads exactly 5 m. Resources are zones: sonars do not see them. An optional extra
// random error of the axis (noise.sonar_direction_deg) is 0 by default. The paper's "+-"
// errors are read as uniform within the bound.
// Odometry. The true path length since the previous read times (1 + e), e uniform in +-5 %.
// Compass. The true heading plus an error uniform in +-10 deg, wrapped to (-pi, pi].
// Random streams: one per sensor ("sonar", "odometry", "compass"), seeded from (seed, name)
// (core/random_stream.hpp), each drawing a fixed number of values per read, so one sensor's
// noise never depends on another's or on the geometry. With noise off nothing is drawn.
#pragma once
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "animat/perception.hpp"
#include "core/random_stream.hpp"
#include "world/world.hpp"

namespace animat {

// Camera image: per sector the gray (0 when no segment is hit), the distance of the nearest
// hit (infinity when none), and the resource hit (-1 for a wall or nothing).
struct CameraImage {
  std::array<int, kCameraSectors> gray{};
  std::array<double, kCameraSectors> distance_m{};
  std::array<int, kCameraSectors> resource{};
};

// Exact ray cast of the camera at `p`; `rays_per_sector` >= 1.
class Camera {
 public:
  explicit Camera(int rays_per_sector = 8);
  void capture(const std::vector<world::VisualSegment>& segments, world::Vec2 p, CameraImage& out);
  int rays_per_sector() const { return n_; }
  double ray_angle_rad(int r) const;  // allocentric angle of ray r (sector r / n)

 private:
  int n_;
  std::vector<world::Vec2> dirs_;
  std::vector<double> t_;
  std::vector<int> seg_;
  std::vector<std::pair<double, int>> order_;  // (distance, segment) of the segments to cast
};

// The same image by intersecting every ray with every segment (reference for the tests).
void camera_brute_force(const std::vector<world::VisualSegment>& segments, world::Vec2 p, int rays_per_sector,
                        CameraImage& out);

// Prox, mProx of every resource type from a camera image (see the design note).
void compute_prox(const std::array<double, kCameraSectors>& camera_gray, Perception& out);

// Distance from o along direction angle_rad to the nearest wall, or range_m if none within.
double cast_walls(const std::vector<world::Wall>& walls, world::Vec2 o, double angle_rad, double range_m);
// Distance from o to the nearest wall point inside the cone axis_rad +- half_angle_rad, or
// range_m if none within (a ray when half_angle_rad is 0).
double cast_cone(const std::vector<world::Wall>& walls, world::Vec2 o, double axis_rad, double half_angle_rad,
                 double range_m);

// One sonar's ray of the last read, for the renderer (ground truth plus what was measured).
struct SonarRay {
  world::Vec2 origin;
  double direction_rad = 0;  // true direction of the ray (with its direction error)
  double true_m = 0;         // true distance along it (capped at the range)
  double measured_m = 0;     // the reading
};

class Senses {
 public:
  // Streams seeded from the scene's seed; `seed` overrides it (runs of an experiment).
  explicit Senses(const world::Scene& scene);
  Senses(const world::Scene& scene, std::uint64_t seed);

  // Reads every sensor at the world's current state. Advances the noise streams.
  void read(const world::World& world, Perception& out);

  void set_noise(bool enabled) { noise_ = enabled; }
  bool noise() const { return noise_; }
  // Starts odometry from the world's current travelled distance (after set_pose etc.).
  void reset_odometry(const world::World& world) { last_distance_m_ = world.distance_travelled_m(); }

  const CameraImage& camera_image() const { return image_; }
  const std::array<SonarRay, kSonars>& sonar_rays() const { return sonar_rays_; }

 private:
  world::NoiseParams noise_params_;
  world::SensorParams sensor_params_;
  bool noise_;
  Camera camera_;
  RandomStream sonar_rng_, odometry_rng_, compass_rng_;
  double last_distance_m_ = 0.0;
  CameraImage image_;
  std::array<SonarRay, kSonars> sonar_rays_{};
  // Sonar cones: the half angle's sine and cosine, and the walls within range of this read,
  // nearest first (distance, index), so that each sonar stops at the first wall beyond its echo.
  double sonar_half_angle_rad_, sonar_sin_, sonar_cos_;
  std::vector<std::pair<double, int>> walls_near_;
  void sort_walls(const std::vector<world::Wall>& walls, world::Vec2 p, double range_m);
  double sonar_truth(const std::vector<world::Wall>& walls, world::Vec2 p, double axis_rad, double range_m) const;
};

}  // namespace animat
