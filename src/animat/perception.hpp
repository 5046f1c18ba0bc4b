// What the animat perceives in one sensor read (MODEL.md §4). This is the only view of the
// world that navigation (src/nav) and control (src/control) get: never ground truth.
// Filled by the senses in src/animat from the world; read by src/nav, src/control, the
// recorder and the renderer.
#pragma once
#include <array>

#include "core/resource_type.hpp"

namespace animat {

inline constexpr int kCameraSectors = 36;  // 10 deg sectors, sector k centred on k * 10 deg allocentric
inline constexpr int kSonars = 8;

struct Perception {
  double t_s = 0.0;
  // Camera: gray 0..255 of the nearest segment per sector (the paper: direct access to colour).
  std::array<double, kCameraSectors> camera_gray{};
  // Prox(res)_k in [0, 1], mProx(res) = max_k, A(res) usable flag; indexed by ResourceType.
  std::array<std::array<double, kCameraSectors>, kResourceTypes> prox{};
  std::array<double, kResourceTypes> mprox{};
  std::array<bool, kResourceTypes> usable{};
  // Sonars: measured range (m, capped at the 5 m range) of sonar i, pointing at allocentric
  // direction (measured heading + i * 45 deg).
  std::array<double, kSonars> sonar_m{};
  // Odometry since the previous read: measured distance (m, +-5 %) and the compass heading
  // (rad, +-10 deg) at this read. Navigation integrates these itself.
  double odometry_distance_m = 0.0;
  double compass_heading_rad = 0.0;
};

}  // namespace animat
