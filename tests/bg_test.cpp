// Tests of the GPR loops (src/bg): transfer function, input equations on hand-computed values,
// the checked facts of MODEL.md §1-2, readouts, coupling.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "bg/gpr.hpp"
#include "bg/presets.hpp"
#include "bg/readout.hpp"
#include "core/angles.hpp"
#include "core/errors.hpp"

using namespace animat::bg;

namespace {

constexpr double kDt = 0.001;

// Runs `steps` reference steps of a loop with external saliences `ext` and optional persistence.
void hold(const LoopModel& m, LoopState& s, const Eigen::ArrayXd& ext, int steps, double persistence = 0.0) {
  Eigen::ArrayXd S;
  for (int i = 0; i < steps; ++i) {
    S = ext + persistence * s.y[P];
    step(m, s, S, 0.0);
  }
}

Eigen::ArrayXd two(double a, double b) {
  Eigen::ArrayXd v(2);
  v << a, b;
  return v;
}

double deg(double rad) { return animat::rad_to_deg(rad); }

}  // namespace

TEST(Transfer, EdgesOfEveryNucleus) {
  const GprParams p;
  for (const Transfer& t : p.transfer) {
    EXPECT_EQ(transfer(t.eps - 1e-9, t), 0.0);
    EXPECT_EQ(transfer(t.eps, t), 0.0);
    EXPECT_NEAR(transfer(t.eps + 0.5 / t.m, t), 0.5, 1e-12);
    EXPECT_NEAR(transfer(t.eps + 1.0 / t.m - 1e-9, t), 1.0, 1e-8);
    EXPECT_EQ(transfer(t.eps + 1.0 / t.m + 1e-9, t), 1.0);
    EXPECT_EQ(transfer(5.0, t), 1.0);
    EXPECT_EQ(transfer(-5.0, t), 0.0);
  }
  // Hand values: VL (eps -0.8, m 0.62) at a = 0 gives 0.62 * 0.8; TRN (0, 0.5) at 1 gives 0.5.
  EXPECT_NEAR(transfer(0.0, p.transfer[VL]), 0.496, 1e-12);
  EXPECT_NEAR(transfer(1.0, p.transfer[TRN]), 0.5, 1e-12);
  EXPECT_NEAR(transfer(0.0, p.transfer[STN]), 0.25, 1e-12);
}

TEST(Transfer, VectorisedStepMatchesScalarDefinition) {
  const GprParams p;
  LoopModel m(p, LateralShape::Uniform, 3, kDt);
  LoopState s(m);
  hold(m, s, Eigen::ArrayXd::LinSpaced(3, 0.1, 0.9), 137);
  for (int n = 0; n < kNucleusCount; ++n)
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(s.y[n][k], transfer(s.a[n][k], p.transfer[n]));
}

