#include "sim/paper.hpp"

namespace animat::sim {

const PaperResults& paper_results() {
  static const PaperResults r = [] {
    PaperResults p;
    p.choices = {
        {"exp2_new", row::kWPlan065, 13, 2, "Table 2 (W_plan 0.65, W_taxon 0.55)"},
        {"exp2_new", row::kWPlan055, 7, 8, "Table 2 (W_plan 0.55, W_taxon 0.55)"},
        {"exp2_new", row::kWPlan045, 2, 13, "Table 2 (W_plan 0.45, W_taxon 0.55)"},
        {"exp2_new", row::kNoEp2, 10, 0, "text of 2.1: ten tests, \"goes directly to E_P1\""},
        {"exp3_danger", row::kDangerEp01, 13, 7, "Table 3 (F 0.2, E_P 0.1)"},
        {"exp3_danger", row::kDangerEp05, 2, 18, "Table 3 (F 0.2, E_P 0.5)"},
        {"exp3_danger", row::kNoDangerEp05, -1, -1, "text of 3.1: \"systematically chooses ... E_P1\", no count"},
        {"exp3_danger", row::kNoDangerEp01, -1, -1, "text of 3.1: \"systematically chooses ... E_P1\", no count"},
        {"exp3_tmaze", row::kTmaze1, 3, 12, "Table 4 (ratio 1)"},
        {"exp3_tmaze", row::kTmaze15, 4, 11, "Table 4 (ratio 1.5)"},
        {"exp3_tmaze", row::kTmaze2, 8, 7, "Table 4 (ratio 2)"},
    };
    p.exp1_a = {14431.5, 2531, 17274, 10};
    p.exp1_b = {4908.0, 2518, 8831, 10};
    p.exp1_u = 15;
    p.exp1_p = "< 0.01";
    p.exp2_exhausted_runs = 15;
    p.exp2_exhausted_reached = 15;
    p.forget_mean_s = 178;
    p.forget_sd_s = 78;
    p.forget_max_s = 300;
    p.direct_path_s = 46;
    p.exp3_fisher_p = "< 0.01";
    return p;
  }();
  return r;
}

const PaperChoice* paper_choice(const std::string& experiment, const std::string& row) {
  for (const auto& c : paper_results().choices)
    if (c.experiment == experiment && c.row == row) return &c;
  return nullptr;
}

}  // namespace animat::sim
