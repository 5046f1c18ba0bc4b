// Constants and one helper shared by the navigation's source files (navigation.cpp: update,
// localisation, map growth, D, memory, frontiers; planner.cpp: planning; vectors.cpp: Expl,
// BKA, random walk, plan fusion). Internal: not included outside src/nav.
#pragma once
#include <limits>

#include "animat/perception.hpp"
#include "core/angles.hpp"
#include "nav/map.hpp"

namespace animat::nav::detail {

inline constexpr double kSectorRad = kTwoPi / kCameraSectors;
inline constexpr double kInf = std::numeric_limits<double>::infinity();

// Current sonar range interpolated at allocentric direction dir (sonar k at heading + k 45 deg).
inline double sonar_at(const Perception& in, double dir_rad) {
  return SonarView{in.sonar_m, in.compass_heading_rad}.at(dir_rad);
}

}  // namespace animat::nav::detail