TEST(Inputs, EachNucleusEquationOnHandValues) {
  const GprParams p;
  LoopModel m(p, LateralShape::Uniform, 3, kDt);
  LoopState s(m);
  // Previous outputs set by hand (channel 0, 1, 2).
  s.y[D1] << 0.1, 0.2, 0.3;
  s.y[D2] << 0.0, 0.5, 0.1;
  s.y[STN] << 0.3, 0.2, 0.1;   // sum 0.6
  s.y[GP] << 0.5, 0.4, 0.2;
  s.y[EP] << 0.1, 0.3, 0.5;
  s.y[VL] << 0.9, 0.6, 0.3;
  s.y[TRN] << 0.2, 0.4, 0.6;   // sum 1.2
  s.y[P] << 0.7, 0.8, 0.9;
  Eigen::ArrayXd S(3);
  S << 0.4, 0.0, 0.6;
  step(m, s, S, 0.05);  // 0.05: an extra EP term, as the trans-subthalamic input would be
  const auto& I = s.input;
  // I_D1_0 = 1.2 * 0.4 - (0.2 + 0.3)
  EXPECT_NEAR(I[D1][0], 0.48 - 0.5, 1e-12);
  // I_D1_2 = 1.2 * 0.6 - (0.1 + 0.2)
  EXPECT_NEAR(I[D1][2], 0.72 - 0.3, 1e-12);
  // I_D2_1 = 0.8 * 0.0 - (0.0 + 0.1)
  EXPECT_NEAR(I[D2][1], -0.1, 1e-12);
  // I_D2_2 = 0.8 * 0.6 - (0.0 + 0.5)
  EXPECT_NEAR(I[D2][2], 0.48 - 0.5, 1e-12);
  // I_STN_0 = 0.4 - 0.5
  EXPECT_NEAR(I[STN][0], -0.1, 1e-12);
  // I_GP_1 = -0.5 + 0.8 * 0.6
  EXPECT_NEAR(I[GP][1], -0.5 + 0.48, 1e-12);
  // I_EP_2 = -0.3 - 0.4 * 0.2 + 0.8 * 0.6 + 0.05
  EXPECT_NEAR(I[EP][2], -0.3 - 0.08 + 0.48 + 0.05, 1e-12);
  // I_VL_0 = 0.7 - 0.1 - 0.13 * (0.4 + 0.6)
  EXPECT_NEAR(I[VL][0], 0.6 - 0.13, 1e-12);
  // I_TRN_1 = 0.6 + 0.8
  EXPECT_NEAR(I[TRN][1], 1.4, 1e-12);
  // I_P_2 = 0.3
  EXPECT_NEAR(I[P][2], 0.3, 1e-12);
  // Euler from a = 0: a = I * dt / tau = I * 0.04.
  EXPECT_NEAR(s.a[TRN][1], 1.4 * 0.04, 1e-12);
}

TEST(Inputs, VentralLateralInhibitionUsesCircularDistance) {
  const GprParams p;
  LoopModel m(p, LateralShape::Circular, 4, kDt);
  Eigen::ArrayXd y(4), out(4);
  y << 1.0, 0.0, 0.0, 0.0;
  lateral_sum(m, y, out);
  // w_i0 = d(i,0) / 2: d = 0, 1, 2, 1.
  EXPECT_NEAR(out[0], 0.0, 1e-12);
  EXPECT_NEAR(out[1], 0.5, 1e-12);
  EXPECT_NEAR(out[2], 1.0, 1e-12);
  EXPECT_NEAR(out[3], 0.5, 1e-12);
}

TEST(VentralWeights, SymmetricZeroDiagonalLargestOpposite) {
  const GprParams p;
  LoopModel m(p, LateralShape::Circular, 36, kDt);
  const Eigen::MatrixXd w = m.lateral_weights();
  EXPECT_TRUE(w.isApprox(w.transpose(), 0.0));
  for (int i = 0; i < 36; ++i) {
    EXPECT_EQ(w(i, i), 0.0);
    Eigen::Index jmax;
    w.row(i).maxCoeff(&jmax);
    EXPECT_EQ(jmax, (i + 18) % 36) << "row " << i;
    EXPECT_DOUBLE_EQ(w(i, (i + 18) % 36), 1.0);
    EXPECT_DOUBLE_EQ(w(i, (i + 1) % 36), 1.0 / 18.0);
    // Strictly increasing with circular distance.
    for (int d = 1; d < 18; ++d) EXPECT_LT(w(i, (i + d) % 36), w(i, (i + d + 1) % 36));
  }
}

TEST(VentralWeights, FastLateralSumEqualsDenseProduct) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n : {2, 4, 7, 36, 40}) {
    LoopModel m(GprParams{}, LateralShape::Circular, n, kDt);
    const Eigen::MatrixXd w = m.lateral_weights();
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::ArrayXd y(n), out(n);
      for (int k = 0; k < n; ++k) y[k] = u(rng);
      lateral_sum(m, y, out);
      const Eigen::ArrayXd dense = (w * y.matrix()).array();
      EXPECT_LT((out - dense).abs().maxCoeff(), 1e-12) << "n=" << n;
    }
  }
}

