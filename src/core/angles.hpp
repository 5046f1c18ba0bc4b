// Angles in radians: pi, degrees, and the two wraps the modules use.
//
// Two wraps, not one, on purpose. The world, the senses, the control and the simulation wrap to
// (-pi, pi] with std::remainder, which is exact; the navigation wraps to [-pi, pi) with
// fmod(a + pi, 2 pi) - pi, which rounds twice, so the two differ in the last bits of many angles
// and not only at +-pi. Each module's results (and tests/determinism_test.cpp's pinned hash)
// depend on its own wrap bit for bit, so merging them would be a change of behaviour, to be made
// on purpose with a re-pin.
#pragma once
#include <cmath>
#include <numbers>

namespace animat {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * kPi;
inline constexpr double deg_to_rad(double d) { return d * (kPi / 180.0); }
inline constexpr double rad_to_deg(double r) { return r * (180.0 / kPi); }

// Into (-pi, pi] (world, senses, control, sim).
inline double wrap_pi(double a) {
  a = std::remainder(a, kTwoPi);
  return a <= -kPi ? a + kTwoPi : a;
}

// Into [-pi, pi) (the navigation's convention).
inline double wrap_neg_pi(double a) {
  a = std::fmod(a + kPi, kTwoPi);
  if (a < 0) a += kTwoPi;
  return a - kPi;
}

}  // namespace animat
