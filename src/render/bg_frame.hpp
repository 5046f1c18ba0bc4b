// Adapter from the BG loop states (src/bg) to the renderer's plain FrameState views.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "bg/gpr.hpp"
#include "render/frame_state.hpp"

namespace animat::render {

// Copies the outputs of every nucleus and the saliences of one loop.
void fill_loop(LoopView& v, const bg::LoopState& s, const Eigen::ArrayXd& salience, double threshold);

// Dorsal view with the winner-take-all readout (bg::dorsal_select) and channel names.
DorsalView dorsal_view(const bg::LoopState& s, const Eigen::ArrayXd& salience, double threshold,
                       std::vector<std::string> names = {});
// Ventral view with the vector readout (bg::ventral_heading_rad); channel k = k * 2 pi / N.
VentralView ventral_view(const bg::LoopState& s, const Eigen::ArrayXd& salience, double threshold);

}  // namespace animat::render
