// The free space of a scene on a grid, and shortest-path distances in it: a tool for scene
// checks (reachability, path lengths), protocols (length of the direct path) and metrics
// (true shortest-path directions). Not used by the simulation itself.
//
// A cell (side cell_m, default 5 cm) is free when its centre is at least `clearance_m` (default
// the body radius plus Box2D's 1 cm skin) from every wall, and outside every extra forbidden
// disc. Distances are Dijkstra on the 8-connected grid (steps of 1 and sqrt 2 cells): they
// overestimate the Euclidean length of a diagonal path by at most 8 % and are exact along
// the axes. Two free neighbours are never on opposite sides of a wall, because the clearance
// (0.16 m) exceeds a cell's diagonal.
#pragma once
#include <vector>

#include "world/scene.hpp"

namespace animat::world {

struct Disc {
  Vec2 centre;
  double radius_m = 0;
};

class FreeSpace {
 public:
  explicit FreeSpace(const Scene& scene, double cell_m = 0.05, double clearance_m = -1,
                     const std::vector<Disc>& forbidden = {});

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double cell_m() const { return cell_; }
  Vec2 centre(int i, int j) const { return {(i + 0.5) * cell_, (j + 0.5) * cell_}; }
  // Cell indices of p, clamped into the grid.
  int index_of(Vec2 p) const;
  bool free(int idx) const { return free_[static_cast<std::size_t>(idx)]; }
  bool free(Vec2 p) const { return free(index_of(p)); }
  Vec2 centre_of(int idx) const { return centre(idx % nx_, idx / nx_); }
  int cells() const { return nx_ * ny_; }

  // Shortest-path distance (m) from `from` to every cell; infinity where unreachable or not
  // free (and everywhere if `from` is not free).
  std::vector<double> distances_from(Vec2 from) const;

 private:
  double cell_;
  int nx_, ny_;
  std::vector<char> free_;
};

}  // namespace animat::world
