#include "sim/paths.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "world/world.hpp"

namespace animat::sim {

using world::Vec2;

std::vector<Vec2> shortest_path(const world::FreeSpace& space, Vec2 from, Vec2 to, double radius_m) {
  const std::vector<double> dist = space.distances_from(from);
  int goal = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < space.cells(); ++i)
    if (dist[i] < best && world::norm(space.centre_of(i) - to) <= radius_m) best = dist[i], goal = i;
  if (goal < 0) return {};
  std::vector<Vec2> out{space.centre_of(goal)};
  const int nx = space.nx(), ny = space.ny();
  for (int cur = goal; dist[cur] > 0;) {
    int next = cur;
    const int cx = cur % nx, cy = cur / nx;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if ((!dx && !dy) || x < 0 || y < 0 || x >= nx || y >= ny) continue;
        const int j = y * nx + x;
        if (dist[j] < dist[next]) next = j;
      }
    if (next == cur) break;  // the start cell (distance 0) or a plateau
    cur = next;
    out.push_back(space.centre_of(cur));
  }
  out.back() = from;
  std::reverse(out.begin(), out.end());
  return out;
}

double path_length(const std::vector<Vec2>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += world::norm(p[i] - p[i - 1]);
  return l;
}

double drive_along(const world::Scene& scene, world::Phase phase, const std::vector<Vec2>& path, Vec2 goal,
                   double radius_m, double tick_s, double max_s) {
  if (path.empty()) return -1;
  world::World w(scene, phase);
  const double lookahead_m = 0.3;
  std::size_t k = 0;  // the path point nearest the animat, searched a little ahead only
  while (w.time_s() < max_s) {
    const Vec2 p = w.position();
    if (world::norm(p - goal) < radius_m) return w.time_s();
    const std::size_t end = std::min(path.size(), k + 40);
    for (std::size_t j = k; j < end; ++j)
      if (world::norm(path[j] - p) < world::norm(path[k] - p)) k = j;
    std::size_t t = k;
    while (t + 1 < path.size() && world::norm(path[t] - p) < lookahead_m) ++t;
    const Vec2 d = path[t] - p;
    w.step(tick_s, {true, std::atan2(d.y, d.x), true});
  }
  return -1;
}

}  // namespace animat::sim
