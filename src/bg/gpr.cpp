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

// Circular lateral sums of two output vectors at once (D1 and D2): two independent add
// chains interleaved, so the CPU overlaps their latencies. No modulo in the loop.
void circular_pair(const LoopModel& m, const double* ya, const double* yb, double* oa, double* ob) {
  const int n = m.channels, half = n / 2;
  double ta = 0.0, tb = 0.0, da = 0.0, db = 0.0, wa = 0.0, wb = 0.0;
  for (int j = 0; j < n; ++j) {
    ta += ya[j];
    tb += yb[j];
    const double dist = j <= half ? j : n - j;  // d(0, j)
    da += dist * ya[j];
    db += dist * yb[j];
  }
  for (int kk = 1; kk <= half; ++kk) {
    wa += ya[kk];
    wb += yb[kk];
  }
  const double scale = m.params.w_lateral / half;
  int add = half + 1 == n ? 0 : half + 1, sub = 1 == n ? 0 : 1;
  for (int i = 0; i < n; ++i) {
    oa[i] = da * scale;
    ob[i] = db * scale;
    da += ta - 2.0 * wa;
    db += tb - 2.0 * wb;
    // slide the window from (i+1 .. i+half) to (i+2 .. i+half+1)
    wa += ya[add] - ya[sub];
    wb += yb[add] - yb[sub];
    if (++add == n) add = 0;
    if (++sub == n) sub = 0;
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

void step(const LoopModel& m, LoopState& s, const Eigen::ArrayXd& S, double extra_ep_input) {
  const GprParams& p = m.params;
  const auto& y = s.y;
  auto& I = s.input;
  assert(S.size() == m.channels);

  if (m.shape == LateralShape::Circular && m.channels % 2 == 0) {
    circular_pair(m, y[D1].data(), y[D2].data(), I[D1].data(), I[D2].data());
  } else {
    lateral_sum(m, y[D1], I[D1]);
    lateral_sum(m, y[D2], I[D2]);
  }
  I[D1] = (1.0 + p.dopamine) * S - I[D1];
  I[D2] = (1.0 - p.dopamine) * S - I[D2];
  const double stn_sum = y[STN].sum();
  const double trn_sum = y[TRN].sum();
  I[STN] = S - p.w_gp_stn * y[GP];
  I[GP] = -p.w_d2_gp * y[D2] + p.w_stn_gp * stn_sum;
  I[EP] = -p.w_d1_ep * y[D1] - p.w_gp_ep * y[GP] + (p.w_stn_ep * stn_sum + extra_ep_input);
  I[VL] = p.w_p_vl * y[P] - p.w_ep_vl * y[EP] - p.w_trn_vl * (trn_sum - y[TRN]);
  I[TRN] = p.w_vl_trn * y[VL] + p.w_p_trn * y[P];
  I[P] = p.w_vl_p * y[VL];

  for (int n = 0; n < kNucleusCount; ++n) {
    s.a[n] += (I[n] - s.a[n]) * m.k;
    const Transfer& t = p.transfer[n];
    // f(a) = 0 below eps, m (a - eps) up to eps + 1/m, 1 above: a clamp since m > 0.
    s.y[n] = (t.m * (s.a[n] - t.eps)).max(0.0).min(1.0);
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
