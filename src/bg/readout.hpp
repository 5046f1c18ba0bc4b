// Reading the loops out (paper §"Dorsal loop", §"Ventral loop"; MODEL.md §2).
//
// Dorsal: winner-take-all. The channel with the lowest EP/SNr output is executed if that
// output is below `dorsal_threshold`; otherwise no consummatory act (-1).
// Ventral: disinhibition of channel i is  delta_i = T - y_EP_i, with T the loop's threshold at
// this step (below). Every channel with delta_i > 0 contributes delta_i * (cos theta_i, sin
// theta_i), theta_i = 2 pi i / N (channel k = allocentric direction k * 10 deg for N = 36). The
// heading is the direction of the sum; none above threshold (or a sum of exactly zero length)
// means "do not translate".
// T (MODEL.md §2 lets us define disinhibition): `Fixed`: T = ventral_threshold, the same at
// every step; `LoopMax`: T = max_j y_EP_j - ventral_margin, i.e. a channel is disinhibited when
// its output lies at least `ventral_margin` below the loop's most inhibited channel. The
// trans-subthalamic shunt lifts every ventral output by nearly the same amount (measured, see
// ReadoutParams), so LoopMax reads the ventral contrast whatever the dorsal loop does, and Fixed
// lets the dorsal loop stop the animat (the paper's intent, with its failure mode).
#pragma once
#include <Eigen/Core>
#include <optional>

namespace animat::bg {

struct ReadoutParams {
  // Chosen default (MODEL.md §2 leaves it open). With the 0.4 P persistence closed through the
  // loop (as in the simulation) the rest is bistable: any drive on one channel latches it, and
  // its EP/SNr falls continuously with the drive (measured, 2-channel paper loop, 5 s):
  //   drive 0     0.005  0.01   0.02   0.05   0.08   0.10+
  //   EP/SNr 0.187 0.046 0.044  0.038  0.020  0.008  0.000
  // There is no gap to put a threshold in, so it sets the drive an act needs: 0.005 executes
  // drives above ~0.09, which the appendix's distance terms (0.2 mProx(E_P) m(E_P),
  // 0.6 mProx(E) m(E)) reach only near a resource, while A(res) m(res) at the resource gives far
  // more. 0.045 (our first choice) executed a drive of 0.01: the animat stopped to "reload"
  // seconds after a resource came into view (measured in exp2_new: ReloadE_P 5 s into every
  // test, metres away from any E_P). The bare loop's classic 0.4 selection (EP 0.040, no
  // persistence) is below its rest (0.1385) but not executed at this threshold.
  double dorsal_threshold = 0.005;
  // Chosen default: the ventral winner's EP/SNr is ~0.20 with the dorsal loop at rest and
  // >= 0.32 under any dorsal drive of 0.3 or more (MODEL.md §2, reproduced in
  // tests/bg_test.cpp); unselected directions sit at 0.6-0.84, so any threshold in
  // (0.19, 0.31) separates them. 0.30, not lower: the simulation's exploration drive gives a
  // winner at 0.24-0.27, which 0.26 left standing still (src/bg/README.md, "Ventral readout").
  double ventral_threshold = 0.30;
  // The simulation's default is LoopMax, margin 0.05 (sim::simulation_readout; src/sim/README.md,
  // "Ventral margin"). Measured with `animat bg --loop coupled --persistence` (3 s, a 7-channel
  // bump of peak h, dorsal drive d on one channel), the winner's output and the others' are
  // (winner / others):
  //   d \ h   0.2          0.3          0.5          0.8
  //   0      0.256/0.36   0.228/0.44   0.180/0.60   0.124/0.84
  //   0.2    0.337/0.44   0.308/0.52   0.262/0.67   0.206/0.90
  //   0.4    0.417/0.52   0.388/0.60   0.345/0.74   0.289/0.96
  // The shunt shifts both by ~0.08 per 0.2 of drive; the contrast stays 0.10 / 0.21 / 0.42 / 0.7.
  // A flat profile has no contrast (0.317 / 0.32 at h = 0.1, d = 0).
  enum class VentralReference { Fixed, LoopMax };
  VentralReference ventral_reference = VentralReference::Fixed;
  double ventral_margin = 0.05;
};

// The ventral threshold T at this step (see the note above).
double ventral_threshold_now(const Eigen::ArrayXd& ep_output, const ReadoutParams& p);

// Index of the executed dorsal channel, or -1.
int dorsal_select(const Eigen::ArrayXd& ep_output, double threshold);

// Heading in radians in [0, 2 pi), or nullopt when nothing is above threshold.
std::optional<double> ventral_heading_rad(const Eigen::ArrayXd& ep_output, double threshold);

// Disinhibition per channel: max(0, threshold - y_EP).
Eigen::ArrayXd disinhibition(const Eigen::ArrayXd& ep_output, double threshold);

}  // namespace animat::bg
