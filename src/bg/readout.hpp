// Reading the loops out (paper §"Dorsal loop", §"Ventral loop"; MODEL.md §2).
//
// Dorsal: winner-take-all. The channel with the lowest EP/SNr output is executed if that
// output is below `dorsal_threshold`; otherwise no consummatory act (-1).
// Ventral: disinhibition of channel i is  delta_i = ventral_threshold - y_EP_i. Every channel
// with delta_i > 0 contributes delta_i * (cos theta_i, sin theta_i), theta_i = 2 pi i / N
// (channel k = allocentric direction k * 10 deg for N = 36). The heading is the direction of
// the sum; none above threshold (or a sum of exactly zero length) means "do not translate".
#pragma once
#include <Eigen/Core>
#include <optional>

namespace animat::bg {

struct ReadoutParams {
  // Chosen default (MODEL.md §2 leaves it open). Measured on the 2-channel paper loop
  // (tests/bg_test.cpp): a lone salience of 0.4 without persistence pulls its EP/SNr to 0.040
  // (the classic GPR selection), with the 0.4 P persistence any drive >= 0.3 pulls it to 0.000;
  // the latched rest of a formerly selected channel (drive back to 0, persistence on) is
  // 0.0493; the unselected rest 0.1385 (0.187 with persistence). 0.045 executes the first two
  // and not the latched rest, the failure mode MODEL.md §2 warns of. The margins are narrow
  // (0.005 and 0.004): this is a parameter, not a law.
  double dorsal_threshold = 0.045;
  // Chosen default: the ventral winner's EP/SNr is ~0.20 with the dorsal loop at rest and
  // >= 0.32 under any dorsal drive of 0.3 or more (MODEL.md §2, reproduced in
  // tests/bg_test.cpp); unselected directions sit at 0.6-0.84. 0.26 lets the rest winner
  // move the animat and stops it while a dorsal act is driven.
  double ventral_threshold = 0.30;
};

// Index of the executed dorsal channel, or -1.
int dorsal_select(const Eigen::ArrayXd& ep_output, double threshold);

// Heading in radians in [0, 2 pi), or nullopt when nothing is above threshold.
std::optional<double> ventral_heading_rad(const Eigen::ArrayXd& ep_output, double threshold);

// Disinhibition per channel: max(0, threshold - y_EP).
Eigen::ArrayXd disinhibition(const Eigen::ArrayXd& ep_output, double threshold);

}  // namespace animat::bg
