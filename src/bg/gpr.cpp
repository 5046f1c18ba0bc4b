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
#include <type_traits>
#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace animat::bg {

LoopModel::LoopModel(const GprParams& p, LateralShape s, int n, double dt)
    : params_(p), shape_(s), channels_(n), dt_s_(dt), k_(dt / p.tau_s) {
  assert(n >= 1 && dt > 0 && p.tau_s > 0);
  const auto& f = p.transfer;
  unit_weights_ = p.w_p_vl == 1.0 && p.w_ep_vl == 1.0 && p.w_vl_trn == 1.0 && p.w_p_trn == 1.0 && p.w_vl_p == 1.0 &&
                  p.w_gp_stn == 1.0 && p.w_d2_gp == 1.0 && p.w_d1_ep == 1.0 && f[D1].m == 1.0 && f[D2].m == 1.0 &&
                  f[STN].m == 1.0 && f[GP].m == 1.0 && f[EP].m == 1.0 && f[P].m == 1.0 && f[TRN].eps == 0.0 &&
                  f[P].eps == 0.0;
  if (s == LateralShape::Circular && n % 2 == 0) {
    const int half = n / 2;
    for (int j = 0; j < n; ++j) circle_distance_.push_back(j <= half ? j : n - j);
    for (int j = 0; j < n; j += 2)  // {d(0, j), d(0, j+1)} twice: one block of circular_pair
      for (int r = 0; r < 2; ++r) {
        circle_distance_pairs_.push_back(circle_distance_[static_cast<std::size_t>(j)]);
        circle_distance_pairs_.push_back(circle_distance_[static_cast<std::size_t>(j + 1)]);
      }
    lateral_scale_ = p.w_lateral / half;
  }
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

// GCC vector types: each lane does exactly the scalar arithmetic, in the same order, so results
// are those of a scalar loop (see the step's note below).
typedef double v2d __attribute__((vector_size(16)));
typedef double v4d __attribute__((vector_size(32)));
typedef double v8d __attribute__((vector_size(64)));
// Inlined into each target's copy of the step, so that the AVX2 copy runs them with AVX2.
#define ANIMAT_INLINE inline __attribute__((always_inline))
#define ANIMAT_LAMBDA_INLINE __attribute__((always_inline))

// Unaligned loads and stores of a block (a vector type aliases its element type only, so a
// store into an array does not make the compiler reload the pointers and constants).
template <class V> struct Unaligned { typedef V type; };
template <> struct Unaligned<v8d> { typedef double type __attribute__((vector_size(64), aligned(8))); };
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
// clamp01(y): y = max(0, min(1, y)) with min(a, b) = a < b ? a : b and max(a, b) = a > b ? a : b,
// b when they are unordered or both zeros: what x86's minsd/minpd and maxsd/maxpd compute
// (Intel SDM), in every width. GCC does not turn a vector select into them, so the vector
// widths call the instructions; each carries its instruction set's target attribute and is
// inlined into the step's copy of that target (or a wider one), where it is called. In place,
// as load() is: a vector return value would change the baseline ABI.
ANIMAT_INLINE void clamp01(double& y) {
  const double m = 1.0 < y ? 1.0 : y;
  y = 0.0 > m ? 0.0 : m;
}
#if defined(__x86_64__)
ANIMAT_INLINE void clamp01(v2d& y) {
  y = (v2d)_mm_max_pd(_mm_setzero_pd(), _mm_min_pd(_mm_set1_pd(1.0), (__m128d)y));
}
__attribute__((target("avx"))) inline void clamp01(v4d& y) {
  y = (v4d)_mm256_max_pd(_mm256_setzero_pd(), _mm256_min_pd(_mm256_set1_pd(1.0), (__m256d)y));
}
__attribute__((target("avx512f"))) inline void clamp01(v8d& y) {
  const __m512d zero = _mm512_setzero_pd();  // also the pass-through of the unmasked builtins
  const __m512d m = __builtin_ia32_minpd512_mask(_mm512_set1_pd(1.0), (__m512d)y, zero, -1, _MM_FROUND_CUR_DIRECTION);
  y = (v8d)__builtin_ia32_maxpd512_mask(zero, m, zero, -1, _MM_FROUND_CUR_DIRECTION);
}
#else
template <class V>
ANIMAT_INLINE void clamp01(V& y) {
  const V zero = V{} * 0.0, one = zero + 1.0;
  const V m = one < y ? one : y;
  y = zero > m ? zero : m;
}
#endif
// {p[0], p[1], q[0], q[1]}: two channels of two vectors in one block. Concatenated by a shuffle:
// the AVX2 copy then loads two halves and inserts one (3 instructions; v4d{a[0], a[1], b[0],
// b[1]} took 5, the halves loaded by lanes).
ANIMAT_INLINE void load_pairs(v4d& v, const double* p, const double* q) {
  v2d a, b;
  load(a, p), load(b, q);
  v = __builtin_shufflevector(a, b, 0, 1, 2, 3);
}

// Unscaled circular lateral sums D_i = sum_j d(i,j) y_j of two output vectors at once (D1 and
// D2); the step scales them in its pass. The recurrence of the header note runs from two
// starting points, i = 0 and i = N/2, whose values follow from one pass over y: on an even
// circle d(N/2, j) = N/2 - d(0, j), so D_{N/2} = (N/2) T - D_0, and A_{N/2} = T - A_0. Four
// independent add chains of length N/2 (two vectors x two halves) replace two chains of length
// N; the CPU overlaps them. No modulo in the loop. T, D_0 and A_0 take two accumulators each
// (even and odd j) to halve their chains: the lanes of one 4-lane block {a_j, a_j+1, b_j, b_j+1}.
// `dist2` is {d(0, j), d(0, j+1), d(0, j), d(0, j+1)} for even j (LoopModel::circle_distance_pairs()).
ANIMAT_INLINE void circular_pair(int n, const double* dist2, const double* ya, const double* yb, double* oa,
                                 double* ob) {
  const int half = n / 2;
  v4d t = {0, 0, 0, 0}, d = {0, 0, 0, 0}, w4 = {0, 0, 0, 0}, before = {0, 0, 0, 0};
#pragma GCC unroll 18  // 36 channels: no counting, and the window's test folds
  for (int j = 0; j < n; j += 2) {
    v4d yj;
    load_pairs(yj, ya + j, yb + j);
    v4d dj;
    load(dj, dist2 + 2 * j);
    t += yj;
    d += dj * yj;
    // A_0's terms k = 1..N/2 by blocks {a_k, a_k+1, b_k, b_k+1} of odd k, in order: the block of
    // k = j - 1 is one shuffle of this block and the one before (not two loads and an insert).
    if (j >= 2 && j <= half) w4 += __builtin_shufflevector(before, yj, 1, 4, 3, 6);
    before = yj;
  }
  if (half % 2 == 1) w4[0] += ya[half], w4[2] += yb[half];  // odd N/2: its last term alone
  const v2d total = {t[0] + t[1], t[2] + t[3]};
  v2d dfirst = {d[0] + d[1], d[2] + d[3]}, w = {w4[0] + w4[1], w4[2] + w4[3]};
  v2d dsecond = static_cast<double>(half) * total - dfirst;  // D_{N/2} = (N/2) T - D_0
  // One step of the recurrence from i to i + 1: the outputs at i and i + N/2, then D and A at
  // i + 1, A's by its slide (y_{i+N/2+1} - y_{i+1}, the window's entering and leaving terms).
  const auto step_to_next = [&](int at, const v2d& slide) ANIMAT_LAMBDA_INLINE {
    oa[at] = dfirst[0], ob[at] = dfirst[1];
    oa[at + half] = dsecond[0], ob[at + half] = dsecond[1];
    // Second half's window is the complement of the first's: A_{i+N/2} = T - A_i, so its
    // increment is the first's negated (exactly: fl(2w - T) = -fl(T - 2w)).
    const v2d step = total - 2.0 * w;
    dfirst += step;
    dsecond -= step;
    w += slide;
  };
  // Two steps at a time: the slides of i and i + 1 of both vectors are one 4-lane difference of
  // two blocks {a_i, a_i+1, b_i, b_i+1}, each lane the scalar difference (not four scalars
  // loaded into lanes per step); i + half + 2 < n. Unrolled: 36 channels are 8 pairs and one.
  int i = 0;
#pragma GCC unroll 8
  for (; i + 2 < half; i += 2) {
    v4d entering, leaving;
    load_pairs(entering, ya + i + half + 1, yb + i + half + 1);
    load_pairs(leaving, ya + i + 1, yb + i + 1);
    const v4d slides = entering - leaving;
    step_to_next(i, __builtin_shufflevector(slides, slides, 0, 2));
    step_to_next(i + 1, __builtin_shufflevector(slides, slides, 1, 3));
  }
  if (i + 1 < half) {  // an odd number of steps, N/2 - 1: the last alone
    step_to_next(i, v2d{ya[i + half + 1], yb[i + half + 1]} - v2d{ya[i + 1], yb[i + 1]});
    ++i;
  }
  oa[i] = dfirst[0], ob[i] = dfirst[1];
  oa[i + half] = dsecond[0], ob[i + half] = dsecond[1];
}

}  // namespace

