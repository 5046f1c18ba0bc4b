#include "bg/readout.hpp"

#include <cmath>
#include <numbers>

namespace animat::bg {

int dorsal_select(const Eigen::ArrayXd& ep, double threshold) {
  if (ep.size() == 0) return -1;
  Eigen::Index best = 0;
  const double lowest = ep.minCoeff(&best);  // ties: lowest index wins
  return lowest < threshold ? static_cast<int>(best) : -1;
}

std::optional<double> ventral_heading_rad(const Eigen::ArrayXd& ep, double threshold) {
  const int n = static_cast<int>(ep.size());
  double sx = 0.0, sy = 0.0;
  bool any = false;
  for (int i = 0; i < n; ++i) {
    const double d = threshold - ep[i];
    if (d <= 0.0) continue;
    const double th = 2.0 * std::numbers::pi * i / n;
    sx += d * std::cos(th);
    sy += d * std::sin(th);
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
