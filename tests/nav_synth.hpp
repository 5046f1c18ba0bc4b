// A small synthetic world for the navigation tests and benchmark: gray wall segments, resource
// squares, a disc animat with noisy odometry (+-5 %), compass (+-10 deg) and sonars
// (+-5 deg, +-0.10 m, 5 m range), producing animat::Perception exactly as the senses do
// (camera sector k = allocentric k * 10 deg, sonar k at measured heading + k * 45 deg). It lets
// src/nav be tested without the Box2D world; ground truth stays on this side.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "animat/perception.hpp"

namespace animat::synth {

constexpr double kPi = std::numbers::pi;

struct Seg {
  double x0, y0, x1, y1, gray;
};

struct Resource {
  ResourceType type;
  double x, y;
  bool present = true;
};

inline double resource_gray(ResourceType t) {
  return t == ResourceType::E ? 255.0 : t == ResourceType::Ep ? 127.0 : 31.0;
}

struct World {
  std::vector<Seg> walls;
  std::vector<Resource> resources;
  double x = 0, y = 0, heading = 0;  // ground truth
  double t = 0;
  bool noise = true;
  std::mt19937_64 rng{1};
  double radius_m = 0.15, speed_mps = 0.4, turn_rad_per_s = kPi / 2;

  void box(double x0, double y0, double x1, double y1, double gray) {
    walls.push_back({x0, y0, x1, y0, gray});
    walls.push_back({x1, y0, x1, y1, gray});
    walls.push_back({x1, y1, x0, y1, gray});
    walls.push_back({x0, y1, x0, y0, gray});
  }

  std::vector<Seg> all_segments() const {
    std::vector<Seg> s = walls;
    for (const Resource& r : resources)
      if (r.present) {
        const double h = 0.25, g = resource_gray(r.type);
        s.push_back({r.x - h, r.y - h, r.x + h, r.y - h, g});
        s.push_back({r.x + h, r.y - h, r.x + h, r.y + h, g});
        s.push_back({r.x + h, r.y + h, r.x - h, r.y + h, g});
        s.push_back({r.x - h, r.y + h, r.x - h, r.y - h, g});
      }
    return s;
  }

  // Nearest hit along a ray from (px, py): distance and gray (inf, -1 if none).
  static std::pair<double, double> cast(const std::vector<Seg>& segs, double px, double py, double dir) {
    const double dx = std::cos(dir), dy = std::sin(dir);
    double best = 1e9, gray = -1;
    for (const Seg& s : segs) {
      const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
      const double den = dx * ey - dy * ex;
      if (std::abs(den) < 1e-12) continue;
      const double wx = s.x0 - px, wy = s.y0 - py;
      const double t = (wx * ey - wy * ex) / den, u = (wx * dy - wy * dx) / den;
      if (t > 1e-9 && u >= 0 && u <= 1 && t < best) best = t, gray = s.gray;
    }
    return {best, gray};
  }

  static double seg_distance(const Seg& s, double px, double py) {
    const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
    const double l2 = ex * ex + ey * ey;
    const double u = std::clamp(((px - s.x0) * ex + (py - s.y0) * ey) / l2, 0.0, 1.0);
    return std::hypot(s.x0 + u * ex - px, s.y0 + u * ey - py);
  }

  bool free_at(double px, double py, double clearance) const {
    for (const Seg& s : walls)
      if (seg_distance(s, px, py) < clearance) return false;
    return true;
  }

  double uni(double a) { return noise ? std::uniform_real_distribution<double>(-a, a)(rng) : 0.0; }

