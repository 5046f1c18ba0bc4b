// The report's charts, built from outcomes (no drawing here: report/chart.hpp draws them), so
// that tests can check exactly what each figure plots (its CSV) on small synthetic rows.
//   experiment_chart   one seed: exp 1 survival per run with our median [95 % CI] and the
//                      paper's median and range; exp 2.2 forgetting times with mean ± sd
//                      beside the paper's; choice experiments: the share choosing E_P1 (T-maze:
//                      left) per row, ours and the paper's, each with its Wilson 95 % interval;
//   seeds_chart        many seeds: per row, one point per seed and the pooled value with its
//                      95 % interval, beside the paper's value.
#pragma once
#include <vector>

#include "report/chart.hpp"
#include "report/report.hpp"

namespace animat::report {

DotChart experiment_chart(const ExperimentOutcome& o);
std::string experiment_title(const std::string& name);  // "Experiment 2.1 (new resource)"
// The outcomes of one experiment at every seed (same plan shape).
DotChart seeds_chart(const std::vector<const ExperimentOutcome*>& per_seed);

// Pooled value of one row over seeds with its 95 % interval and the per-seed values, as drawn
// by seeds_chart and printed in the report's robustness table.
struct Pooled {
  std::string row;
  std::string what;  // "share E_P1", "median survival (s)", "mean forgetting time (s)"
  std::vector<double> per_seed;
  double value = 0, lo = kNone, hi = kNone;
  int k = -1, n = 0;  // pooled counts for shares (k of n), else -1
  double paper = kNone;
  std::string vs_paper = {};  // the pooled value tested against the paper's row (sim/analysis wording)
};
std::vector<Pooled> pool_over_seeds(const std::vector<const ExperimentOutcome*>& per_seed);

}  // namespace animat::report
