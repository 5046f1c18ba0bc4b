// The analysis half of an experiment: the paper's numbers (sim/paper.hpp) beside ours, row by
// row, with 95 % intervals (Wilson on shares, exact order-statistic on medians), a test of our
// row against the paper's row (Fisher's exact test on the choice counts; for exp 1, where the
// paper prints only medians and ranges, the exact sign test of our runs against its median;
// for exp 2.2, Welch's t-test from its mean and sd), and the paper's own test recomputed on our
// data (Mann-Whitney U, Fisher). A row is "consistent with the paper" when that test's p is at
// least 0.05, else "differs, p = ..." (no correction for the number of rows: a reader who wants
// one can apply it to the printed p values).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/document.hpp"
#include "sim/experiment.hpp"

namespace animat::sim {

struct Analysis {
  nlohmann::ordered_json results;  // results.json
  Document doc;                    // the tables, paper beside ours, and the tests
  std::string markdown;            // doc.markdown() (results.md, printed by `animat experiment`)
};
Analysis analyse(const std::string& name, const std::vector<RunRow>& rows, const ExperimentPlan& plan);

// Writes runs.csv, results.json and results.md into out_dir (atomically).
void write_experiment_outputs(const std::string& out_dir, const std::vector<RunRow>& rows, const Analysis& a);

// Choice counts of one row (exp 2.1, 3.1, 3.2): first = Ep1 (T-maze: left), second = Ep2.
struct ChoiceRow {
  std::string label;
  int runs = 0, first = 0, second = 0, other = 0;
};
std::vector<ChoiceRow> choice_rows(const std::vector<RunRow>& rows, const ExperimentPlan& plan);
// The verdict of a row's counts against the paper's row of the same label (Fisher's exact test
// on the decided runs, or what can be said where the paper gives no count).
std::string choice_vs_paper(const ChoiceRow& c, const std::string& experiment);
// Exact sign test of survival times against the paper's median. The paper's exp 1 A median
// exceeds our cap, so the reference is min(median, cap), and a run at the cap counts as above.
double sign_test_vs_median(const std::vector<double>& v, double median, double cap);
// Survival times of one row (exp 1: 0 = A, 1 = B), in run order.
std::vector<double> survival_of(const std::vector<RunRow>& rows, int row);

// Shared wording of the tables.
std::string fmt(double v, int prec = 1);
std::string fmt_p(double p);                      // three significant digits
std::string share_text(int k, int n);             // "13/15 = 0.87 [0.62, 0.96]"
std::string verdict(double p, const std::string& test);  // "consistent with the paper (Fisher p = 0.45)"

}  // namespace animat::sim
