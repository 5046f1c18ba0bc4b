#include "bg/readout.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace animat::bg {

int dorsal_select(const Eigen::ArrayXd& ep, double threshold) {
  if (ep.size() == 0) return -1;
  Eigen::Index best = 0;
  const double lowest = ep.minCoeff(&best);  // ties: lowest index wins
  return lowest < threshold ? static_cast<int>(best) : -1;
}

namespace {

// cos and sin of channel i's direction 2 pi i / n, by the same calls as computed in place.
struct Directions {
  std::vector<double> cos, sin;
  explicit Directions(int n) {
    for (int i = 0; i < n; ++i) {
      const double th = 2.0 * std::numbers::pi * i / n;
      cos.push_back(std::cos(th));
      sin.push_back(std::sin(th));
    }
  }
};

}  // namespace

std::optional<double> ventral_heading_rad(const Eigen::ArrayXd& ep, double threshold) {
  const int n = static_cast<int>(ep.size());
  // The ventral loop's 36 directions from a table made once (the readout runs every tick);
  // another size computes its own.
  static const Directions ventral36(36);
  const Directions other = n == 36 ? Directions(0) : Directions(n);
  const Directions& dir = n == 36 ? ventral36 : other;
  double sx = 0.0, sy = 0.0;
  bool any = false;
  for (int i = 0; i < n; ++i) {
    const double d = threshold - ep[i];
    if (d <= 0.0) continue;
    sx += d * dir.cos[static_cast<std::size_t>(i)];
    sy += d * dir.sin[static_cast<std::size_t>(i)];
    any = true;
  }
  if (!any || (sx == 0.0 && sy == 0.0)) return std::nullopt;
  double h = std::atan2(sy, sx);
  if (h < 0) h += 2.0 * std::numbers::pi;
  return h;
}

double ventral_threshold_now(const Eigen::ArrayXd& ep, const ReadoutParams& p) {
  if (p.ventral_reference == ReadoutParams::VentralReference::Fixed || ep.size() == 0) return p.ventral_threshold;
  return ep.maxCoeff() - p.ventral_margin;
}

Eigen::ArrayXd disinhibition(const Eigen::ArrayXd& ep, double threshold) {
  return (threshold - ep).max(0.0);
}

}  // namespace animat::bg