void lateral_sum(const LoopModel& m, const Eigen::ArrayXd& y, Eigen::ArrayXd& out) {
  if (m.shape() == LateralShape::Uniform) {
    out = m.params().w_lateral * (y.sum() - y);
  } else if (m.channels() % 2 != 0) {  // odd N: no exact O(N) recurrence; dense product
    out = (m.lateral_weights() * y.matrix()).array();
  } else {
    // One vector in both slots; the same scaling as the step's pass (D_i times w / (N/2)).
    circular_pair(m.channels(), m.circle_distance_pairs().data(), y.data(), y.data(), out.data(), out.data());
    out = m.lateral_scale() * out;
  }
}

// The step after the lateral sums is three passes over the channels, one per group of nuclei
// (thalamic, pallidal, striatal; each block's inputs, then its Euler updates), written with GCC
// vector types. A group's inputs read only the same channel's previous outputs and the sums, and
// the order of the groups keeps every input on the previous step's outputs (thalamic_block), so
// the passes change no value; three short passes instead of one fused one keep each pass's
// pointers and constants in registers. The simulation's step (step_with_persistence) runs a
// fourth, first: the salience S = external + persistence * y_P from the previous y_P. Each pass runs in blocks: of 8 channels (the AVX-512
// copy: the 36 ventral channels are 4 blocks and one of 4), of 4 (the AVX2 copy: 9 blocks) or
// of 2 (the baseline copy, one SSE2 register), then smaller blocks and single channels for the
// rest (the 2 dorsal channels are one block of 2). Every lane does exactly the scalar
// arithmetic in the same order (element-wise, and never contracted into FMA: animat_bg
// compiles with -ffp-contract=off, since the AVX-512 copy has FMA), so the results are those of
// a scalar loop, bit for bit, in every copy; the copy is picked once at run time from the CPU.
// The sums are sequential scalar chains in all (the STN and TRN sums added up by the striatal
// pass of the step before, add_lanes). (A plain loop does not auto-vectorise: GCC
// cannot prove the arrays apart.) Callgrind (README "Speed") runs the AVX2 copy: valgrind 3.19
// has no AVX-512.
namespace {

// One nucleus's arrays and transfer constants.
struct Nucleus {
  double* a;
  double* y;
  double* in;
  double eps, slope;
};

// What the passes read, copied out of the model and the state once per step.
struct Pass {
  Nucleus u[kNucleusCount];
  const double* S;
  // With persistence (kPersist below): S = ext + persistence * y_P, written into S_out by a
  // pass of its own before the thalamic pass updates P.
  const double* ext;
  double* S_out;
  double persistence;
  double k, g1, g2, lat, gp_common, ep_common;
  double stn_sum, trn_sum;  // sums of the y_STN and y_TRN a step reads (output_sums, add_lanes)
  double w_gp_stn, w_d2_gp, w_d1_ep, w_gp_ep, w_p_vl, w_ep_vl, w_trn_vl, w_vl_trn, w_p_trn, w_vl_p;
};

// Euler update of nucleus nu on a block: a += (I - a) k, y = f(a), f a clamp since m > 0.
// The clamp, y < 0 ? 0 : (y > 1 ? 1 : y), is m = min(1, y) then max(0, m) (clamp01): the same
// value for every y, since where y < 0, m is y, and a NaN or a -0 passes through both as
// through the nested select. Two instructions where GCC made the select four (two compares,
// a blend, an and-not). kUnit (LoopModel::unit_weights(): the paper's slopes of 1 and
// thresholds of 0) leaves out the products by 1 and the differences with 0, which change no
// value (1 * x and x - 0 are x, bit for bit). kInputs: the input is stored (LoopState::input,
// the last step's inputs); a run of steps stores them at its last step only, since no step reads
// them (the striatal pass reads D1's and D2's lateral sums, which each step writes first).
template <int nu, bool kUnit, bool kInputs, class V>
ANIMAT_INLINE void euler(const Pass& c, int i, const V& input) {
  constexpr bool kSlopeOne = kUnit && nu != VL && nu != TRN, kEpsZero = kUnit && (nu == TRN || nu == P);
  const Nucleus& u = c.u[nu];
  if constexpr (kInputs) store(u.in + i, input);
  V a0;
  load(a0, u.a + i);
  const V ai = a0 + (input - a0) * c.k;
  store(u.a + i, ai);
  V yi = ai;
  if constexpr (!kEpsZero) yi = ai - u.eps;
  if constexpr (!kSlopeOne) yi = u.slope * yi;
  clamp01(yi);
  store(u.y + i, yi);
}
// w * v, or v where kUnit fixes w at 1 (the paper's unit weights: the same value).
#define ANIMAT_W(w, v) (kUnit ? (v) : (w) * (v))

// The three groups of nuclei on one block of channels starting at i (V: double, v2d, v4d or
// v8d), each group's inputs then its updates. Run in this order, every input reads outputs
// of the previous step only: the thalamic group reads EP/SNr (updated by the pallidal group
// after it), the pallidal group reads D1 and D2 (updated by the striatal group after it).
// The next step's STN and TRN sums (`next`) gain a block's new outputs lane by lane in channel
// order: the additions of output_sums's loop, in its order, so that the sums' chains run beside
// the passes instead of at the next step's start. The striatal pass adds both, from the y_STN
// and y_TRN the pallidal and thalamic passes stored: the two chains side by side in the one
// pass, where each chain in its own pass had held that pass to its pace (natively 5-13 % less
// time per step of BM_CoupledStepPersistence). Not at a run's last step (kInputs): the next
// run starts from output_sums.
template <class V>
ANIMAT_INLINE void add_lanes(double& next, const V& y) {
  if constexpr (std::is_same_v<V, double>)
    next += y;
  else
    for (int j = 0; j < static_cast<int>(sizeof(V) / sizeof(double)); ++j) next += y[j];
}
template <class V, bool kUnit, bool kInputs>
ANIMAT_INLINE void thalamic_block(const Pass& c, int i) {  // VL, TRN, P
  V yep, yvl, ytrn, yp;
  load(yep, c.u[EP].y + i), load(yvl, c.u[VL].y + i), load(ytrn, c.u[TRN].y + i), load(yp, c.u[P].y + i);
  const V in_vl = ANIMAT_W(c.w_p_vl, yp) - ANIMAT_W(c.w_ep_vl, yep) - c.w_trn_vl * (c.trn_sum - ytrn);
  const V in_trn = ANIMAT_W(c.w_vl_trn, yvl) + ANIMAT_W(c.w_p_trn, yp);
  const V in_p = ANIMAT_W(c.w_vl_p, yvl);
  euler<VL, kUnit, kInputs>(c, i, in_vl);
  euler<TRN, kUnit, kInputs>(c, i, in_trn);
  euler<P, kUnit, kInputs>(c, i, in_p);
}
// (-w) * y with w = 1 is -y for every finite y; only a NaN's sign bit could differ, and a NaN
// stops the run (NonFiniteState).
template <class V, bool kUnit, bool kInputs>
ANIMAT_INLINE void pallidal_block(const Pass& c, int i) {  // STN, GP, EP/SNr
  V sv, yd1, yd2, ygp;
  load(sv, c.S + i), load(yd1, c.u[D1].y + i), load(yd2, c.u[D2].y + i), load(ygp, c.u[GP].y + i);
  const V in_stn = sv - ANIMAT_W(c.w_gp_stn, ygp);
  const V in_gp = (kUnit ? -yd2 : -c.w_d2_gp * yd2) + c.gp_common;
  const V in_ep = (kUnit ? -yd1 : -c.w_d1_ep * yd1) - c.w_gp_ep * ygp + c.ep_common;
  euler<STN, kUnit, kInputs>(c, i, in_stn);
  euler<GP, kUnit, kInputs>(c, i, in_gp);
  euler<EP, kUnit, kInputs>(c, i, in_ep);
}
template <class V, bool kUnit, bool kInputs>
ANIMAT_INLINE void striatal_block(const Pass& c, int i, double& stn_next, double& trn_next) {  // D1, D2
  if constexpr (!kInputs) {  // this step's y_STN and y_TRN, into the next step's sums
    V y_stn, y_trn;
    load(y_stn, c.u[STN].y + i), load(y_trn, c.u[TRN].y + i);
    add_lanes(stn_next, y_stn);
    add_lanes(trn_next, y_trn);
  }
  V sv, l1, l2;
  load(sv, c.S + i), load(l1, c.u[D1].in + i), load(l2, c.u[D2].in + i);  // the lateral sums
  const V in_d1 = c.g1 * sv - c.lat * l1;
  const V in_d2 = c.g2 * sv - c.lat * l2;
  euler<D1, kUnit, kInputs>(c, i, in_d1);
  euler<D2, kUnit, kInputs>(c, i, in_d2);
}
#undef ANIMAT_W
// The salience of this step from the previous step's y_P (with persistence). A pass of its own:
// inside the thalamic pass, whose pointers already fill the registers, it cost 3x as much.
template <class V>
ANIMAT_INLINE void salience_block(const Pass& c, int i) {
  V ext, yp;
  load(ext, c.ext + i), load(yp, c.u[P].y + i);
  store(c.S_out + i, ext + c.persistence * yp);
}

// Calls f(tag, i) on the n channels in blocks: of Wide (v8d, v4d or v2d), then 4, 2 and 1
// channels; tag is a null V*, V the block's type.
template <class Wide, class F>
ANIMAT_INLINE void for_blocks(int n, F f) {
  constexpr int kWide = sizeof(Wide) / sizeof(double);
  int i = 0;
  for (; i + kWide <= n; i += kWide) f(static_cast<Wide*>(nullptr), i);
  if constexpr (kWide > 4)
    if (i + 4 <= n) f(static_cast<v4d*>(nullptr), i), i += 4;
  if constexpr (kWide > 2)
    if (i + 2 <= n) f(static_cast<v2d*>(nullptr), i), i += 2;
  for (; i < n; ++i) f(static_cast<double*>(nullptr), i);
}
#define ANIMAT_BLOCK_TYPE(tag) std::remove_pointer_t<decltype(tag)>

// The salience input of a loop's step: S itself, or (kPersist) S = ext + persistence * y_P
// computed by the step into S_out.
struct Salience {
  const double* S;
  const double* ext;
  double* S_out;
  double persistence;
};

// The sums of y_STN and y_TRN over the n channels, each in channel order from 0.0 (two
// independent chains in one loop): those of the state a run of steps starts from. With a
// compile-time count (kN > 0) the loop is unrolled: its additions read memory, without a counter.
template <int kN>
ANIMAT_INLINE void output_sums(Pass& c, int n) {
  double stn_sum = 0.0, trn_sum = 0.0;
  const double *y_stn = c.u[STN].y, *y_trn = c.u[TRN].y;
  if constexpr (kN > 0) {
#pragma GCC unroll 64
    for (int i = 0; i < kN; ++i) stn_sum += y_stn[i], trn_sum += y_trn[i];
  } else {
    for (int i = 0; i < n; ++i) stn_sum += y_stn[i], trn_sum += y_trn[i];
  }
  c.stn_sum = stn_sum, c.trn_sum = trn_sum;
}

// What a loop's steps read that does not change from step to step: the model's constants, the
// state's arrays, the salience's pointers, and the scale of the lateral sums as step_sums
// stores them (1 if already scaled). Set once for a run of steps (coupled_step), before the
// first step's STN and TRN sums (output_sums).
ANIMAT_INLINE void init_pass(Pass& c, const LoopModel& m, LoopState& s, const Salience& sal, bool persist) {
  const GprParams& p = m.params();
  for (int nu = 0; nu < kNucleusCount; ++nu)
    c.u[nu] = {s.a[nu].data(), s.y[nu].data(), s.input[nu].data(), p.transfer[nu].eps, p.transfer[nu].m};
  c.S = persist ? sal.S_out : sal.S;
  c.ext = sal.ext, c.S_out = sal.S_out, c.persistence = sal.persistence;
  const bool circular = m.shape() == LateralShape::Circular && m.channels() % 2 == 0;
  const bool pair = m.shape() == LateralShape::Uniform && m.channels() == 2;
  c.k = m.k(), c.g1 = 1.0 + p.dopamine, c.g2 = 1.0 - p.dopamine;
  c.lat = circular ? m.lateral_scale() : pair ? p.w_lateral : 1.0;
  c.w_gp_stn = p.w_gp_stn, c.w_d2_gp = p.w_d2_gp, c.w_d1_ep = p.w_d1_ep, c.w_gp_ep = p.w_gp_ep;
  c.w_p_vl = p.w_p_vl, c.w_ep_vl = p.w_ep_vl, c.w_trn_vl = p.w_trn_vl, c.w_vl_trn = p.w_vl_trn;
  c.w_p_trn = p.w_p_trn, c.w_vl_p = p.w_vl_p;
}

// The uniform lateral sum of 2 channels, unscaled: Eigen's y.sum() - y[i].
ANIMAT_INLINE void uniform_pair(const double* y, double* out) {
  const double total = y[0] + y[1];
  out[0] = total - y[0];
  out[1] = total - y[1];
}

// A step of a loop on its Pass (init_pass) in two halves: step_sums, the terms of the STN sum
// and the lateral sums, and step_passes, the passes, whose striatal pass also adds up the next
// step's STN and TRN sums (add_lanes). The lateral sums are sequential add chains; the coupled
// step starts the ventral loop's before the dorsal loop's step, so that the CPU overlaps them
// with that work.
template <int kN>
ANIMAT_INLINE void step_sums(const LoopModel& m, LoopState& s, Pass& c, double extra_ep_input) {
  auto& I = s.input;
  const GprParams& p = m.params();
  const int n = kN > 0 ? kN : m.channels();  // kN > 0: the loop's channels, a constant
  c.gp_common = p.w_stn_gp * c.stn_sum, c.ep_common = p.w_stn_ep * c.stn_sum + extra_ep_input;
  if (m.shape() == LateralShape::Circular && n % 2 == 0) {
    circular_pair(n, m.circle_distance_pairs().data(), c.u[D1].y, c.u[D2].y, c.u[D1].in, c.u[D2].in);
  } else if (m.shape() == LateralShape::Uniform && n == 2) {
    uniform_pair(c.u[D1].y, c.u[D1].in);
    uniform_pair(c.u[D2].y, c.u[D2].in);
  } else {
    lateral_sum(m, s.y[D1], I[D1]);
    lateral_sum(m, s.y[D2], I[D2]);
  }
}
template <class Wide, bool kPersist, bool kUnit, bool kInputs, int kN>
ANIMAT_INLINE void step_passes(const LoopModel& m, Pass& c) {
  const int n = kN > 0 ? kN : m.channels();
  double stn_next = 0.0, trn_next = 0.0;  // the next step's sums (add_lanes)
  if constexpr (kPersist)
    for_blocks<Wide>(n, [&c](auto tag, int i) ANIMAT_LAMBDA_INLINE { salience_block<ANIMAT_BLOCK_TYPE(tag)>(c, i); });
  for_blocks<Wide>(n, [&c](auto tag, int i) ANIMAT_LAMBDA_INLINE { thalamic_block<ANIMAT_BLOCK_TYPE(tag), kUnit, kInputs>(c, i); });
  for_blocks<Wide>(n, [&c](auto tag, int i) ANIMAT_LAMBDA_INLINE { pallidal_block<ANIMAT_BLOCK_TYPE(tag), kUnit, kInputs>(c, i); });
  for_blocks<Wide>(n, [&](auto tag, int i) ANIMAT_LAMBDA_INLINE {
    striatal_block<ANIMAT_BLOCK_TYPE(tag), kUnit, kInputs>(c, i, stn_next, trn_next);
  });
  c.stn_sum = stn_next, c.trn_sum = trn_next;
}

template <class Wide, bool kPersist, bool kUnit>
ANIMAT_INLINE void step_loop(const LoopModel& m, LoopState& s, const Salience& S, double extra_ep_input) {
  Pass c;
  init_pass(c, m, s, S, kPersist);
  output_sums<0>(c, m.channels());
  step_sums<0>(m, s, c, extra_ep_input);
  step_passes<Wide, kPersist, kUnit, true, 0>(m, c);
}

// The dorsal STN sum of the previous step as Eigen's sum() gives it: for one or two channels a
// single addition (the dorsal loop's 2), without Eigen's reduction set-up.
ANIMAT_INLINE double dorsal_stn_sum(const Eigen::ArrayXd& y) {
  const Eigen::Index n = y.size();
  return n == 1 ? y[0] : n == 2 ? y[0] + y[1] : y.sum();
}

// The coupled step: the dorsal STN of the previous step is read before the dorsal loop moves
// on, and feeds the ventral EP/SNr. Within a step neither loop reads what the other writes, so
// the ventral loop's sums go first, then the dorsal loop's step, then the ventral passes.
template <class Wide, bool kPersist, bool kUnit, bool kInputs, int kDorsalN, int kVentralN>
ANIMAT_INLINE void coupled_once(const CoupledModel& m, CoupledState& s, Pass& cd, Pass& cv, double w_trans_stn) {
  step_sums<kVentralN>(m.ventral, s.ventral, cv, w_trans_stn * dorsal_stn_sum(s.dorsal.y[STN]));
  step_sums<kDorsalN>(m.dorsal, s.dorsal, cd, 0.0);
  step_passes<Wide, kPersist, kUnit, kInputs, kDorsalN>(m.dorsal, cd);
  step_passes<Wide, kPersist, kUnit, kInputs, kVentralN>(m.ventral, cv);
}
// `steps` of them, each loop's Pass set once and its sums taken once; the inputs stored at the
// last (euler).
template <class Wide, bool kPersist, bool kUnit, int kDorsalN, int kVentralN>
ANIMAT_INLINE void coupled_steps(const CoupledModel& m, CoupledState& s, Pass& cd, Pass& cv, int steps) {
  const double w_trans_stn = m.ventral.params().w_trans_stn;
  for (int k = 1; k < steps; ++k)
    coupled_once<Wide, kPersist, kUnit, false, kDorsalN, kVentralN>(m, s, cd, cv, w_trans_stn);
  if (steps >= 1) coupled_once<Wide, kPersist, kUnit, true, kDorsalN, kVentralN>(m, s, cd, cv, w_trans_stn);
}
template <class Wide, bool kPersist, bool kUnit>
ANIMAT_INLINE void coupled_step(const CoupledModel& m, CoupledState& s, const Salience& dorsal,
                                const Salience& ventral, int steps) {
  Pass cd, cv;
  init_pass(cd, m.dorsal, s.dorsal, dorsal, kPersist);
  init_pass(cv, m.ventral, s.ventral, ventral, kPersist);
  // The simulation's 2 dorsal and 36 ventral channels as constants: the passes and sums without
  // the run-time counts' tests and tails. Any other pair of counts takes the run-time path.
  if (m.dorsal.channels() == 2 && m.ventral.channels() == 36) {
    output_sums<2>(cd, 2), output_sums<36>(cv, 36);
    coupled_steps<Wide, kPersist, kUnit, 2, 36>(m, s, cd, cv, steps);
  } else {
    output_sums<0>(cd, m.dorsal.channels()), output_sums<0>(cv, m.ventral.channels());
    coupled_steps<Wide, kPersist, kUnit, 0, 0>(m, s, cd, cv, steps);
  }
}

// One copy of the steps per target (baseline, AVX2, AVX-512), picked once from the CPU: a
// loop's step, the coupled step and the coupled step with persistence, each in two variants,
// [0] any parameters and [1] the paper's unit weights and slopes (kUnit), picked per call from
// LoopModel::unit_weights(). Under the sanitizers, and off GCC/x86-64, the baseline alone. (The
// baseline takes blocks of 2: a 4-lane vector in two SSE2 registers spills, and the step took
// 2.8x the time.)
struct StepFns {
  void (*loop[2])(const LoopModel&, LoopState&, const Salience&, double);
  void (*coupled[2])(const CoupledModel&, CoupledState&, const Salience&, const Salience&, int);
  void (*persistent[2])(const CoupledModel&, CoupledState&, const Salience&, const Salience&, int);
};
#define ANIMAT_STEP_COPIES(name, attr, Wide)                                                                  \
  template <bool kUnit>                                                                                      \
  attr void loop_##name(const LoopModel& m, LoopState& s, const Salience& S, double e) {                   \
    step_loop<Wide, false, kUnit>(m, s, S, e);                                                               \
  }                                                                                                          \
  template <bool kUnit>                                                                                      \
  attr void coupled_##name(const CoupledModel& m, CoupledState& s, const Salience& d, const Salience& v,   \
                            int steps) {                                                                     \
    coupled_step<Wide, false, kUnit>(m, s, d, v, steps);                                                     \
  }                                                                                                          \
  template <bool kUnit>                                                                                      \
  attr void persistent_##name(const CoupledModel& m, CoupledState& s, const Salience& d, const Salience& v, \
                               int steps) {                                                                  \
    coupled_step<Wide, true, kUnit>(m, s, d, v, steps);                                                      \
  }                                                                                                          \
  constexpr StepFns steps_##name{{loop_##name<false>, loop_##name<true>},                                  \
                                 {coupled_##name<false>, coupled_##name<true>},                            \
                                 {persistent_##name<false>, persistent_##name<true>}};
ANIMAT_STEP_COPIES(baseline, , v2d)
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
ANIMAT_STEP_COPIES(avx2, __attribute__((target("avx2"))), v4d)
ANIMAT_STEP_COPIES(avx512, __attribute__((target("arch=x86-64-v4"))), v8d)
const StepFns& pick_steps() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("x86-64-v4")) return steps_avx512;
  if (__builtin_cpu_supports("avx2")) return steps_avx2;
  return steps_baseline;
}
#else
const StepFns& pick_steps() { return steps_baseline; }
#endif
#undef ANIMAT_STEP_COPIES