// MODEL.md §1: rest EP/SNr ~0.138, VL and P ~0.89 on a 2-channel dorsal loop, no salience.
TEST(CheckedFacts, RestState) {
  LoopModel m(GprParams{}, LateralShape::Uniform, 2, kDt);
  LoopState s(m);
  hold(m, s, two(0, 0), 2000);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(s.y[EP][k], 0.138, 0.002);
    EXPECT_NEAR(s.y[VL][k], 0.89, 0.005);
    EXPECT_NEAR(s.y[P][k], 0.89, 0.005);
  }
  EXPECT_EQ(dorsal_select(s.y[EP], ReadoutParams{}.dorsal_threshold), -1);
}

// MODEL.md §1: S = (0.4, 0) selects channel 1, then (0.4, 0.6) switches to channel 2.
TEST(CheckedFacts, SelectionThenSwitching) {
  LoopModel m(GprParams{}, LateralShape::Uniform, 2, kDt);
  LoopState s(m);
  const double thr = ReadoutParams{}.dorsal_threshold;
  hold(m, s, two(0, 0), 1000);
  hold(m, s, two(0.4, 0), 1000);
  EXPECT_NEAR(s.y[EP][0], 0.040, 0.002);  // below rest 0.138: disinhibited, selected (GPR sense)
  EXPECT_NEAR(s.y[EP][1], 0.272, 0.002);  // above rest: more inhibited
  EXPECT_EQ(dorsal_select(s.y[EP], 0.1385), 0);  // the most disinhibited channel, below rest
  EXPECT_EQ(dorsal_select(s.y[EP], thr), -1);    // a 0.4 drive is not executed (readout.hpp)
  hold(m, s, two(0.4, 0.6), 1000);
  EXPECT_LT(s.y[EP][1], 0.001);           // channel 2's EP/SNr falls to about 0
  EXPECT_GT(s.y[EP][0], 0.3);             // channel 1 is inhibited again
  EXPECT_EQ(dorsal_select(s.y[EP], thr), 1);
}

// Dopamine: with lambda = 0.2 a lone 0.4 salience drives D1 with 0.48 and D2 with 0.32, so
// the direct (D1 -> EP) pathway wins and EP/SNr falls to 0.040 (selected). With lambda = 0 both
// striatal populations get 0.4: D1's output (0.2) no longer outweighs the D2 -> GP -> STN
// disinhibition, the diffuse STN excitation lifts EP/SNr to 0.173, above its rest of 0.138:
// not selected.
TEST(Dopamine, LambdaDecidesWhetherAPoint4SalienceIsSelected) {
  const double thr = ReadoutParams{}.dorsal_threshold;
  GprParams with, without;
  with.dopamine = 0.2;
  without.dopamine = 0.0;
  LoopModel mw(with, LateralShape::Uniform, 2, kDt), mo(without, LateralShape::Uniform, 2, kDt);
  LoopState sw(mw), so(mo);
  hold(mw, sw, two(0.4, 0), 3000);
  hold(mo, so, two(0.4, 0), 3000);
  EXPECT_NEAR(sw.y[EP][0], 0.040, 0.002);
  EXPECT_NEAR(so.y[EP][0], 0.173, 0.002);
  // Selection in the GPR sense: the output falls below its rest (0.1385).
  EXPECT_EQ(dorsal_select(sw.y[EP], 0.1385), 0);
  EXPECT_EQ(dorsal_select(so.y[EP], 0.1385), -1);
  (void)thr;
}

