// Angles in radians: pi, degrees, and the two wraps the modules use.
//
// Two wraps, not one, on purpose. The world, the senses, the control and the simulation wrap to
// (-pi, pi] with std::remainder, which is exact; the navigation wraps to [-pi, pi) with
// fmod(a + pi, 2 pi) - pi (fmod_two_pi), which rounds twice, so the two differ in the last bits
// of many angles and not only at +-pi. Each module's results (and tests/determinism_test.cpp's pinned hash)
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

// Into (-pi, pi] (world, senses, control, sim). std::remainder(a, 2 pi), bit for bit, without
// the library call for |a| < 3 pi: remainder is a - n 2 pi, exactly, n the integer nearest
// a / 2 pi (ties to even); that is a itself for |a| <= pi (n = 0; |a| = pi is a tie) and
// +-(|a| - 2 pi) with a's sign for pi < |a| < 3 pi, a subtraction that is exact (Sterbenz:
// pi <= |a| <= 4 pi), and a zero with a's sign at |a| = 2 pi, as remainder's. The sonars' axes
// (heading + i 45 deg) are all that small.
inline double wrap_pi(double a) {
  const double m = std::abs(a);
  if (!(m <= kPi)) a = m < 3.0 * kPi ? (a > 0 ? m - kTwoPi : -(m - kTwoPi)) : std::remainder(a, kTwoPi);
  return a <= -kPi ? a + kTwoPi : a;
}

// std::fmod(a, 2 pi), bit for bit, without the library call for |a| < 4 pi: fmod is exact, and
// there its result is a itself (|a| < 2 pi) or |a| - 2 pi with a's sign, a subtraction that is
// exact too (Sterbenz: 2 pi <= |a| < 4 pi). The navigation's angles are almost all that small.
inline double fmod_two_pi(double a) {
  const double m = std::abs(a);
  if (m < kTwoPi) return a;
  if (m < 2.0 * kTwoPi) return std::copysign(m - kTwoPi, a);
  return std::fmod(a, kTwoPi);
}

// Into [-pi, pi) (the navigation's convention).
inline double wrap_neg_pi(double a) {
  a = fmod_two_pi(a + kPi);
  if (a < 0) a += kTwoPi;
  return a - kPi;
}

}  // namespace animat
