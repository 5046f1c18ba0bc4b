// Ground-truth paths for metrics only (the animat never sees them): the most direct path of
// experiment 2.2 and the time the animat's own kinematics take to drive it.
#pragma once
#include <vector>

#include "world/free_space.hpp"
#include "world/scene.hpp"

namespace animat::sim {

// Shortest path in `space` from `from` to the nearest free cell within `radius_m` of `to`, as
// the polyline of cell centres (from first); empty if unreachable. Reconstructed by descending
// the distance field of world::FreeSpace from the goal cell.
std::vector<world::Vec2> shortest_path(const world::FreeSpace& space, world::Vec2 from, world::Vec2 to,
                                       double radius_m);
double path_length(const std::vector<world::Vec2>& path);

// Drives a World along `path` with the world's own kinematics (heading toward a point
// `lookahead_m` ahead on the path, full translation) until the animat is within `radius_m`
// of `goal`; returns the simulated time, or a negative value if it takes longer than `max_s`.
double drive_along(const world::Scene& scene, world::Phase phase, const std::vector<world::Vec2>& path,
                   world::Vec2 goal, double radius_m, double tick_s, double max_s);

}  // namespace animat::sim
