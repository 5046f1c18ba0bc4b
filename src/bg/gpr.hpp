// GPR basal-ganglia loop (Gurney, Prescott & Redgrave 2001) as used by Girard et al. 2005,
// appendix "GPR structure", with the fixes pinned in shared/MODEL.md §1:
//
//   tau da/dt = I - a,  y = f(a) = clamp(m (a - eps), 0, 1)                       (transfer)
//   I_D1  = (1 + lambda) S_i - sum_{j!=i} w_ij y_D1_j                             (eqD1)
//   I_D2  = (1 - lambda) S_i - sum_{j!=i} w_ij y_D2_j                             (eqD2)
//   I_STN = S_i - y_GP_i
//   I_GP  = - y_D2_i + 0.8 sum_j y_STN_j
//   I_EP  = - y_D1_i - 0.4 y_GP_i + 0.8 sum_j y_STN_j  [+ 0.4 sum_j y_STNdorsal_j] (stnconnect)
//   I_VL  = y_P_i - y_EP_i - 0.13 sum_{j!=i} y_TRN_j
//   I_TRN = y_VL_i + y_P_i
//   I_P   = y_VL_i                                                                (eqP)
//
// Reference integrator: synchronous forward Euler. Every input of a step is computed from the
// outputs of the previous step, then a += (I - a) dt / tau, then y = f(a). Initial a = 0,
// y = f(0).
//
// Lateral inhibition: dorsal w_ij = 1 (j != i); ventral w_ij = d(i,j) / (N/2) with d the
// circular channel distance (MODEL.md fixes the paper's "|i-j| mod N/2" misprint).
// The ventral sum is a circulant product; for even N it is computed in O(N) with the exact
// recurrence L_{i+1} = L_i + (sum_j y_j) - 2 sum_{k=1..N/2} y_{i+k} (derivation in gpr.cpp);
// lateral_weights() gives the dense matrix for inspection and tests.
#pragma once
#include <Eigen/Core>
#include <array>
#include <string_view>
#include <vector>

namespace animat::bg {

enum Nucleus : int { D1 = 0, D2, STN, GP, EP, VL, TRN, P, kNucleusCount };
inline constexpr std::array<std::string_view, kNucleusCount> kNucleusNames = {
    "d1", "d2", "stn", "gp", "ep", "vl", "trn", "p"};

// Piecewise-linear transfer function of one nucleus (appendix, Table 5).
struct Transfer {
  double eps = 0.0;
  double m = 1.0;
};

inline double transfer(double a, const Transfer& t) {
  if (a < t.eps) return 0.0;
  const double y = t.m * (a - t.eps);
  return y < 1.0 ? y : 1.0;
}

// Every constant of the loop equations. Defaults are the paper's (appendix, "GPR structure").
struct GprParams {
  double tau_s = 0.025;     // appendix: tau = 25 ms (ModelDB 83560 and Girard 2008 use 40 ms)
  double dopamine = 0.2;    // appendix: lambda = 0.2
  // Table 5: (eps, m) per nucleus, in Nucleus order.
  std::array<Transfer, kNucleusCount> transfer = {{
      {0.2, 1.0},    // D1
      {0.2, 1.0},    // D2
      {-0.25, 1.0},  // STN
      {-0.2, 1.0},   // GP
      {-0.2, 1.0},   // EP/SNr
      {-0.8, 0.62},  // VL
      {0.0, 0.5},    // TRN
      {0.0, 1.0},    // P (cortex)
  }};
  double w_lateral = 1.0;       // eqD1/eqD2: striatal lateral inhibition scale
  double w_d1_ep = 1.0;         // I_EP:  - y_D1
  double w_d2_gp = 1.0;         // I_GP:  - y_D2
  double w_gp_stn = 1.0;        // I_STN: - y_GP
  double w_stn_gp = 0.8;        // I_GP:  + 0.8 sum y_STN
  double w_stn_ep = 0.8;        // I_EP:  + 0.8 sum y_STN
  double w_gp_ep = 0.4;         // I_EP:  - 0.4 y_GP
  double w_p_vl = 1.0;          // I_VL:  + y_P
  double w_ep_vl = 1.0;         // I_VL:  - y_EP
  double w_trn_vl = 0.13;       // I_VL:  - 0.13 sum_{j!=i} y_TRN
  double w_vl_trn = 1.0;        // I_TRN: + y_VL
  double w_p_trn = 1.0;         // I_TRN: + y_P
  double w_vl_p = 1.0;          // I_P:   + y_VL
  double w_trans_stn = 0.4;     // stnconnect: + 0.4 sum y_STNdorsal into the ventral EP/SNr
};

enum class LateralShape { Uniform, Circular };

// What is fixed for one loop during a run: parameters, shape, size and dt-derived constants
// (computed once, as in NEST calibrate()). Read-only after construction, so the derived k can
// never disagree with dt and tau: a different loop is a new LoopModel.
class LoopModel {
 public:
  LoopModel() : LoopModel(GprParams{}, LateralShape::Uniform, 2, 0.001) {}
  LoopModel(const GprParams& p, LateralShape s, int n, double dt);
  const GprParams& params() const { return params_; }
  LateralShape shape() const { return shape_; }
  int channels() const { return channels_; }
  double dt_s() const { return dt_s_; }
  double k() const { return k_; }  // dt / tau
  // Dense lateral weight matrix w_ij (zero diagonal), for inspection and tests.
  Eigen::MatrixXd lateral_weights() const;
  // Circular shape, even N: d(0, j) for j < N, and the weight of one unit of distance,
  // w_lateral / (N/2) (the step's O(N) lateral sum, gpr.cpp). Empty and 0 otherwise.
  const std::vector<double>& circle_distance() const { return circle_distance_; }
  // The same as {d(0, j), d(0, j+1), d(0, j), d(0, j+1)} for even j: the step's 4-lane blocks.
  const std::vector<double>& circle_distance_pairs() const { return circle_distance_pairs_; }
  double lateral_scale() const { return lateral_scale_; }
  // The paper's unit weights and slopes: w_p_vl, w_ep_vl, w_vl_trn, w_p_trn, w_vl_p, w_gp_stn,
  // w_d2_gp, w_d1_ep and the slopes m of D1, D2, STN, GP, EP/SNr and P are 1, the thresholds eps
  // of TRN and P 0. The step then leaves out those products and differences (gpr.cpp), which
  // change no finite value.
  bool unit_weights() const { return unit_weights_; }

