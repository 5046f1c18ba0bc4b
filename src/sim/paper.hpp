// The paper's published results (Girard et al. 2005, /work/shared/seed: the text; MODEL.md §6),
// the one table that the analysis and the report read. Each entry says where in the paper it
// is printed. Counts the paper states only in words are marked as such: the exp 2.1 control
// ("ten tests ... results in a repeatable behavior ... it goes directly to E_P1") is taken as
// 10 / 0; the exp 3.1 control without the danger ("systematically chooses the closest
// resource") gives no count and cannot be tested against.
#pragma once
#include <string>
#include <vector>

namespace animat::sim {

// Our row labels of the choice experiments, named once: plan_experiment builds them from the
// scenes' protocol rows (exp3_danger's prefixed "DA, " / "no DA, "; the T-maze's are the scene
// names), the table below keys the paper's counts by them, the analysis and the report's
// criteria pick rows by them. sim_test checks that every row of the table is a row of its plan.
namespace row {
inline constexpr const char* kWPlan065 = "W_plan 0.65";
inline constexpr const char* kWPlan055 = "W_plan 0.55";
inline constexpr const char* kWPlan045 = "W_plan 0.45";
inline constexpr const char* kNoEp2 = "control, no E_P2";
inline constexpr const char* kDangerEp01 = "DA, E_P 0.1";
inline constexpr const char* kDangerEp05 = "DA, E_P 0.5";
inline constexpr const char* kNoDangerEp05 = "no DA, E_P 0.5";
inline constexpr const char* kNoDangerEp01 = "no DA, E_P 0.1";
inline constexpr const char* kTmaze1 = "exp3_tmaze_1";
inline constexpr const char* kTmaze15 = "exp3_tmaze_1.5";
inline constexpr const char* kTmaze2 = "exp3_tmaze_2";
}  // namespace row

// The labels the choice experiments' scenes give their two E_P resources (exp 2: E_P1 and E_P2;
// exp 3.1: the nearer E_P1 and the farther E_P2; the T-maze: Ep1 left, Ep2 right), named once:
// a test's `choice` in runs.csv is one of them, results.json counts by them, and the report's
// criteria read those counts. sim_test checks that every such scene has both.
namespace choice {
inline constexpr const char* kFirst = "Ep1";
inline constexpr const char* kSecond = "Ep2";
}  // namespace choice

struct PaperChoice {
  std::string experiment;  // exp2_new, exp3_danger, exp3_tmaze
  std::string row;         // our row label (sim::plan_experiment)
  int first = -1, second = -1;  // E_P1 / E_P2 (T-maze: left / right); -1: no count given
  std::string source;           // where the paper prints it
};

struct PaperSurvival {
  double median_s = 0, min_s = 0, max_s = 0;
  int runs = 0;
};

struct PaperResults {
  std::vector<PaperChoice> choices;
  // Experiment 1 (Table 1): survival of conditions A (taxon + planning) and B (taxon only).
  PaperSurvival exp1_a, exp1_b;
  double exp1_u = 0;
  std::string exp1_p;  // as printed
  // Experiment 2.2 (text of section "Exhausted resources").
  int exp2_exhausted_runs = 0, exp2_exhausted_reached = 0;
  double forget_mean_s = 0, forget_sd_s = 0, forget_max_s = 0, direct_path_s = 0;
  std::string exp3_fisher_p;  // Table 3, as printed
};

const PaperResults& paper_results();
// The paper's counts for our row `row` of `experiment`, or nullptr.
const PaperChoice* paper_choice(const std::string& experiment, const std::string& row);

}  // namespace animat::sim