// MODEL.md §2, dorsal latching: with the 0.4 P persistence term a channel once selected stays
// the most disinhibited after its drive falls to 0 (EP ~0.05 vs ~0.28); the threshold must not
// execute it.
TEST(Readout, DorsalThresholdSeparatesDrivenFromLatched) {
  const BgPreset pr = preset("paper");
  LoopModel m(pr.gpr, LateralShape::Uniform, 2, kDt);
  LoopState s(m);
  const double w = pr.dorsal_persistence, thr = pr.readout.dorsal_threshold;
  hold(m, s, two(0, 0), 2000, w);
  EXPECT_NEAR(s.y[EP][0], 0.187, 0.003);  // rest with persistence: ~0.19 each
  hold(m, s, two(0.3, 0), 2000, w);
  EXPECT_LT(s.y[EP][0], 0.001);           // driven
  EXPECT_EQ(dorsal_select(s.y[EP], thr), 0);
  hold(m, s, two(0, 0), 3000, w);
  EXPECT_NEAR(s.y[EP][0], 0.049, 0.002);  // latched
  EXPECT_NEAR(s.y[EP][1], 0.281, 0.003);
  EXPECT_LT(s.y[EP][0], s.y[EP][1]);      // still the most disinhibited ...
  EXPECT_EQ(dorsal_select(s.y[EP], thr), -1);  // ... but not executed
  hold(m, s, two(0, 0.3), 2000, w);       // only another channel's drive switches it
  EXPECT_EQ(dorsal_select(s.y[EP], thr), 1);
}

TEST(Readout, VentralSingleDirectionAndNeighbours) {
  const BgPreset pr = preset("paper");
  LoopModel m(pr.gpr, LateralShape::Circular, 36, kDt);
  for (int k : {0, 9, 17, 35}) {
    LoopState s(m);
    Eigen::ArrayXd S = Eigen::ArrayXd::Zero(36);
    S[k] = 0.6;
    hold(m, s, S, 2000, pr.ventral_persistence);
    auto h = ventral_heading_rad(s.y[EP], pr.readout.ventral_threshold);
    ASSERT_TRUE(h.has_value()) << k;
    double err = std::remainder(deg(*h) - 10.0 * k, 360.0);
    EXPECT_LT(std::abs(err), 1.0) << "channel " << k << " heading " << deg(*h);
  }
  LoopState s(m);
  Eigen::ArrayXd S = Eigen::ArrayXd::Zero(36);
  S[9] = 0.5;
  S[10] = 0.4;
  hold(m, s, S, 2000, pr.ventral_persistence);
  auto h = ventral_heading_rad(s.y[EP], pr.readout.ventral_threshold);
  ASSERT_TRUE(h.has_value());
  EXPECT_GT(deg(*h), 90.0);
  EXPECT_LT(deg(*h), 100.0);
  // Nothing disinhibited: no heading.
  Eigen::ArrayXd high = Eigen::ArrayXd::Constant(36, 0.9);
  EXPECT_FALSE(ventral_heading_rad(high, pr.readout.ventral_threshold).has_value());
}

namespace {
struct CoupledRun {
  Eigen::ArrayXd ventral_ep;
  std::optional<double> heading;
};
// MODEL.md §2 set-up: both persistence terms on, a ventral bump of height 0.5, width 2 channels.
CoupledRun run_coupled(double dorsal_drive) {
  const BgPreset pr = preset("paper");
  CoupledModel cm{LoopModel(pr.gpr, LateralShape::Uniform, 2, kDt),
                  LoopModel(pr.gpr, LateralShape::Circular, 36, kDt)};
  CoupledState cs(cm);
  Eigen::ArrayXd ed = two(dorsal_drive, 0), ev = Eigen::ArrayXd::Zero(36), sd, sv;
  ev[9] = ev[10] = 0.5;
  for (int i = 0; i < 3000; ++i) {
    sd = ed + pr.dorsal_persistence * cs.dorsal.y[P];
    sv = ev + pr.ventral_persistence * cs.ventral.y[P];
    step(cm, cs, sd, sv);
  }
  return {cs.ventral.y[EP], ventral_heading_rad(cs.ventral.y[EP], pr.readout.ventral_threshold)};
}
}  // namespace

