// Dense topological map (paper, section "Navigation"; Filliat 2001; MODEL.md §5).
//
// A node is a place: it stores what was perceived there, the 36 camera gray levels (sector k
// centred on allocentric k * 10 deg) and the 8 sonar readings together with the compass heading
// of sonar 0 at that moment, and a position in the map frame (origin and axes: the animat's start
// position and the compass's allocentric axes). A link stores the odometric displacement
// (dx_m, dy_m, from node a to node b) measured when the link was made.
//
// Choices the paper leaves open (values in params.hpp):
// - Matching measure: d_cam = mean_k |g_k - n_k| / 255; sonar errors e_k = reading_k - the
//   node's reading interpolated linearly at the same allocentric direction, with
//   sigma_k^2 = sigma_son^2 + (gain min(w, 1-w) |r_a - r_b|)^2 (an interpolation between two very
//   different readings 45 deg apart says little); q = (d_cam / sigma_cam)^2 + mean_k (e_k /
//   sigma_k)^2; likelihood exp(-q / 2); "matches" when q <= match_q_max. Sonars are compared at
//   allocentric directions because the animat's heading differs between visits; the camera is
//   already allocentric.
// - Link geometry: a link is a 2D displacement vector (distance and direction). New nodes link to
//   every node within link_radius_m (displacement = the position difference) and to the node
//   they were reached from (displacement = the odometry since it); a perceptual re-localisation
//   onto an unlinked node adds a loop-closure link carrying the odometric displacement.
// - Node positions are the solution of the link constraints by relaxation (Jacobi sweeps, node 0
//   pinned at the origin): pos_i <- pos_i + rate * (mean_j (pos_j -/+ d_ij) - pos_i); a sweep
//   whose largest move is under 1 um is not applied (converged).
//   Links made from position differences are already satisfied; only loop closures move nodes.
// - Spatial queries use a dense grid (cell = node spacing) rebuilt in O(N) when positions move.
//   for_each_within visits that grid's nodes, then those added since it was built (up to 32, in
//   order: its callers sum in that order). The order-free queries (any_within,
//   nearest_distance) read a second grid of every node's position, rebuilt at each add_node,
//   and so scan no list of new nodes (that scan was most of the navigation update's time).
//
// File format (save/load): JSON, {"format": "animat-navmap", "version": 3, "scene": {"name":
// "...", "layout": "16 hex digits"}, "nodes": [...], "links": [...], "visited": [[i, j], ...]}
// ("scene": the scene the map was built in and world::layout_fingerprint of its walls and start,
// which Simulation checks against the scene it runs; "" for both in a map built outside a scene,
// by the library alone; "visited": the visited grid's marked cells,
// signed indices of 0.2 m cells). Version 2 (no "scene") loads with an unknown origin, which is
// not checked; version 1 (nor "visited") also with an empty grid. Every key required, no
// unknown key, sizes and ranges checked, indices in range, no cell twice; any violation is an
// InputError naming the file and the key path.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "animat/perception.hpp"
#include "nav/params.hpp"
#include "nav/visited.hpp"

namespace animat::nav {

inline constexpr int kMapFormatVersion = 3;  // 2 adds "visited", 3 "scene"; older files still load

// The scene a map was built in (its name, for messages, and the layout it fits). Empty: a map
// of format version 1 or 2, or one built outside a scene: its origin is unknown, not checked.
struct MapOrigin {
  std::string scene;
  std::string layout;  // world::layout_fingerprint
};

// 8 sonar ranges with the allocentric direction of sonar 0 (the current sonars, or a node's
// stored ones), read at any direction from the two sonars either side of it.
struct SonarView {
  std::array<double, kSonars> range_m{};
  double heading_rad = 0.0;
  // Linear interpolation of the two ranges.
  double at(double dir_rad) const;
  // at(k * 10 deg) for every camera sector k, the direction computed as in a loop of at() calls
  // (one call, in which the interpolation is inlined).
  std::array<double, kCameraSectors> at_sectors() const;
  // The lesser of the two (a conservative free range: linear interpolation between sonars
  // 45 deg apart sees past a wall end).
  double min_at(double dir_rad) const;
  // The distance along dir_rad to the chord through the two echoes: exact, whatever the
  // heading, when one straight wall makes both; linear interpolation sees far beyond a wall met
  // obliquely (one beam along it, one across it), and how far changes as the body turns.
  double chord_at(double dir_rad) const;
};

struct Node {
  std::array<double, kCameraSectors> gray{};
  std::array<double, kSonars> sonar_m{};
  double sonar_heading_rad = 0.0;  // allocentric direction of sonar 0 when the node was made
  double x_m = 0.0, y_m = 0.0;     // map frame
  double created_s = 0.0;          // time of creation (loaded maps: -infinity-like, i.e. known)
  std::array<double, kResourceTypes> assoc{};  // Hebbian association with E, Ep, DA in [0, 1]
  bool frontier = false;           // an unmapped, unobstructed direction was seen from here
};

struct Link {
  int a = 0, b = 0;
  double dx_m = 0.0, dy_m = 0.0;  // odometric displacement from a to b
};

// Result of matching a perception against one node.
struct Match {
  double q = 0.0;           // (d_cam/sigma_cam)^2 + mean_k (e_k/sigma_k)^2
  double likelihood = 0.0;  // exp(-q/2)
};

class TopoMap {
 public:
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<Link>& links() const { return links_; }
  // Mutable access for associations and frontier flags (not positions: relax() owns them).
  std::vector<Node>& nodes_mut() { return nodes_; }
  int size() const { return static_cast<int>(nodes_.size()); }
  // Adjacency: for node i, the (neighbour, link index) pairs.
  const std::vector<std::pair<int, int>>& adjacent(int i) const { return adj_[static_cast<std::size_t>(i)]; }

