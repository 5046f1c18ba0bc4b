// The statistics of the paper's experiments against textbook values.
#include <gtest/gtest.h>

#include "sim/statistics.hpp"

using namespace animat::sim;

TEST(MannWhitney, CompleteSeparationSmallSamples) {
  // n1 = n2 = 3, complete separation: P(U = 0) = 1 / C(6,3) = 1/20, two-sided 0.1.
  auto r = mann_whitney_exact({1, 2, 3}, {4, 5, 6});
  EXPECT_DOUBLE_EQ(r.u, 0.0);
  EXPECT_NEAR(r.p_less, 0.05, 1e-12);
  EXPECT_NEAR(r.p_two_sided, 0.1, 1e-12);
  // n1 = n2 = 10, complete separation: 2 / C(20,10) = 2 / 184756.
  std::vector<double> a, b;
  for (int i = 0; i < 10; ++i) a.push_back(i), b.push_back(100 + i);
  auto s = mann_whitney_exact(b, a);
  EXPECT_DOUBLE_EQ(s.u, 100.0);
  EXPECT_DOUBLE_EQ(s.u_min, 0.0);
  EXPECT_NEAR(s.p_two_sided, 2.0 / 184756.0, 1e-15);
}

// Published critical values for n1 = n2 = 10 (two-tailed): U <= 23 at alpha 0.05,
// U <= 16 at alpha 0.01. So P(U <= 16) <= 0.005 < P(U <= 17), P(U <= 23) <= 0.025 < P(U <= 24).
TEST(MannWhitney, CriticalValuesForTenAndTen) {
  auto p_le = [](int u) {
    // Build samples with exactly U = u: x ranks chosen so that #(x > y) = u.
    std::vector<double> x, y;
    for (int j = 0; j < 10; ++j) y.push_back(j + 0.5);
    // first sample: u "wins" put on the largest x values
    int left = u;
    for (int i = 0; i < 10; ++i) {
      int wins = std::min(left, 10);
      left -= wins;
      // x > y_j exactly for j < wins; distinct values (no ties: the tables assume none)
      x.push_back(wins == 0 ? -1.0 - i : wins + 0.01 * i);
    }
    auto r = mann_whitney_exact(x, y);
    EXPECT_DOUBLE_EQ(r.u, u);
    return r.p_less;
  };
  EXPECT_LE(p_le(16), 0.005);
  EXPECT_GT(p_le(17), 0.005);
  EXPECT_LE(p_le(23), 0.025);
  EXPECT_GT(p_le(24), 0.025);
}

TEST(MannWhitney, TiesUseMidranks) {
  // x = {1, 2, 2}, y = {2, 3}: U_x = #(x>y) + 0.5 #(x==y) = 0 + 0.5 * 2 = 1.
  auto r = mann_whitney_exact({1, 2, 2}, {2, 3});
  EXPECT_DOUBLE_EQ(r.u, 1.0);
  EXPECT_GT(r.p_two_sided, 0.0);
  EXPECT_LE(r.p_two_sided, 1.0);
  // All values tied: no evidence at all.
  EXPECT_DOUBLE_EQ(mann_whitney_exact({5, 5}, {5, 5, 5}).p_two_sided, 1.0);
}

TEST(Fisher, LadyTastingTea) {
  // Fisher (1935): [[3,1],[1,3]], two-sided p = 34/70 = 0.4857.
  EXPECT_NEAR(fisher_exact_two_sided(3, 1, 1, 3), 34.0 / 70.0, 1e-12);
  EXPECT_NEAR(fisher_exact_two_sided(4, 0, 0, 4), 2.0 / 70.0, 1e-12);
}

TEST(Fisher, PaperTable3) {
  // Table 3: E_P = 0.1: E_P1 13, E_P2 7; E_P = 0.5: E_P1 2, E_P2 18. The paper says p < 0.01.
  // Hypergeometric sum computed by hand (margins 20/20, 15/25): 0.000771628.
  const double p = fisher_exact_two_sided(13, 7, 2, 18);
  EXPECT_NEAR(p, 0.000771628, 1e-8);
  EXPECT_LT(p, 0.01);
}