TEST(Coupling, DorsalSelectionRaisesEveryVentralOutputAndStopsTheHeading) {
  const CoupledRun rest = run_coupled(0.0), driven = run_coupled(0.3), strong = run_coupled(0.8);
  // MODEL.md §2 measured: winner ~0.20 at rest, 0.32 under 0.3, 0.48 under 0.8.
  EXPECT_NEAR(rest.ventral_ep[9], 0.20, 0.02);
  EXPECT_NEAR(driven.ventral_ep[9], 0.32, 0.02);
  EXPECT_NEAR(strong.ventral_ep[9], 0.48, 0.02);
  for (int k = 0; k < 36; ++k) {
    EXPECT_GT(driven.ventral_ep[k], rest.ventral_ep[k]) << k;
    EXPECT_GT(strong.ventral_ep[k], driven.ventral_ep[k]) << k;
  }
  ASSERT_TRUE(rest.heading.has_value());
  EXPECT_NEAR(deg(*rest.heading), 95.0, 1.0);
  EXPECT_FALSE(driven.heading.has_value());
  EXPECT_FALSE(strong.heading.has_value());
}

TEST(Coupling, DorsalStnOfPreviousStepFeedsVentralEp) {
  const GprParams p;
  CoupledModel cm{LoopModel(p, LateralShape::Uniform, 2, kDt), LoopModel(p, LateralShape::Circular, 36, kDt)};
  CoupledState cs(cm);
  const double dorsal_stn_before = cs.dorsal.y[STN].sum();  // f(0) * 2 = 0.5
  step(cm, cs, two(0.9, 0), Eigen::ArrayXd::Zero(36));
  // Ventral I_EP = -y_D1 - 0.4 y_GP + 0.8 sum y_STNv + 0.4 sum y_STNd(previous).
  const double expected = -0.0 - 0.4 * 0.2 + 0.8 * 36 * 0.25 + 0.4 * dorsal_stn_before;
  EXPECT_NEAR(cs.ventral.input[EP][0], expected, 1e-12);
}

TEST(Presets, PaperAndGpr40DifferOnlyInTau) {
  EXPECT_DOUBLE_EQ(preset("paper").gpr.tau_s, 0.025);
  EXPECT_DOUBLE_EQ(preset("gpr40").gpr.tau_s, 0.040);
  EXPECT_THROW(preset("nope"), animat::InputError);
}

// The optimised step (plain loops, run-time AVX2 clone) against a direct Eigen transcription
// of the equations: bit for bit, over 2000 steps of a coupled-size ventral loop.
namespace {
// The step against the equations transcribed directly with Eigen, 2000 steps of 36 channels.
void expect_step_equals_transcription(const GprParams& p) {
  LoopModel m(p, LateralShape::Circular, 36, kDt);
  LoopState s(m), r(m);
  Eigen::ArrayXd S(36), lat1(36), lat2(36);
  for (int k = 0; k < 36; ++k) S[k] = 0.5 * std::exp(-0.5 * (k - 9) * (k - 9) / 4.0) + 0.01 * k;
  for (int it = 0; it < 2000; ++it) {
    step(m, s, S, 0.07);
    // Reference, from r's previous outputs.
    lateral_sum(m, r.y[D1], lat1);
    lateral_sum(m, r.y[D2], lat2);
    // Sequential sums, as the step does (Eigen's .sum() reduces in another order).
    const double stn = std::accumulate(r.y[STN].begin(), r.y[STN].end(), 0.0);
    const double trn = std::accumulate(r.y[TRN].begin(), r.y[TRN].end(), 0.0);
    std::array<Eigen::ArrayXd, kNucleusCount> I;
    I[D1] = (1.0 + p.dopamine) * S - lat1;
    I[D2] = (1.0 - p.dopamine) * S - lat2;
    I[STN] = S - p.w_gp_stn * r.y[GP];
    I[GP] = -p.w_d2_gp * r.y[D2] + p.w_stn_gp * stn;
    I[EP] = -p.w_d1_ep * r.y[D1] - p.w_gp_ep * r.y[GP] + (p.w_stn_ep * stn + 0.07);
    I[VL] = p.w_p_vl * r.y[P] - p.w_ep_vl * r.y[EP] - p.w_trn_vl * (trn - r.y[TRN]);
    I[TRN] = p.w_vl_trn * r.y[VL] + p.w_p_trn * r.y[P];
    I[P] = p.w_vl_p * r.y[VL];
    for (int n = 0; n < kNucleusCount; ++n) {
      r.a[n] = r.a[n] + (I[n] - r.a[n]) * m.k();
      for (int k = 0; k < 36; ++k) r.y[n][k] = transfer(r.a[n][k], p.transfer[n]);
    }
  }
  for (int n = 0; n < kNucleusCount; ++n)
    for (int k = 0; k < 36; ++k) {
      ASSERT_EQ(s.a[n][k], r.a[n][k]) << kNucleusNames[n] << " " << k;
      ASSERT_EQ(s.y[n][k], r.y[n][k]) << kNucleusNames[n] << " " << k;
    }
}
}  // namespace