 private:
  GprParams params_;
  LateralShape shape_;
  int channels_;
  double dt_s_;
  double k_;
  std::vector<double> circle_distance_, circle_distance_pairs_;
  double lateral_scale_ = 0.0;
  bool unit_weights_ = false;
};

// What changes: activations and outputs of the eight nuclei, plus step workspace.
struct LoopState {
  std::array<Eigen::ArrayXd, kNucleusCount> a, y;
  std::array<Eigen::ArrayXd, kNucleusCount> input;  // workspace: last step's inputs
  explicit LoopState(const LoopModel& m);
  LoopState() = default;
  void reset(const LoopModel& m);
};

// Lateral inhibition sum L_i = sum_{j!=i} w_ij y_j, written into `out`.
void lateral_sum(const LoopModel& m, const Eigen::ArrayXd& y, Eigen::ArrayXd& out);

// One reference Euler step. `extra_ep_input` is added to every EP/SNr input (the
// trans-subthalamic term for the ventral loop; 0 for the dorsal loop).
void step(const LoopModel& m, LoopState& s, const Eigen::ArrayXd& salience, double extra_ep_input);

// The two coupled loops. The dorsal STN outputs of the previous step feed the ventral
// EP/SNr of this step (MODEL.md §1, "Coupling").
struct CoupledModel {
  LoopModel dorsal, ventral;
};
struct CoupledState {
  LoopState dorsal, ventral;
  explicit CoupledState(const CoupledModel& m) : dorsal(m.dorsal), ventral(m.ventral) {}
};
void step(const CoupledModel& m, CoupledState& s, const Eigen::ArrayXd& dorsal_salience,
          const Eigen::ArrayXd& ventral_salience);
// `steps` coupled steps with the persistence loops closed (MODEL.md §2) and the external
// saliences held: at each step each loop's salience is S = external + persistence * y_P, y_P of
// the previous step, written into `*_salience` (resized to the loop's channels) and stepped
// with. The same values, bit for bit, as computing S with Eigen and calling step() above, step
// after step; the sum is a pass of the step's own, and the steps share their set-up.
void step_with_persistence(const CoupledModel& m, CoupledState& s, const Eigen::ArrayXd& dorsal_external,
                           const Eigen::ArrayXd& ventral_external, double dorsal_persistence,
                           double ventral_persistence, Eigen::ArrayXd& dorsal_salience,
                           Eigen::ArrayXd& ventral_salience, int steps = 1);

}  // namespace animat::bg