  int add_node(const Node& n);
  bool linked(int a, int b) const;
  void add_link(int a, int b, double dx_m, double dy_m);  // no-op if already linked or a == b

  // Perception versus node i (sonar readings taken with sonar 0 at heading_rad).
  Match match(const NavParams& p, int i, const std::array<double, kCameraSectors>& gray,
              const std::array<double, kSonars>& sonar_m, double heading_rad) const;
  // Node i's stored sonars.
  SonarView node_sonar(int i) const {
    const Node& n = nodes_[static_cast<std::size_t>(i)];
    return {n.sonar_m, n.sonar_heading_rad};
  }

  // Gauss-Seidel relaxation of positions against the links; rebuilds the grid if anything moved
  // (and then returns true).
  bool relax(const NavParams& p);

  // Grid queries. Calls f(index, squared distance) for every node within r_m of (x, y).
  template <class F>
  void for_each_within(double x_m, double y_m, double r_m, F&& f) const;
  // Whether some node lies within r_m of (x, y) (stops at the first one found).
  bool any_within(double x_m, double y_m, double r_m) const;
  // Distance to the nearest node, capped at cap_m (returns cap_m if none is nearer).
  double nearest_distance(double x_m, double y_m, double cap_m) const;
  // Its square (the least of cap_m^2 and the nodes' squared distances, as computed by
  // any_within), and the nearest node's position in `at` (unchanged if none is nearer than cap_m).
  double nearest_d2(double x_m, double y_m, double cap_m, std::array<double, 2>& at) const;

  void rebuild_grid();
  // Bumped at every rebuild of the all-nodes grid (a node added, positions moved, a map read):
  // while it is unchanged, any_within and nearest_distance give the same answers.
  uint64_t geometry_version() const { return geometry_version_; }

  // Versioned file I/O. save() writes through AtomicFile; load() throws InputError naming the
  // file and the key path; on error the map is unchanged.
  void save(const std::string& path, const MapOrigin& origin) const;
  const MapOrigin& origin() const { return origin_; }  // as loaded (empty for a map built here)
  // Where the position estimate has been (nav/visited.hpp): saved and loaded with the map.
  const VisitedGrid& visited() const { return visited_; }
  VisitedGrid& visited_mut() { return visited_; }
  static TopoMap load(const std::string& path);
  static TopoMap from_json_text(const std::string& text, const std::string& where);
  std::string to_json_text(const MapOrigin& origin) const;

 private:
  MapOrigin origin_;
  std::vector<Node> nodes_;
  std::vector<Link> links_;
  VisitedGrid visited_;
  std::vector<std::vector<std::pair<int, int>>> adj_;
  // Dense grid, CSR layout: cell c holds grid_items_[grid_start_[c] .. grid_start_[c + 1]).
  double cell_m_ = 0.5, gx0_ = 0.0, gy0_ = 0.0;
  int gnx_ = 0, gny_ = 0;
  std::vector<int> grid_start_, grid_items_;
  std::vector<int> pending_;  // nodes added since the last rebuild (scanned linearly)
  // Every node's position, CSR by cell of the same size: cell c holds all_xy_[all_start_[c] ..
  // all_start_[c + 1]); any_within and nearest_distance (design note).
  double ax0_ = 0.0, ay0_ = 0.0;
  int anx_ = 0, any_ = 0;
  std::vector<int> all_start_;
  std::vector<std::array<double, 2>> all_xy_;
  uint64_t geometry_version_ = 0;
  void rebuild_all_grid();
  // Calls f(squared distance, position) for the nodes of the cells that hold every node within
  // r_m of (x, y) (and a few more), until f returns true; returns whether it did.
  template <class F>
  bool scan_all(double x_m, double y_m, double r_m, F&& f) const;
  std::vector<double> relax_x_, relax_y_;
  bool relaxed_ = false;
};

template <class F>
void TopoMap::for_each_within(double x_m, double y_m, double r_m, F&& f) const {
  const double r2 = r_m * r_m;
  auto visit = [&](int i) {
    const Node& n = nodes_[static_cast<std::size_t>(i)];
    const double dx = n.x_m - x_m, dy = n.y_m - y_m, d2 = dx * dx + dy * dy;
    if (d2 <= r2) f(i, d2);
  };
  if (gnx_ > 0) {
    const int cx0 = std::max(0, static_cast<int>((x_m - r_m - gx0_) / cell_m_));
    const int cy0 = std::max(0, static_cast<int>((y_m - r_m - gy0_) / cell_m_));
    const int cx1 = std::min(gnx_ - 1, static_cast<int>((x_m + r_m - gx0_) / cell_m_));
    const int cy1 = std::min(gny_ - 1, static_cast<int>((y_m + r_m - gy0_) / cell_m_));
    if (x_m + r_m >= gx0_ && y_m + r_m >= gy0_) {
      for (int cy = cy0; cy <= cy1; ++cy)
        for (int cx = cx0; cx <= cx1; ++cx) {
          const int c = cy * gnx_ + cx;
          for (int k = grid_start_[static_cast<std::size_t>(c)]; k < grid_start_[static_cast<std::size_t>(c) + 1]; ++k)
            visit(grid_items_[static_cast<std::size_t>(k)]);
        }
    }
  }
  for (int i : pending_) visit(i);
}

}  // namespace animat::nav
