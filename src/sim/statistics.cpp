#include "sim/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace animat::sim {

MannWhitney mann_whitney_exact(const std::vector<double>& x, const std::vector<double>& y) {
  const int n1 = static_cast<int>(x.size()), n2 = static_cast<int>(y.size()), n = n1 + n2;
  MannWhitney r;
  if (n1 == 0 || n2 == 0) return r;
  // Doubled midranks keep every rank sum an integer.
  std::vector<std::pair<double, int>> all;
  for (double v : x) all.push_back({v, 0});
  for (double v : y) all.push_back({v, 1});
  std::sort(all.begin(), all.end(), [](auto& p, auto& q) { return p.first < q.first; });
  std::vector<int> rank2(n);
  for (int i = 0; i < n;) {
    int j = i;
    while (j < n && all[j].first == all[i].first) ++j;
    for (int k = i; k < j; ++k) rank2[k] = i + 1 + j;  // 2 * mean of ranks i+1..j
    i = j;
  }
  long r1 = 0;
  for (int k = 0; k < n; ++k)
    if (all[k].second == 0) r1 += rank2[k];
  // U = R1 - n1 (n1 + 1) / 2, in doubled units: U2 = r1 - n1 (n1 + 1).
  const long offset2 = static_cast<long>(n1) * (n1 + 1);
  r.u = (r1 - offset2) / 2.0;
  r.u_min = std::min(r.u, static_cast<double>(n1) * n2 - r.u);
  // Count, over all C(n, n1) ways to pick the first sample's positions, the doubled rank sum.
  const int max_sum = 2 * n * (n + 1) / 2 + 1;
  std::vector<std::vector<double>> ways(n1 + 1, std::vector<double>(max_sum + 1, 0.0));
  ways[0][0] = 1.0;
  for (int k = 0; k < n; ++k)
    for (int c = std::min(k + 1, n1); c >= 1; --c)
      for (int s = max_sum; s >= rank2[k]; --s) ways[c][s] += ways[c - 1][s - rank2[k]];
  double total = 0, le = 0, ge = 0, extreme = 0;
  const double mean2 = static_cast<double>(n1) * (n + 1);  // E[doubled R1]
  const double dev = std::abs(r1 - mean2);
  for (int s = 0; s <= max_sum; ++s) {
    const double w = ways[n1][s];
    if (w == 0) continue;
    total += w;
    if (s <= r1) le += w;
    if (s >= r1) ge += w;
    if (std::abs(s - mean2) >= dev - 1e-9) extreme += w;
  }
  r.p_less = le / total;
  r.p_greater = ge / total;
  r.p_two_sided = std::min(1.0, extreme / total);
  return r;
}

namespace {
double log_choose(int n, int k) { return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0); }
}  // namespace

double fisher_exact_two_sided(int a, int b, int c, int d) {
  const int r1 = a + b, r2 = c + d, c1 = a + c, n = r1 + r2;
  auto logp = [&](int x) { return log_choose(r1, x) + log_choose(r2, c1 - x) - log_choose(n, c1); };
  const double lp_obs = logp(a);
  double p = 0;
  for (int x = std::max(0, c1 - r2); x <= std::min(r1, c1); ++x) {
    const double lp = logp(x);
    if (lp <= lp_obs + 1e-7) p += std::exp(lp);  // relative tolerance for equal probabilities
  }
  return std::min(1.0, p);
}

Summary summarize(std::vector<double> v) {
  Summary s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(ss / (v.size() - 1)) : 0.0;
  return s;
}

Interval wilson_interval(int k, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double p = static_cast<double>(k) / n, z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1 + z2 / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / (1 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

namespace {
// P(B <= k) for B ~ Binomial(n, 1/2).
double binomial_half_cdf(int k, int n) {
  double p = 0;
  for (int i = 0; i <= k; ++i) p += std::exp(log_choose(n, i) - n * std::log(2.0));
  return std::min(1.0, p);
}
}  // namespace

MedianInterval median_interval(std::vector<double> v, double level) {
  MedianInterval m;
  const int n = static_cast<int>(v.size());
  if (n == 0) return m;
  std::sort(v.begin(), v.end());
  int l = 1;  // rank 1 (the range) has coverage 1 - 2 / 2^n
  while (l + 1 <= (n + 1) / 2 && 1 - 2 * binomial_half_cdf(l, n) >= level) ++l;
  m.lower_rank = l;
  m.coverage = 1 - 2 * binomial_half_cdf(l - 1, n);
  m.lo = v[l - 1];
  m.hi = v[n - l];
  return m;
}

double sign_test_two_sided(int above, int below) {
  const int n = above + below;
  if (n == 0) return 1.0;
  return std::min(1.0, 2 * binomial_half_cdf(std::min(above, below), n));
}

namespace {
// Continued fraction of the regularised incomplete beta (modified Lentz).
double beta_fraction(double a, double b, double x) {
  const double tiny = 1e-300;
  double c = 1, d = 1 - (a + b) * x / (a + 1);
  d = 1 / (std::abs(d) < tiny ? tiny : d);
  double h = d;
  for (int m = 1; m <= 300; ++m) {
    for (int odd = 0; odd < 2; ++odd) {
      const double num = odd ? -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1))
                             : m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m));
      d = 1 + num * d;
      d = 1 / (std::abs(d) < tiny ? tiny : d);
      c = 1 + num / c;
      if (std::abs(c) < tiny) c = tiny;
      h *= d * c;
      if (odd && std::abs(d * c - 1) < 1e-15) return h;
    }
  }
  return h;
}

// I_x(a, b).
double regularized_beta(double a, double b, double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log(1 - x));
  if (x < (a + 1) / (a + b + 2)) return front * beta_fraction(a, b, x) / a;
  return 1 - front * beta_fraction(b, a, 1 - x) / b;
}
}  // namespace

double student_t_two_sided(double t, double df) {
  if (!(df > 0) || !std::isfinite(t)) return std::isinf(t) ? 0.0 : 1.0;
  return regularized_beta(df / 2, 0.5, df / (df + t * t));
}

double welch_t_two_sided(double mean1, double sd1, int n1, double mean2, double sd2, int n2) {
  if (n1 < 2 || n2 < 2) return 1.0;
  const double v1 = sd1 * sd1 / n1, v2 = sd2 * sd2 / n2;
  if (v1 + v2 <= 0) return mean1 == mean2 ? 1.0 : 0.0;
  const double t = (mean1 - mean2) / std::sqrt(v1 + v2);
  const double df = (v1 + v2) * (v1 + v2) / (v1 * v1 / (n1 - 1) + v2 * v2 / (n2 - 1));
  return student_t_two_sided(t, df);
}

}  // namespace animat::sim
