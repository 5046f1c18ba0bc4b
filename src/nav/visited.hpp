// Where the position estimate has been (map frame): a grid of 0.2 m cells over +-40 m around the
// map's origin, each cell marked once a position within the radius passed over its centre.
// Expl's local novelty skips marked points (NavParams::expl_visited_m): a node is created only
// where no node within match_radius_m matches the perception, so a point between two nodes
// 1.2 m apart stayed novel however often the animat stood on it (src/sim/README.md, "No trap").
// Part of the map (TopoMap::visited, saved with it from map format version 2): a test that starts
// from a map built beforehand knows where the mapping run has been, as a run that built its map
// itself does (src/sim/README.md, "No trap", session 10). Points off the grid are never marked.
#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace animat::nav {

class VisitedGrid {
 public:
  static constexpr double kCellM = 0.2;
  static constexpr int kCells = 400;  // per side: +-40 m

  // Marks every cell whose centre lies within radius_m of (x_m, y_m): hypot(dx, dy) <= radius_m.
  // A cell already marked is skipped before its distance: the estimate moves a few cm per
  // update, so nearly every cell in reach was marked by the updates before. The hypot is called
  // only where the squared distance is within 1e-9 of the squared radius: the squares are
  // rounded by a few 1e-16 and hypot by less than an ulp, so beyond that band both sides agree.
  // A call with the last call's position and radius (bits) marks nothing: that call marked
  // every cell within reach, and the others fail the same test again. It returns at once
  // (the estimate stands still while the body turns on the spot); clear() forgets the call.
  void mark(double x_m, double y_m, double radius_m) {
    const std::array<double, 3> call{x_m, y_m, radius_m};
    if (std::memcmp(call.data(), last_mark_.data(), sizeof call) == 0) return;
    last_mark_ = call;
    if (cells_.empty()) cells_.assign(static_cast<std::size_t>(kCells) * kCells, 0);
    const int reach = static_cast<int>(std::ceil(radius_m / kCellM));
    const int cx = cell(x_m), cy = cell(y_m);
    const double r2 = radius_m * radius_m;
    for (int j = cy - reach; j <= cy + reach; ++j)
      for (int i = cx - reach; i <= cx + reach; ++i) {
        if (i < 0 || j < 0 || i >= kCells || j >= kCells || cells_[index(i, j)] != 0) continue;
        const double dx = centre(i) - x_m, dy = centre(j) - y_m, d2 = dx * dx + dy * dy;
        if (d2 > r2 * (1.0 + 1e-9)) continue;
        if (d2 < r2 * (1.0 - 1e-9) || std::hypot(dx, dy) <= radius_m) cells_[index(i, j)] = 1, ++version_;
      }
  }
  // Bumped whenever a cell is marked or the grid cleared: while it is unchanged, marked() gives
  // the same answers.
  uint64_t version() const { return version_; }
  bool marked(double x_m, double y_m) const {
    if (cells_.empty()) return false;
    const int i = cell(x_m), j = cell(y_m);
    return i >= 0 && j >= 0 && i < kCells && j < kCells && cells_[index(i, j)] != 0;
  }
  void clear() { cells_.clear(), ++version_, last_mark_ = kNoMark; }

  // Cells as signed indices (cell i spans [i, i + 1) * kCellM), marked ones in index order.
  std::vector<std::array<int, 2>> marked_cells() const {
    std::vector<std::array<int, 2>> out;
    for (std::size_t c = 0; c < cells_.size(); ++c)
      if (cells_[c] != 0) out.push_back({static_cast<int>(c % kCells) - kCells / 2, static_cast<int>(c / kCells) - kCells / 2});
    return out;
  }
  bool marked_cell(int i, int j) const {
    return !cells_.empty() && cells_[index(i + kCells / 2, j + kCells / 2)] != 0;
  }
  void mark_cell(int i, int j) {  // signed indices in [-kCells / 2, kCells / 2)
    if (cells_.empty()) cells_.assign(static_cast<std::size_t>(kCells) * kCells, 0);
    cells_[index(i + kCells / 2, j + kCells / 2)] = 1;
    ++version_;
  }

 private:
  // floor(v / kCellM) as an int: the truncation, one less below a negative non-integer (the same
  // value as std::floor wherever the int holds it, without floor's dozen instructions).
  static int cell(double v) {
    const double q = v / kCellM;
    const int t = static_cast<int>(q);
    return (q < t ? t - 1 : t) + kCells / 2;
  }
  static double centre(int i) { return (i - kCells / 2 + 0.5) * kCellM; }
  static std::size_t index(int i, int j) { return static_cast<std::size_t>(j) * kCells + static_cast<std::size_t>(i); }
  std::vector<unsigned char> cells_;
  uint64_t version_ = 0;
  static constexpr std::array<double, 3> kNoMark{std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0};
  std::array<double, 3> last_mark_ = kNoMark;  // the last mark's position and radius (NaN: none since clear)
};

}  // namespace animat::nav
