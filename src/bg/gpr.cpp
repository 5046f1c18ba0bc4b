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
    : params_(p), shape_(s), channels_(n), dt_s_(dt), k_(dt / p.tau_s) {
  assert(n >= 1 && dt > 0 && p.tau_s > 0);
}

Eigen::MatrixXd LoopModel::lateral_weights() const {
  const int n = channels_;
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      if (shape_ == LateralShape::Uniform) {
        w(i, j) = params_.w_lateral;
      } else {
        const int d = std::min(std::abs(i - j), n - std::abs(i - j));
        w(i, j) = params_.w_lateral * d / (n / 2.0);
      }
    }
  return w;
}

LoopState::LoopState(const LoopModel& m) { reset(m); }

void LoopState::reset(const LoopModel& m) {
  for (int n = 0; n < kNucleusCount; ++n) {
    a[n] = Eigen::ArrayXd::Zero(m.channels());
    y[n] = Eigen::ArrayXd::Constant(m.channels(), transfer(0.0, m.params().transfer[n]));
    input[n] = Eigen::ArrayXd::Zero(m.channels());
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
  const int n = m.channels(), half = n / 2;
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
  const double scale = m.params().w_lateral / half;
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
  if (m.shape() == LateralShape::Uniform) {
    out = m.params().w_lateral * (y.sum() - y);
  } else if (m.channels() % 2 != 0) {  // odd N: no exact O(N) recurrence; dense product
    out = (m.lateral_weights() * y.matrix()).array();
  } else {
    circular_pair(m, y.data(), y.data(), out.data(), out.data());  // one vector: both slots
  }
}

// The step is one fused pass over the channels, a block of channels at a time (each block's
// eight inputs, then its eight Euler updates), written with GCC vector types: blocks of 4 (the
// 36 ventral channels are 9 blocks), of 2 (the 2 dorsal channels are one), then single
// channels for any rest. Channel i's inputs read only channel i's previous outputs and the sums
// computed before the pass, so fusing changes no value; every lane does exactly the scalar
// arithmetic in the same order (element-wise; ISO C++ mode does not contract into FMA), so the
// results are those of a scalar loop, bit for bit. GCC compiles the step twice (baseline x86-64,
// where a 4-lane vector is two SSE2 registers, and AVX2, picked at run time by target_clones);
// both give the same bits. The sums are sequential scalar loops in both. (A fused plain loop
// does not auto-vectorise: GCC cannot prove 24 arrays apart.) Measured with callgrind
// (BM_CoupledStep, README "Speed"): 4,597 -> 3,405 instructions per coupled step, of which the
// circular lateral sum is 1,190.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define ANIMAT_CLONES __attribute__((target_clones("default", "avx2")))
#else
#define ANIMAT_CLONES
#endif

namespace {

typedef double v4d __attribute__((vector_size(32)));
// Inlined into each clone of step(), so that the AVX2 clone runs them with AVX2.
#define ANIMAT_INLINE inline __attribute__((always_inline))

// Unaligned loads and stores of a block (a vector type aliases its element type only, so a
// store into an array does not make the compiler reload the pointers and constants).
template <class V> struct Unaligned { typedef V type; };
template <> struct Unaligned<v4d> { typedef double type __attribute__((vector_size(32), aligned(8))); };
template <> struct Unaligned<v2d> { typedef double type __attribute__((vector_size(16), aligned(8))); };
// (The load is an out-parameter: a 4-lane return value would change the baseline ABI.)
template <class V>
ANIMAT_INLINE void load(V& v, const double* p) {
  v = *reinterpret_cast<const typename Unaligned<V>::type*>(p);
}
template <class V>
ANIMAT_INLINE void store(double* p, const V& v) {
  *reinterpret_cast<typename Unaligned<V>::type*>(p) = v;
}

// What one pass reads, copied out of the model and the state once per step.
struct Pass {
  double* a[kNucleusCount];
  double* y[kNucleusCount];
  double* in[kNucleusCount];
  const double* S;
  double eps[kNucleusCount], slope[kNucleusCount];
  double g1, g2, gp_common, ep_common, trn_sum, k;
  double w_gp_stn, w_d2_gp, w_d1_ep, w_gp_ep, w_p_vl, w_ep_vl, w_trn_vl, w_vl_trn, w_p_trn, w_vl_p;
};

// Euler update of nucleus nu on a block: a += (I - a) k, y = f(a), f a clamp since m > 0.
template <class V>
ANIMAT_INLINE void euler(const Pass& c, int nu, int i, const V& input) {
  const V zero = V{} * 0.0, one = zero + 1.0;
  store(c.in[nu] + i, input);
  V a0;
  load(a0, c.a[nu] + i);
  const V ai = a0 + (input - a0) * c.k;
  store(c.a[nu] + i, ai);
  const V yi = c.slope[nu] * (ai - c.eps[nu]);
  store(c.y[nu] + i, yi < zero ? zero : (yi > one ? one : yi));
}

// One block of channels starting at i (V: double, v2d or v4d).
template <class V>
ANIMAT_INLINE void step_block(const Pass& c, int i) {
  V sv, yd1, yd2, ygp, yep, yvl, ytrn, yp, l1, l2;
  load(sv, c.S + i), load(l1, c.in[D1] + i), load(l2, c.in[D2] + i);  // I_D1, I_D2: the lateral sums
  load(yd1, c.y[D1] + i), load(yd2, c.y[D2] + i), load(ygp, c.y[GP] + i), load(yep, c.y[EP] + i);
  load(yvl, c.y[VL] + i), load(ytrn, c.y[TRN] + i), load(yp, c.y[P] + i);
  // Inputs, all from the previous outputs.
  const V in_d1 = c.g1 * sv - l1;
  const V in_d2 = c.g2 * sv - l2;
  const V in_stn = sv - c.w_gp_stn * ygp;
  const V in_gp = -c.w_d2_gp * yd2 + c.gp_common;
  const V in_ep = -c.w_d1_ep * yd1 - c.w_gp_ep * ygp + c.ep_common;
  const V in_vl = c.w_p_vl * yp - c.w_ep_vl * yep - c.w_trn_vl * (c.trn_sum - ytrn);
  const V in_trn = c.w_vl_trn * yvl + c.w_p_trn * yp;
  const V in_p = c.w_vl_p * yvl;
  euler(c, D1, i, in_d1);
  euler(c, D2, i, in_d2);
  euler(c, STN, i, in_stn);
  euler(c, GP, i, in_gp);
  euler(c, EP, i, in_ep);
  euler(c, VL, i, in_vl);
  euler(c, TRN, i, in_trn);
  euler(c, P, i, in_p);
}

// Everything after the lateral sums.
ANIMAT_INLINE void step_channels(const LoopModel& m, LoopState& s, const double* S, double extra_ep_input) {
  const GprParams& p = m.params();
  const int n = m.channels();
  Pass c;
  for (int nu = 0; nu < kNucleusCount; ++nu) {
    c.a[nu] = s.a[nu].data(), c.y[nu] = s.y[nu].data(), c.in[nu] = s.input[nu].data();
    c.eps[nu] = p.transfer[nu].eps, c.slope[nu] = p.transfer[nu].m;
  }
  c.S = S;
  double stn_sum = 0.0, trn_sum = 0.0;
  for (int i = 0; i < n; ++i) stn_sum += c.y[STN][i];
  for (int i = 0; i < n; ++i) trn_sum += c.y[TRN][i];
  c.g1 = 1.0 + p.dopamine, c.g2 = 1.0 - p.dopamine;
  c.gp_common = p.w_stn_gp * stn_sum, c.ep_common = p.w_stn_ep * stn_sum + extra_ep_input;
  c.trn_sum = trn_sum, c.k = m.k();
  c.w_gp_stn = p.w_gp_stn, c.w_d2_gp = p.w_d2_gp, c.w_d1_ep = p.w_d1_ep, c.w_gp_ep = p.w_gp_ep;
  c.w_p_vl = p.w_p_vl, c.w_ep_vl = p.w_ep_vl, c.w_trn_vl = p.w_trn_vl, c.w_vl_trn = p.w_vl_trn;
  c.w_p_trn = p.w_p_trn, c.w_vl_p = p.w_vl_p;
  int i = 0;
  for (; i + 4 <= n; i += 4) step_block<v4d>(c, i);
  if (i + 2 <= n) step_block<v2d>(c, i), i += 2;
  for (; i < n; ++i) step_block<double>(c, i);
}

// The uniform lateral sum of 2 channels: Eigen's y.sum() - y[i] scaled, written out.
inline void uniform_pair(const LoopModel& m, const double* y, double* out) {
  const double total = y[0] + y[1];
  out[0] = m.params().w_lateral * (total - y[0]);
  out[1] = m.params().w_lateral * (total - y[1]);
}

}  // namespace

ANIMAT_CLONES
void step(const LoopModel& m, LoopState& s, const Eigen::ArrayXd& S, double extra_ep_input) {
  auto& I = s.input;
  assert(S.size() == m.channels());
  const int n = m.channels();
  if (m.shape() == LateralShape::Circular && n % 2 == 0) {
    circular_pair(m, s.y[D1].data(), s.y[D2].data(), I[D1].data(), I[D2].data());
  } else if (m.shape() == LateralShape::Uniform && n == 2) {
    uniform_pair(m, s.y[D1].data(), I[D1].data());
    uniform_pair(m, s.y[D2].data(), I[D2].data());
  } else {
    lateral_sum(m, s.y[D1], I[D1]);
    lateral_sum(m, s.y[D2], I[D2]);
  }
  step_channels(m, s, S.data(), extra_ep_input);
}

void step(const CoupledModel& m, CoupledState& s, const Eigen::ArrayXd& dorsal_salience,
          const Eigen::ArrayXd& ventral_salience) {
  // Read the dorsal STN of the previous step before the dorsal loop moves on.
  const double dorsal_stn = s.dorsal.y[STN].sum();
  step(m.dorsal, s.dorsal, dorsal_salience, 0.0);
  step(m.ventral, s.ventral, ventral_salience, m.ventral.params().w_trans_stn * dorsal_stn);
}

}  // namespace animat::bg
