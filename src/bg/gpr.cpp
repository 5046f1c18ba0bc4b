// Implementation of the GPR loop step (equations in gpr.hpp).
//
// Circular lateral sum in O(N), N even. With k = (j - i) mod N and d = min(k, N - k):
//   k in 1..N/2      : d(i+1, j) = d(i, j) - 1
//   k = 0 or k > N/2 : d(i+1, j) = d(i, j) + 1
// so  D_{i+1} = D_i + T - 2 A_i,  D_i = sum_j d(i,j) y_j,  T = sum_j y_j,
//     A_i = sum_{k=1..N/2} y_{(i+k) mod N}  (a sliding window, itself updated in O(1)).
// The weights are d / (N/2), so L_i = D_i / (N/2). All terms are sums of the same products
// as the dense form, so results agree with the matrix product to rounding (tested).
#include "bg/gpr.hpp"

#include <cassert>
#include <cmath>

namespace animat::bg {

LoopModel::LoopModel(const GprParams& p, LateralShape s, int n, double dt)
    : params(p), shape(s), channels(n), dt_s(dt), k(dt / p.tau_s) {
  assert(n >= 1 && dt > 0 && p.tau_s > 0);
}

Eigen::MatrixXd LoopModel::lateral_weights() const {
  const int n = channels;
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      if (shape == LateralShape::Uniform) {
        w(i, j) = params.w_lateral;
      } else {
        const int d = std::min(std::abs(i - j), n - std::abs(i - j));
        w(i, j) = params.w_lateral * d / (n / 2.0);
      }
    }
  return w;
}

LoopState::LoopState(const LoopModel& m) { reset(m); }

void LoopState::reset(const LoopModel& m) {
  for (int n = 0; n < kNucleusCount; ++n) {
    a[n] = Eigen::ArrayXd::Zero(m.channels);
    y[n] = Eigen::ArrayXd::Constant(m.channels, transfer(0.0, m.params.transfer[n]));
    input[n] = Eigen::ArrayXd::Zero(m.channels);
  }
}

namespace {

// Circular lateral sums of two output vectors at once (D1 and D2). The recurrence of the
// header note runs from two starting points, i = 0 and i = N/2, whose values follow from one
// pass over y: on an even circle d(N/2, j) = N/2 - d(0, j), so D_{N/2} = (N/2) T - D_0, and
// A_{N/2} = T - A_0. Four independent add chains of length N/2 (two vectors x two halves)
// replace two chains of length N; the CPU overlaps them. No modulo in the loop.
// The two vectors travel together as the two lanes of a GCC vector (one SSE2 register on
// x86-64): each lane does exactly the scalar arithmetic, in the same order, so results are
// those of a scalar loop, at about half the instructions.
typedef double v2d __attribute__((vector_size(16)));

void circular_pair(const LoopModel& m, const double* ya, const double* yb, double* oa, double* ob) {
  const int n = m.channels, half = n / 2;
  // One pass for T, D_0 and A_0, two accumulators per sum (even / odd j) to halve the
  // dependency chains; n is even.
  v2d t0 = {0, 0}, t1 = {0, 0}, d0 = {0, 0}, d1 = {0, 0}, w0 = {0, 0}, w1 = {0, 0};
  for (int j = 0; j < n; j += 2) {
    const double dist0 = j <= half ? j : n - j;              // d(0, j)
    const double dist1 = j + 1 <= half ? j + 1 : n - j - 1;  // d(0, j + 1)
    const v2d y0 = {ya[j], yb[j]}, y1 = {ya[j + 1], yb[j + 1]};
    t0 += y0;
    t1 += y1;
    d0 += dist0 * y0;
    d1 += dist1 * y1;
  }
  int k = 1;
  for (; k + 1 <= half; k += 2) {
    w0 += v2d{ya[k], yb[k]};
    w1 += v2d{ya[k + 1], yb[k + 1]};
  }
  if (k <= half) w0 += v2d{ya[k], yb[k]};
  const v2d total = t0 + t1;
  v2d dfirst = d0 + d1, w = w0 + w1;
  v2d dsecond = static_cast<double>(half) * total - dfirst;  // D_{N/2} = (N/2) T - D_0
  const double scale = m.params.w_lateral / half;
  for (int i = 0; i < half; ++i) {
    oa[i] = dfirst[0] * scale;
    ob[i] = dfirst[1] * scale;
    oa[i + half] = dsecond[0] * scale;
    ob[i + half] = dsecond[1] * scale;
    // Second half's window is the complement of the first's: A_{i+N/2} = T - A_i.
    dfirst += total - 2.0 * w;
    dsecond += 2.0 * w - total;
    // Slide the window from (i+1 .. i+half) to (i+2 .. i+half+1); i + half + 1 < n here
    // except on the last step, where it wraps to 0.
    const int add = i + half + 1 < n ? i + half + 1 : 0;
    w += v2d{ya[add], yb[add]} - v2d{ya[i + 1], yb[i + 1]};
  }
}

}  // namespace

