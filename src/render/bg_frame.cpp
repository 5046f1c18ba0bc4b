#include "render/bg_frame.hpp"

#include "bg/readout.hpp"

namespace animat::render {

void fill_loop(LoopView& v, const bg::LoopState& s, const Eigen::ArrayXd& salience, double threshold) {
  v.salience.assign(salience.data(), salience.data() + salience.size());
  for (int n = 0; n < kNuclei; ++n) v.nucleus[n].assign(s.y[n].data(), s.y[n].data() + s.y[n].size());
  v.threshold = threshold;
}

DorsalView dorsal_view(const bg::LoopState& s, const Eigen::ArrayXd& salience, double threshold, std::vector<std::string> names) {
  DorsalView v;
  fill_loop(v, s, salience, threshold);
  v.channel_names = std::move(names);
  v.selected = bg::dorsal_select(s.y[bg::EP], threshold);
  return v;
}

VentralView ventral_view(const bg::LoopState& s, const Eigen::ArrayXd& salience, double threshold) {
  VentralView v;
  fill_loop(v, s, salience, threshold);
  v.channel0_rad = 0;
  v.heading_rad = bg::ventral_heading_rad(s.y[bg::EP], threshold);
  return v;
}

}  // namespace animat::render
