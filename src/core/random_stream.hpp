// Seeded random streams, one per consumer (STYLE.md: "seeded random streams" in core).
//
// Why our own generator rather than <random>: the distributions of the standard library are
// implementation-defined (the same seed gives different numbers with libstdc++ and libc++),
// and the sensor stream must be the same bit for bit for the same scene and seed. The engine
// is xoshiro256** (Blackman & Vigna 2018), seeded through splitmix64; a uniform double uses the
// top 53 bits. Each consumer (each sensor) derives its own stream from (seed, name), so adding
// a consumer never changes the numbers another one draws.
#pragma once
#include <cmath>
#include <cstdint>
#include <string_view>

namespace animat {

class RandomStream {
 public:
  RandomStream() : RandomStream(0, "") {}
  // The stream named `name` of the run seeded with `seed`.
  RandomStream(std::uint64_t seed, std::string_view name) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the name
    for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
    std::uint64_t sm = seed ^ (h * 0x9E3779B97F4A7C15ull);
    for (auto& w : s_) w = splitmix64(sm);
  }

  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Uniform in [0, 1).
  double uniform01() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Uniform in [-half_width, +half_width): the "+-a" errors of the paper's sensors.
  double symmetric(double half_width) { return half_width * (2.0 * uniform01() - 1.0); }
  // Standard normal (Box-Muller, no cached second value so the stream stays simple).
  double normal() {
    double u1 = uniform01();
    if (u1 <= 0.0) u1 = 0x1.0p-53;
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t s_[4];
};

}  // namespace animat