  // Sense after moving; `moved_m` is the true distance travelled since the previous read.
  Perception sense(double moved_m) {
    Perception p;
    p.t_s = t;
    const auto segs = all_segments();
    for (int k = 0; k < kCameraSectors; ++k) {
      double best = 1e9, gray = 0;
      for (int r = -2; r <= 2; ++r) {  // five rays per 10 deg sector
        const auto [d, g] = cast(segs, x, y, (k + r * 0.2) * kPi / 18);
        if (d < best) best = d, gray = g;
      }
      p.camera_gray[static_cast<std::size_t>(k)] = gray;
    }
    for (const Resource& r : resources) {
      if (!r.present) continue;
      const auto ti = static_cast<std::size_t>(r.type);
      const double g = resource_gray(r.type);
      for (int k = 0; k < kCameraSectors; ++k) {
        int run = 0, best_run = 0;
        for (int j = -3; j <= 3; ++j) {
          const int s = ((k + j) % kCameraSectors + kCameraSectors) % kCameraSectors;
          run = p.camera_gray[static_cast<std::size_t>(s)] == g ? run + 1 : 0;
          best_run = std::max(best_run, run);
        }
        p.prox[ti][static_cast<std::size_t>(k)] = std::max(p.prox[ti][static_cast<std::size_t>(k)], best_run / 7.0);
      }
      p.mprox[ti] = *std::max_element(p.prox[ti].begin(), p.prox[ti].end());
      p.usable[ti] = p.usable[ti] || std::hypot(r.x - x, r.y - y) < 0.70;
      if (p.usable[ti]) p.mprox[ti] = 1.0;
    }
    p.compass_heading_rad = heading + uni(10 * kPi / 180);
    for (int k = 0; k < kSonars; ++k) {
      const double dir = p.compass_heading_rad + k * kPi / 4 + uni(5 * kPi / 180);
      const double d = cast(segs, x, y, dir).first + uni(0.10);
      p.sonar_m[static_cast<std::size_t>(k)] = std::clamp(d, 0.0, 5.0);
    }
    p.odometry_distance_m = moved_m * (1.0 + uni(0.05));
    return p;
  }

  // One step of dt toward the commanded allocentric heading; returns the distance moved.
  double step(double cmd_heading, double dt) {
    double dh = std::remainder(cmd_heading - heading, 2 * kPi);
    const double max_turn = turn_rad_per_s * dt;
    dh = std::clamp(dh, -max_turn, max_turn);
    heading = std::remainder(heading + dh, 2 * kPi);
    const double step = speed_mps * dt;
    const double nx = x + step * std::cos(heading), ny = y + step * std::sin(heading);
    t += dt;
    for (const Seg& s : walls) {  // blocked by a wall it would get closer to than its radius
      const double dn = seg_distance(s, nx, ny);
      if (dn < radius_m + 0.02 && dn < seg_distance(s, x, y)) return 0.0;
    }
    x = nx, y = ny;
    return step;
  }

  // Ground-truth free distance for the disc along a direction (for the test driver's reflex).
  double clearance(double dir) const {
    const double ray = cast(walls, x, y, dir).first;
    double d = 0.0;
    while (d < std::min(ray, 2.0) && free_at(x + (d + 0.05) * std::cos(dir), y + (d + 0.05) * std::sin(dir), radius_m + 0.03)) d += 0.05;
    return d;
  }
};

// Direction of the vector sum of the channels of v above half its maximum (the ventral readout's
// shape), or nan if v is all zero.
inline double readout(const std::array<double, kCameraSectors>& v) {
  const double mx = *std::max_element(v.begin(), v.end());
  if (mx <= 0) return std::nan("");
  double sx = 0, sy = 0;
  for (int k = 0; k < kCameraSectors; ++k)
    if (v[static_cast<std::size_t>(k)] >= 0.5 * mx) {
      sx += v[static_cast<std::size_t>(k)] * std::cos(k * kPi / 18);
      sy += v[static_cast<std::size_t>(k)] * std::sin(k * kPi / 18);
    }
  return std::atan2(sy, sx);
}

// The 7 m x 9 m test arena: outer walls in four grays, a central block (a loop around it) and a
// few landmark segments; E and Ep in opposite corners, not visible from each other's vicinity.
inline World arena(uint64_t seed) {
  World w;
  w.rng.seed(seed);
  w.walls.push_back({0, 0, 7, 0, 60});
  w.walls.push_back({7, 0, 7, 9, 100});
  w.walls.push_back({7, 9, 0, 9, 160});
  w.walls.push_back({0, 9, 0, 0, 210});
  w.box(2.5, 3.0, 4.5, 6.0, 90);   // central block
  w.walls.push_back({0, 6.5, 1.5, 6.5, 180});  // partial wall near the top left
  w.walls.push_back({5.5, 2.5, 7, 2.5, 140});  // partial wall near the bottom right
  w.walls.push_back({3.2, 8.95, 3.8, 8.95, 20});  // landmark just off the top wall
  w.resources.push_back({ResourceType::E, 1.0, 8.0});
  w.resources.push_back({ResourceType::Ep, 6.2, 0.8});
  w.x = 1.0, w.y = 1.0, w.heading = 0.0;
  return w;
}

}  // namespace animat::synth
