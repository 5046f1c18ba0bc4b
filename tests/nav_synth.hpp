// A small synthetic world for the navigation tests and benchmark: gray wall segments, resource
// squares (zones: seen by the camera, not by the sonars, no collision, as in src/world), a disc animat with noisy odometry (+-5 %), compass (+-10 deg) and sonars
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
#include "core/angles.hpp"

namespace animat::synth {

using animat::kPi;  // core/angles.hpp: one pi for the code and its tests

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
  double odometry_scale = 1.0, compass_bias_rad = 0.0;  // systematic errors (stress cases)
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
    p.compass_heading_rad = heading + compass_bias_rad + uni(10 * kPi / 180);
    for (int k = 0; k < kSonars; ++k) {
      const double dir = p.compass_heading_rad + k * kPi / 4 + uni(5 * kPi / 180);
      const double d = cast(walls, x, y, dir).first + uni(0.10);  // resources are zones: no echo
      p.sonar_m[static_cast<std::size_t>(k)] = std::clamp(d, 0.0, 5.0);
    }
    p.odometry_distance_m = moved_m * odometry_scale * (1.0 + uni(0.05));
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

// Direction of the largest component (nan if all zero).
inline double peak(const std::array<double, kCameraSectors>& v) {
  const auto it = std::max_element(v.begin(), v.end());
  if (*it <= 0) return std::nan("");
  return static_cast<double>(it - v.begin()) * kPi / 18;
}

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


// Ground-truth shortest paths for the disc: 8-connected Dijkstra on a grid of free cells.
struct GridPaths {
  double cell = 0.1, x0 = 0, y0 = 0;
  int nx = 0, ny = 0;
  std::vector<char> free;
  GridPaths(const World& w, double width_m, double height_m, double clearance_m, double cell_m = 0.1)
      : cell(cell_m) {
    nx = static_cast<int>(width_m / cell) + 1, ny = static_cast<int>(height_m / cell) + 1;
    free.assign(static_cast<std::size_t>(nx * ny), 0);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) free[idx(i, j)] = w.free_at(i * cell, j * cell, clearance_m);
  }
  std::size_t idx(int i, int j) const { return static_cast<std::size_t>(j * nx + i); }
  std::pair<int, int> cell_of(double x, double y) const {
    return {std::clamp(static_cast<int>(std::lround(x / cell)), 0, nx - 1), std::clamp(static_cast<int>(std::lround(y / cell)), 0, ny - 1)};
  }
  // Distance field (m) to the free cell nearest (gx, gy).
  std::vector<double> field(double gx, double gy) const {
    std::vector<double> d(free.size(), 1e18);
    auto [ci, cj] = cell_of(gx, gy);
    using Item = std::pair<double, int>;
    std::vector<Item> heap;
    auto push = [&](double v, int k) { heap.push_back({-v, k}); std::push_heap(heap.begin(), heap.end()); };
    d[idx(ci, cj)] = 0;
    push(0, static_cast<int>(idx(ci, cj)));
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end());
      auto [nv, k] = heap.back();
      heap.pop_back();
      const double v = -nv;
      if (v > d[static_cast<std::size_t>(k)]) continue;
      const int i = k % nx, j = k / nx;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx || b >= ny || !free[idx(a, b)]) continue;
          if (di != 0 && dj != 0 && (!free[idx(i + di, j)] || !free[idx(i, j + dj)])) continue;
          const double nvv = v + cell * std::hypot(di, dj);
          if (nvv < d[idx(a, b)]) d[idx(a, b)] = nvv, push(nvv, static_cast<int>(idx(a, b)));
        }
    }
    return d;
  }
  double at(const std::vector<double>& d, double x, double y) const {
    auto [i, j] = cell_of(x, y);
    return d[idx(i, j)];
  }
  bool free_point(double x, double y) const {
    const int i = static_cast<int>(std::lround(x / cell)), j = static_cast<int>(std::lround(y / cell));
    return i >= 0 && j >= 0 && i < nx && j < ny && free[idx(i, j)];
  }
  bool visible(double x0, double y0, double x1, double y1) const {
    const double len = std::hypot(x1 - x0, y1 - y0);
    for (double r = 0; r <= len; r += 0.5 * cell)
      if (!free_point(x0 + (x1 - x0) * r / len, y0 + (y1 - y0) * r / len)) return false;
    return true;
  }
  // Euclidean shortest-path direction from (x, y): follow the grid field's descent up to
  // `ahead_m`, then aim at the farthest point of that path in straight line of sight (string
  // pulling removes the 45 deg bias of the 8-connected grid). nan if unreachable.
  double direction(const std::vector<double>& d, double x, double y, double ahead_m) const {
    auto [i, j] = cell_of(x, y);
    if (d[idx(i, j)] >= 1e17) return std::nan("");
    std::vector<std::pair<int, int>> path;
    double travelled = 0;
    while (travelled < ahead_m && d[idx(i, j)] > 0) {
      int bi = i, bj = j;
      double best_slope = 0;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= nx || b >= ny || (di == 0 && dj == 0)) continue;
          const double slope = (d[idx(i, j)] - d[idx(a, b)]) / std::hypot(di, dj);
          if (slope > best_slope) best_slope = slope, bi = a, bj = b;
        }
      if (bi == i && bj == j) break;
      travelled += cell * std::hypot(bi - i, bj - j);
      i = bi, j = bj;
      path.push_back({i, j});
    }
    if (path.empty()) return std::nan("");
    auto target = path.front();
    for (auto it = path.rbegin(); it != path.rend(); ++it)
      if (visible(x, y, it->first * cell, it->second * cell)) {
        target = *it;
        break;
      }
    return std::atan2(target.second * cell - y, target.first * cell - x);
  }
};

}  // namespace animat::synth
