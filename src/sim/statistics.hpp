// The tests the paper used (section "Experiments"):
//   experiment 1: the Mann-Whitney U test with its exact p (two-sided), on survival times;
//   experiment 3.1: Fisher's exact test (two-sided) on a 2x2 table of choices.
// And what the report adds (issue 15): 95 % intervals on shares (Wilson score) and on medians
// (exact order-statistic interval: the ranks come from Binomial(n, 1/2), no bootstrap, so the
// interval is reproducible and its coverage is known), the exact sign test of a sample against
// a fixed median, and Welch's t-test from two summaries (mean, sd, n) for the paper's exp 2.2,
// which gives only its mean and sd.
// Exact: the U distribution is enumerated (ties handled with midranks, the permutation
// distribution of the rank sum given the tied values), not approximated by a normal law.
#pragma once
#include <vector>

namespace animat::sim {

struct MannWhitney {
  double u = 0;         // U of the first sample: #(x_i > y_j) + 0.5 #(x_i == y_j)
  double u_min = 0;     // min(U, n1 n2 - U), the value tables print
  double p_two_sided = 1;
  double p_less = 1;     // P(U <= u_observed): first sample tends to be smaller
  double p_greater = 1;  // P(U >= u_observed)
};

// Exact test; samples of up to a few hundred values in total.
MannWhitney mann_whitney_exact(const std::vector<double>& x, const std::vector<double>& y);

// Two-sided Fisher exact p for [[a, b], [c, d]]: the sum of the probabilities of all tables
// with the same margins that are no more probable than the observed one.
double fisher_exact_two_sided(int a, int b, int c, int d);

struct Summary {
  double mean = 0, sd = 0, median = 0, min = 0, max = 0;
  int n = 0;
};
Summary summarize(std::vector<double> v);  // sd with n - 1; empty input gives n = 0

struct Interval {
  double lo = 0, hi = 0;
};
constexpr double kZ95 = 1.959963984540054;  // two-sided 95 % normal quantile

// Wilson score interval of the share k / n (n = 0 gives [0, 1]).
Interval wilson_interval(int k, int n, double z = kZ95);

// Exact distribution-free interval for the median: [x_(l), x_(n+1-l)] with the largest l whose
// coverage 1 - 2 P(B <= l - 1), B ~ Binomial(n, 1/2), is at least `level`. Below n = 6 no
// such l exists at 95 %: the interval is the sample range and `coverage` says what it holds.
struct MedianInterval {
  double lo = 0, hi = 0;
  double coverage = 0;    // the interval's exact coverage probability
  int lower_rank = 0;     // l (1-based); the upper rank is n + 1 - l
};
MedianInterval median_interval(std::vector<double> v, double level = 0.95);

// Exact two-sided sign test: `above` and `below` values on either side of a fixed median
// (values equal to it are dropped by the caller); p = min(1, 2 P(B <= min)).
double sign_test_two_sided(int above, int below);

// Two-sided p of Student's t with `df` degrees of freedom (df may be fractional).
double student_t_two_sided(double t, double df);

// Welch's unequal-variance t-test from two summaries; p two-sided (1 when undefined).
double welch_t_two_sided(double mean1, double sd1, int n1, double mean2, double sd2, int n2);

}  // namespace animat::sim
