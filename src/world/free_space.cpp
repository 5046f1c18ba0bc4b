#include "world/free_space.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace animat::world {

FreeSpace::FreeSpace(const Scene& s, double cell_m, double clearance_m, const std::vector<Disc>& forbidden)
    : cell_(cell_m),
      nx_(static_cast<int>(std::ceil(s.width_m / cell_m))),
      ny_(static_cast<int>(std::ceil(s.height_m / cell_m))),
      free_(static_cast<std::size_t>(nx_ * ny_), 0) {
  const double clear = clearance_m >= 0 ? clearance_m : s.body.radius_m + 0.01;
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const Vec2 c = centre(i, j);
      bool ok = c.x >= clear && c.y >= clear && c.x <= s.width_m - clear && c.y <= s.height_m - clear;
      for (const auto& w : s.walls) ok = ok && point_segment_distance(c, w.a, w.b) >= clear;
      for (const auto& d : forbidden) ok = ok && norm(c - d.centre) >= d.radius_m;
      free_[static_cast<std::size_t>(j * nx_ + i)] = ok;
    }
}

int FreeSpace::index_of(Vec2 p) const {
  const int i = std::clamp(static_cast<int>(std::floor(p.x / cell_)), 0, nx_ - 1);
  const int j = std::clamp(static_cast<int>(std::floor(p.y / cell_)), 0, ny_ - 1);
  return j * nx_ + i;
}

std::vector<double> FreeSpace::distances_from(Vec2 from) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> d(free_.size(), kInf);
  const int s = index_of(from);
  if (!free(s)) return d;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  d[static_cast<std::size_t>(s)] = 0;
  q.push({0, s});
  const double diag = std::sqrt(2.0) * cell_;
  while (!q.empty()) {
    const auto [dist, idx] = q.top();
    q.pop();
    if (dist > d[static_cast<std::size_t>(idx)]) continue;
    const int i = idx % nx_, j = idx / nx_;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        if (!di && !dj) continue;
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
        const int n = b * nx_ + a;
        if (!free(n)) continue;
        // A diagonal step needs both side cells free (no corner cutting).
        if (di && dj && (!free(j * nx_ + a) || !free(b * nx_ + i))) continue;
        const double nd = dist + (di && dj ? diag : cell_);
        if (nd < d[static_cast<std::size_t>(n)]) {
          d[static_cast<std::size_t>(n)] = nd;
          q.push({nd, n});
        }
      }
  }
  return d;
}

}  // namespace animat::world