TEST(Summary, MeanSdMedian) {
  auto s = summarize({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, 2.138089935, 1e-8);
  EXPECT_DOUBLE_EQ(s.median, 4.5);
  EXPECT_DOUBLE_EQ(s.min, 2);
  EXPECT_DOUBLE_EQ(s.max, 9);
}

TEST(Wilson, TextbookValues) {
  // 13 / 15: Wilson 95 % [0.6212, 0.9626] (Newcombe 1998's method 3).
  const Interval a = wilson_interval(13, 15);
  EXPECT_NEAR(a.lo, 0.6212, 5e-4);
  EXPECT_NEAR(a.hi, 0.9626, 5e-4);
  // 0 / 10: [0, 0.2775]; 10 / 10 mirrors it.
  EXPECT_DOUBLE_EQ(wilson_interval(0, 10).lo, 0.0);
  EXPECT_NEAR(wilson_interval(0, 10).hi, 0.2775, 5e-4);
  EXPECT_NEAR(wilson_interval(10, 10).lo, 1 - 0.2775, 5e-4);
  const Interval none = wilson_interval(0, 0);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_EQ(none.hi, 1.0);
}

TEST(MedianInterval, OrderStatisticRanks) {
  // n = 10: P(B <= 1) = 11/1024, P(B <= 2) = 56/1024 > 0.025: ranks 2 and 9, coverage 0.9785.
  std::vector<double> v{9, 1, 8, 2, 7, 3, 6, 4, 5, 10};
  const MedianInterval m = median_interval(v);
  EXPECT_EQ(m.lower_rank, 2);
  EXPECT_EQ(m.lo, 2);
  EXPECT_EQ(m.hi, 9);
  EXPECT_NEAR(m.coverage, 1 - 22.0 / 1024, 1e-12);
  // n = 20: ranks 6 and 15 (P(B <= 5) = 0.0207).
  std::vector<double> w;
  for (int i = 1; i <= 20; ++i) w.push_back(i);
  EXPECT_EQ(median_interval(w).lower_rank, 6);
  EXPECT_EQ(median_interval(w).hi, 15);
  // n = 5: no 95 % interval exists; the range, coverage 1 - 2/32.
  const MedianInterval s = median_interval({3, 1, 2, 5, 4});
  EXPECT_EQ(s.lo, 1);
  EXPECT_EQ(s.hi, 5);
  EXPECT_NEAR(s.coverage, 1 - 2.0 / 32, 1e-12);
}

TEST(SignTest, ExactBinomial) {
  EXPECT_NEAR(sign_test_two_sided(10, 0), 2.0 / 1024, 1e-15);
  EXPECT_NEAR(sign_test_two_sided(2, 8), 2 * 56.0 / 1024, 1e-12);
  EXPECT_DOUBLE_EQ(sign_test_two_sided(5, 5), 1.0);
  EXPECT_DOUBLE_EQ(sign_test_two_sided(0, 0), 1.0);
}

TEST(StudentT, CriticalValues) {
  // Table values: t(0.975, 10) = 2.228139, t(0.995, 10) = 3.169273, t(0.975, 1) = 12.7062.
  EXPECT_NEAR(student_t_two_sided(2.228139, 10), 0.05, 1e-6);
  EXPECT_NEAR(student_t_two_sided(-3.169273, 10), 0.01, 1e-6);
  EXPECT_NEAR(student_t_two_sided(12.7062, 1), 0.05, 1e-5);
  EXPECT_DOUBLE_EQ(student_t_two_sided(0, 5), 1.0);
}

TEST(Welch, FromSummaries) {
  // Equal sds and sizes: Welch equals Student with df = 2n - 2. Means 0 and 1, sd 1, n = 6:
  // t = 1 / sqrt(1/3) = 1.7321, df = 10, p = 0.113937 (numerical quadrature of the t density).
  EXPECT_NEAR(welch_t_two_sided(0, 1, 6, 1, 1, 6), 0.113937, 1e-6);
  EXPECT_DOUBLE_EQ(welch_t_two_sided(1, 1, 1, 2, 1, 6), 1.0);
}