void lateral_sum(const LoopModel& m, const Eigen::ArrayXd& y, Eigen::ArrayXd& out) {
  if (m.shape == LateralShape::Uniform) {
    out = m.params.w_lateral * (y.sum() - y);
  } else if (m.channels % 2 != 0) {  // odd N: no exact O(N) recurrence; dense product
    out = (m.lateral_weights() * y.matrix()).array();
  } else {
    circular_pair(m, y.data(), y.data(), out.data(), out.data());  // one vector: both slots
  }
}

// The step is plain loops over restrict pointers. GCC compiles it twice (baseline x86-64 and
// AVX2, picked at run time by target_clones): the loops auto-vectorise, and since every loop
// is element-wise (no reassociation; ISO C++ mode does not contract into FMA) both versions give
// bit-identical results. The two sums are sequential scalar loops in both. Measured with
// callgrind: 1.49e9 -> 1.00e9 instructions for 200k coupled steps.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define ANIMAT_CLONES __attribute__((target_clones("default", "avx2")))
#else
#define ANIMAT_CLONES
#endif

ANIMAT_CLONES
void step(const LoopModel& m, LoopState& s, const Eigen::ArrayXd& S, double extra_ep_input) {
  const GprParams& p = m.params;
  auto& I = s.input;
  assert(S.size() == m.channels);
  const int n = m.channels;
  if (m.shape == LateralShape::Circular && n % 2 == 0) {
    circular_pair(m, s.y[D1].data(), s.y[D2].data(), I[D1].data(), I[D2].data());
  } else {
    lateral_sum(m, s.y[D1], I[D1]);
    lateral_sum(m, s.y[D2], I[D2]);
  }
  const double* __restrict sv = S.data();
  const double* __restrict yd1 = s.y[D1].data();
  const double* __restrict yd2 = s.y[D2].data();
  const double* __restrict ystn = s.y[STN].data();
  const double* __restrict ygp = s.y[GP].data();
  const double* __restrict yep = s.y[EP].data();
  const double* __restrict yvl = s.y[VL].data();
  const double* __restrict ytrn = s.y[TRN].data();
  const double* __restrict yp = s.y[P].data();
  double stn_sum = 0.0, trn_sum = 0.0;
  for (int i = 0; i < n; ++i) stn_sum += ystn[i];
  for (int i = 0; i < n; ++i) trn_sum += ytrn[i];
  const double ep_common = p.w_stn_ep * stn_sum + extra_ep_input, gp_common = p.w_stn_gp * stn_sum;
  const double g1 = 1.0 + p.dopamine, g2 = 1.0 - p.dopamine;
  double* __restrict i1 = I[D1].data();
  double* __restrict i2 = I[D2].data();
  double* __restrict istn = I[STN].data();
  double* __restrict igp = I[GP].data();
  double* __restrict iep = I[EP].data();
  double* __restrict ivl = I[VL].data();
  double* __restrict itrn = I[TRN].data();
  double* __restrict ip = I[P].data();
  // Inputs (I_D1 and I_D2 hold the lateral sums on entry), all from the previous outputs.
  for (int i = 0; i < n; ++i) i1[i] = g1 * sv[i] - i1[i];
  for (int i = 0; i < n; ++i) i2[i] = g2 * sv[i] - i2[i];
  for (int i = 0; i < n; ++i) istn[i] = sv[i] - p.w_gp_stn * ygp[i];
  for (int i = 0; i < n; ++i) igp[i] = -p.w_d2_gp * yd2[i] + gp_common;
  for (int i = 0; i < n; ++i) iep[i] = -p.w_d1_ep * yd1[i] - p.w_gp_ep * ygp[i] + ep_common;
  for (int i = 0; i < n; ++i) ivl[i] = p.w_p_vl * yp[i] - p.w_ep_vl * yep[i] - p.w_trn_vl * (trn_sum - ytrn[i]);
  for (int i = 0; i < n; ++i) itrn[i] = p.w_vl_trn * yvl[i] + p.w_p_trn * yp[i];
  for (int i = 0; i < n; ++i) ip[i] = p.w_vl_p * yvl[i];
  // Then every nucleus: a += (I - a) dt / tau, y = f(a); f is a clamp since m > 0.
  const double k = m.k;
  for (int nu = 0; nu < kNucleusCount; ++nu) {
    double* __restrict an = s.a[nu].data();
    double* __restrict yn = s.y[nu].data();
    const double* __restrict in = I[nu].data();
    const double eps = p.transfer[nu].eps, slope = p.transfer[nu].m;
    for (int i = 0; i < n; ++i) {
      const double ai = an[i] + (in[i] - an[i]) * k;
      an[i] = ai;
      const double yi = slope * (ai - eps);
      yn[i] = yi < 0.0 ? 0.0 : (yi > 1.0 ? 1.0 : yi);
    }
  }
}

void step(const CoupledModel& m, CoupledState& s, const Eigen::ArrayXd& dorsal_salience,
          const Eigen::ArrayXd& ventral_salience) {
  // Read the dorsal STN of the previous step before the dorsal loop moves on.
  const double dorsal_stn = s.dorsal.y[STN].sum();
  step(m.dorsal, s.dorsal, dorsal_salience, 0.0);
  step(m.ventral, s.ventral, ventral_salience, m.ventral.params.w_trans_stn * dorsal_stn);
}

}  // namespace animat::bg
