// The tests the paper used (section "Experiments"):
//   experiment 1: the Mann-Whitney U test with its exact p (two-sided), on survival times;
//   experiment 3.1: Fisher's exact test (two-sided) on a 2x2 table of choices.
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

}  // namespace animat::sim