TEST(Step, OptimisedStepEqualsDirectTranscriptionBitForBit) {
  ASSERT_TRUE(LoopModel(GprParams{}, LateralShape::Circular, 36, kDt).unit_weights());
  expect_step_equals_transcription(GprParams{});
}

// Weights and slopes other than 1 (and thresholds other than 0) take the step's general variant.
TEST(Step, OptimisedStepWithOtherWeightsEqualsDirectTranscriptionBitForBit) {
  GprParams p;
  p.w_p_vl = 0.9, p.w_ep_vl = 1.1, p.w_vl_trn = 0.95, p.w_p_trn = 1.05, p.w_vl_p = 0.98;
  p.w_gp_stn = 1.02, p.w_d2_gp = 0.97, p.w_d1_ep = 1.03;
  p.transfer[D1].m = 1.1, p.transfer[STN].m = 0.9, p.transfer[P].m = 1.2;
  p.transfer[TRN].eps = 0.01, p.transfer[P].eps = -0.02;
  ASSERT_FALSE(LoopModel(p, LateralShape::Circular, 36, kDt).unit_weights());
  expect_step_equals_transcription(p);
}

// The fused persistence sum (the simulation's BG step) against the salience computed with Eigen
// and the plain coupled step, every value compared exactly, with a ventral drive that moves.
TEST(Step, PersistenceInsideTheStepEqualsSumThenStepBitForBit) {
  const BgPreset pr = preset("paper");
  const CoupledModel cm{LoopModel(pr.gpr, LateralShape::Uniform, 2, kDt),
                        LoopModel(pr.gpr, LateralShape::Circular, 36, kDt)};
  CoupledState fused(cm), ref(cm);
  Eigen::ArrayXd ed = two(0.35, 0.2), ev(36), sd, sv, fd, fv;
  for (int it = 0; it < 3000; ++it) {
    for (int k = 0; k < 36; ++k) ev[k] = 0.5 * std::exp(-0.5 * (k - 9 - it / 300) * (k - 9 - it / 300) / 4.0);
    sd = ed + pr.dorsal_persistence * ref.dorsal.y[P];
    sv = ev + pr.ventral_persistence * ref.ventral.y[P];
    step(cm, ref, sd, sv);
    step_with_persistence(cm, fused, ed, ev, pr.dorsal_persistence, pr.ventral_persistence, fd, fv);
    ASSERT_TRUE((fd == sd).all() && (fv == sv).all()) << it;
  }
  // A run of 50 steps in one call (the simulation's tick) equals 50 calls of one step, the
  // inputs (stored by the run's last step only) included.
  CoupledState one_by_one = fused, at_once = fused;
  Eigen::ArrayXd od, ov, ad, av;
  for (int it = 0; it < 50; ++it)
    step_with_persistence(cm, one_by_one, ed, ev, pr.dorsal_persistence, pr.ventral_persistence, od, ov);
  step_with_persistence(cm, at_once, ed, ev, pr.dorsal_persistence, pr.ventral_persistence, ad, av, 50);
  ASSERT_TRUE((od == ad).all() && (ov == av).all());
  for (int n = 0; n < kNucleusCount; ++n)
    ASSERT_TRUE((one_by_one.dorsal.y[n] == at_once.dorsal.y[n]).all() &&
                (one_by_one.dorsal.input[n] == at_once.dorsal.input[n]).all() &&
                (one_by_one.ventral.a[n] == at_once.ventral.a[n]).all() &&
                (one_by_one.ventral.y[n] == at_once.ventral.y[n]).all() &&
                (one_by_one.ventral.input[n] == at_once.ventral.input[n]).all())
        << kNucleusNames[n];
  for (int n = 0; n < kNucleusCount; ++n) {
    for (int k = 0; k < 2; ++k) ASSERT_EQ(fused.dorsal.y[n][k], ref.dorsal.y[n][k]) << kNucleusNames[n] << " " << k;
    for (int k = 0; k < 36; ++k) {
      ASSERT_EQ(fused.ventral.a[n][k], ref.ventral.a[n][k]) << kNucleusNames[n] << " " << k;
      ASSERT_EQ(fused.ventral.y[n][k], ref.ventral.y[n][k]) << kNucleusNames[n] << " " << k;
    }
  }
}

