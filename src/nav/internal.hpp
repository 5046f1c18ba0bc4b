// Constants and one helper shared by the navigation's source files (navigation.cpp: update,
// localisation, map growth, D, memory, frontiers; planner.cpp: planning; vectors.cpp: Expl,
// BKA, random walk, plan fusion). Internal: not included outside src/nav and its tests.
#pragma once
#include <limits>

#include "animat/perception.hpp"
#include "core/angles.hpp"
#include "nav/map.hpp"

namespace animat::nav::detail {

inline constexpr double kSectorRad = kTwoPi / kCameraSectors;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Gaussian position kernels (prediction, seeding at a pose) are cut at this many sigmas.
inline constexpr double kKernelCutSigmas = 3.0;
// A node nearer than this to the animat is under it: it gives no direction to head for.
inline constexpr double kUnderfootM = 0.05;
// Standing this near a place's centre, the bump toward it stops (plan_goal_centre).
inline constexpr double kCentreReachedM = 0.1;
// Step of the "in mapped space" test along a string-pulling line.
inline constexpr double kMappedStepM = 0.25;
// A point of that line whose distance from the line's target node, len - r, is at most
// plan_corridor_m less this is within the corridor of that node (pull_string; the rounding of the
// point and of its squared distance stays far below it, NavMap.LinePointsNearTheirTargetAreInItsCorridor).
inline constexpr double kCorridorMarginM = 1e-6;
// Directions a new node's stored sonars are tested along for a frontier (every 30 deg).
inline constexpr int kFrontierDirections = 12;

// Current sonar range interpolated at allocentric direction dir (sonar k at heading + k 45 deg).
inline double sonar_at(const Perception& in, double dir_rad) {
  return SonarView{in.sonar_m, in.compass_heading_rad}.at(dir_rad);
}

}  // namespace animat::nav::detail