const StepFns& picked_steps() {
  static const StepFns& picked = pick_steps();
  return picked;
}

}  // namespace

void step(const LoopModel& m, LoopState& s, const Eigen::ArrayXd& S, double extra_ep_input) {
  assert(S.size() == m.channels());
  picked_steps().loop[m.unit_weights()](m, s, {S.data(), nullptr, nullptr, 0.0}, extra_ep_input);
}

void step(const CoupledModel& m, CoupledState& s, const Eigen::ArrayXd& dorsal_salience,
          const Eigen::ArrayXd& ventral_salience) {
  assert(dorsal_salience.size() == m.dorsal.channels() && ventral_salience.size() == m.ventral.channels());
  const bool unit = m.dorsal.unit_weights() && m.ventral.unit_weights();
  picked_steps().coupled[unit](m, s, {dorsal_salience.data(), nullptr, nullptr, 0.0},
                               {ventral_salience.data(), nullptr, nullptr, 0.0}, 1);
}

void step_with_persistence(const CoupledModel& m, CoupledState& s, const Eigen::ArrayXd& dorsal_external,
                           const Eigen::ArrayXd& ventral_external, double dorsal_persistence,
                           double ventral_persistence, Eigen::ArrayXd& dorsal_salience,
                           Eigen::ArrayXd& ventral_salience, int steps) {
  assert(dorsal_external.size() == m.dorsal.channels() && ventral_external.size() == m.ventral.channels());
  if (steps < 1) return;
  dorsal_salience.resize(m.dorsal.channels());  // (no-ops at the right size)
  ventral_salience.resize(m.ventral.channels());
  const bool unit = m.dorsal.unit_weights() && m.ventral.unit_weights();
  picked_steps().persistent[unit](m, s, {nullptr, dorsal_external.data(), dorsal_salience.data(), dorsal_persistence},
                                  {nullptr, ventral_external.data(), ventral_salience.data(), ventral_persistence},
                                  steps);
}

}  // namespace animat::bg
