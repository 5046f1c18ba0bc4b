// Where the position estimate has been (map frame): a grid of 0.2 m cells over +-40 m around the
// map's origin, each cell marked once a position within the radius passed over its centre.
// Expl's local novelty skips marked points (NavParams::expl_visited_m): a node is created only
// where no node within match_radius_m matches the perception, so a point between two nodes
// 1.2 m apart stayed novel however often the animat stood on it (src/sim/README.md, "No trap").
// Run-time memory only: not part of the saved map. Points off the grid are never marked.
#pragma once
#include <cmath>
#include <cstddef>
#include <vector>

namespace animat::nav {

class VisitedGrid {
 public:
  static constexpr double kCellM = 0.2;
  static constexpr int kCells = 400;  // per side: +-40 m

  // Marks every cell whose centre lies within radius_m of (x_m, y_m).
  void mark(double x_m, double y_m, double radius_m) {
    if (cells_.empty()) cells_.assign(static_cast<std::size_t>(kCells) * kCells, 0);
    const int reach = static_cast<int>(std::ceil(radius_m / kCellM));
    const int cx = cell(x_m), cy = cell(y_m);
    for (int j = cy - reach; j <= cy + reach; ++j)
      for (int i = cx - reach; i <= cx + reach; ++i) {
        if (i < 0 || j < 0 || i >= kCells || j >= kCells) continue;
        if (std::hypot(centre(i) - x_m, centre(j) - y_m) <= radius_m) cells_[index(i, j)] = 1;
      }
  }
  bool marked(double x_m, double y_m) const {
    if (cells_.empty()) return false;
    const int i = cell(x_m), j = cell(y_m);
    return i >= 0 && j >= 0 && i < kCells && j < kCells && cells_[index(i, j)] != 0;
  }
  void clear() { cells_.clear(); }

 private:
  static int cell(double v) { return static_cast<int>(std::floor(v / kCellM)) + kCells / 2; }
  static double centre(int i) { return (i - kCells / 2 + 0.5) * kCellM; }
  static std::size_t index(int i, int j) { return static_cast<std::size_t>(j) * kCells + static_cast<std::size_t>(i); }
  std::vector<unsigned char> cells_;
};

}  // namespace animat::nav