TEST(Readout, RelativeVentralThresholdFollowsTheLoopAndIgnoresAUniformShift) {
  ReadoutParams fixed;
  fixed.ventral_reference = ReadoutParams::VentralReference::Fixed;
  ReadoutParams rel = fixed;
  rel.ventral_reference = ReadoutParams::VentralReference::LoopMax;
  rel.ventral_margin = 0.07;
  Eigen::ArrayXd ep = Eigen::ArrayXd::Constant(36, 0.60);
  ep[9] = 0.40, ep[10] = 0.50, ep[8] = 0.56;
  EXPECT_DOUBLE_EQ(ventral_threshold_now(ep, fixed), fixed.ventral_threshold);
  EXPECT_DOUBLE_EQ(ventral_threshold_now(ep, rel), 0.60 - 0.07);
  // Nothing below a fixed 0.30: the animat would stand; the relative readout reads the contrast.
  EXPECT_FALSE(ventral_heading_rad(ep, ventral_threshold_now(ep, fixed)).has_value());
  const auto h = ventral_heading_rad(ep, ventral_threshold_now(ep, rel));
  ASSERT_TRUE(h.has_value());
  // Channels 9 (0.13 below T) and 10 (0.03): the sum leans from 90 deg toward 100 deg; 8 is out.
  const double expect = std::atan2(0.13 * std::sin(animat::kPi / 2) + 0.03 * std::sin(animat::deg_to_rad(100)),
                                   0.13 * std::cos(animat::kPi / 2) + 0.03 * std::cos(animat::deg_to_rad(100)));
  EXPECT_NEAR(*h, expect, 1e-12);
  // A shunt that lifts every output by the same amount changes nothing.
  const Eigen::ArrayXd lifted = ep + 0.2;
  const auto h2 = ventral_heading_rad(lifted, ventral_threshold_now(lifted, rel));
  ASSERT_TRUE(h2.has_value());
  EXPECT_NEAR(*h2, *h, 1e-12);
  // A flat loop has no contrast: no heading.
  const Eigen::ArrayXd flat = Eigen::ArrayXd::Constant(36, 0.3);
  EXPECT_FALSE(ventral_heading_rad(flat, ventral_threshold_now(flat, rel)).has_value());
}
