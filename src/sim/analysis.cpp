#include "sim/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/csv.hpp"
#include "core/errors.hpp"
#include "sim/paper.hpp"
#include "sim/paths.hpp"
#include "sim/statistics.hpp"

namespace animat::sim {

namespace fs = std::filesystem;

const char* const kConsistentMeans =
    "\"Consistent\" only says that the test found no difference at the 5 % level: with few runs it cannot find much, so read it "
    "with the intervals.";

std::string fmt(double v, int prec) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(prec);
  s << v;
  return s.str();
}

std::string fmt_p(double p) {
  std::ostringstream s;
  s.precision(3);
  s << p;
  return s.str();
}

std::string share_text(int k, int n) {
  if (n == 0) return "0/0";
  const Interval ci = wilson_interval(k, n);
  return std::to_string(k) + "/" + std::to_string(n) + " = " + fmt(static_cast<double>(k) / n, 2) + " [" + fmt(ci.lo, 2) + ", " +
         fmt(ci.hi, 2) + "]";
}

std::string verdict(double p, const std::string& test) {
  if (p >= 0.05) return "consistent with the paper (" + test + " p = " + fmt_p(p) + ")";
  return "differs, " + test + " p = " + fmt_p(p);
}

std::vector<ChoiceRow> choice_rows(const std::vector<RunRow>& rows, const ExperimentPlan& plan) {
  std::vector<ChoiceRow> out(plan.row_labels.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i].label = plan.row_labels[i];
  for (const auto& r : rows) {
    if (r.row < 0 || r.row >= static_cast<int>(out.size())) continue;
    ChoiceRow& c = out[r.row];
    ++c.runs;
    if (r.choice == choice::kFirst) ++c.first;
    else if (r.choice == choice::kSecond) ++c.second;
    else ++c.other;
  }
  return out;
}

std::vector<double> survival_of(const std::vector<RunRow>& rows, int row) {
  std::vector<double> v;
  for (const auto& r : rows)
    if (r.row == row) v.push_back(r.survival_s);
  return v;
}

namespace {

nlohmann::ordered_json interval_json(const Interval& i) { return {i.lo, i.hi}; }

}  // namespace

double sign_test_vs_median(const std::vector<double>& v, double median, double cap) {
  const double ref = std::min(median, cap);
  int above = 0, below = 0;
  for (double x : v) {
    if (ref >= cap - 1e-6) x >= cap - 1e-6 ? ++above : ++below;
    else if (x > ref) ++above;
    else if (x < ref) ++below;
  }
  return sign_test_two_sided(above, below);
}

namespace {

Analysis analyse_exp1(const std::vector<RunRow>& rows, const ExperimentPlan& plan) {
  Analysis a;
  const PaperResults& paper = paper_results();
  const std::vector<double> A = survival_of(rows, 0), B = survival_of(rows, 1);
  const double cap = plan.scenes.empty() ? 14400 : plan.scenes[0].protocol.max_duration_s;
  auto capped = [&](const std::vector<double>& v) { return std::count_if(v.begin(), v.end(), [&](double x) { return x >= cap - 1e-6; }); };
  const MannWhitney mw = mann_whitney_exact(A, B);
  a.results["experiment"] = "exp1";
  a.results["cap_s"] = cap;
  Table t{{"condition", "paper median (range)", "our median [95 % CI] (range)", "runs reaching the cap", "vs paper (sign test on its median)"}, {}};
  for (int c = 0; c < 2; ++c) {
    const std::vector<double>& v = c == 0 ? A : B;
    const PaperSurvival& p = c == 0 ? paper.exp1_a : paper.exp1_b;
    const Summary s = summarize(v);
    const MedianInterval mi = median_interval(v);
    const double sp = sign_test_vs_median(v, p.median_s, cap);
    a.results[c == 0 ? "A" : "B"] = {{"runs", s.n}, {"median_s", s.median}, {"median_ci_s", {mi.lo, mi.hi}}, {"median_ci_coverage", mi.coverage},
                                     {"min_s", s.min}, {"max_s", s.max}, {"reached_cap", capped(v)}, {"survival_s", v},
                                     {"sign_test_vs_paper_p", sp}};
    t.rows.push_back({kExp1RowLabels[c], fmt(p.median_s) + " (" + fmt(p.min_s, 0) + " : " + fmt(p.max_s, 0) + ")",
                      fmt(s.median) + " [" + fmt(mi.lo, 0) + ", " + fmt(mi.hi, 0) + "] (" + fmt(s.min, 0) + " : " + fmt(s.max, 0) + ")",
                      std::to_string(capped(v)) + " / " + std::to_string(s.n), s.n ? verdict(sp, "sign test") : "-"});
  }
  t.rows.push_back({"Mann-Whitney U, A vs B", "U = " + fmt(paper.exp1_u, 0) + ", p " + paper.exp1_p,
                    "U = " + fmt(mw.u_min) + ", exact p = " + fmt_p(mw.p_two_sided), "", ""});
  a.results["mann_whitney"] = {{"U", mw.u_min}, {"U_A", mw.u}, {"p_two_sided_exact", mw.p_two_sided}};
  a.results["paper"] = {{"A", {{"median_s", paper.exp1_a.median_s}, {"min_s", paper.exp1_a.min_s}, {"max_s", paper.exp1_a.max_s}}},
                        {"B", {{"median_s", paper.exp1_b.median_s}, {"min_s", paper.exp1_b.min_s}, {"max_s", paper.exp1_b.max_s}}},
                        {"U", paper.exp1_u}, {"p", paper.exp1_p}};
  a.doc.heading(3, "Experiment 1: survival (s), " + std::to_string(A.size()) + " + " + std::to_string(B.size()) + " runs, cap " + fmt(cap, 0) + " s");
  a.doc.table(t);
  a.doc.text("The paper (Table 1) prints only medians and ranges, so our runs are tested against its median alone: the exact sign test "
             "of our runs above versus below it (treating the paper's median as exact, which makes the test too eager to say "
             "\"differs\"). " + std::string(kConsistentMeans) + " The 95 % interval of our median is the exact order-statistic interval. The paper's Table 1 caption "
             "swaps A and B (MODEL.md §6); its condition-A median and maximum exceed its own 4-hour cap, so a run of ours at the "
             "cap counts as above its A median.");
  return a;
}

// Row text "13 / 2" of the paper, or its words.
std::string paper_counts(const PaperChoice* p) {
  if (!p) return "-";
  if (p->first < 0) return "all E_P1 (no count)";
  return std::to_string(p->first) + " / " + std::to_string(p->second);
}

// Our decided runs against the paper's counts (Fisher), or what can be said without a count.
std::pair<std::string, nlohmann::ordered_json> compare_row(const ChoiceRow& c, const PaperChoice* p) {
  if (!p) return {"-", nullptr};
  if (p->first < 0) {
    const bool all = c.first == c.runs;
    return {all ? "consistent with the paper (all E_P1; no count to test)" : "differs: " + std::to_string(c.runs - c.first) + " of " +
                                                                                std::to_string(c.runs) + " not E_P1 (no count to test)",
            nullptr};
  }
  const double pv = fisher_exact_two_sided(c.first, c.second, p->first, p->second);
  return {verdict(pv, "Fisher"), pv};
}
}  // namespace

std::string choice_vs_paper(const ChoiceRow& c, const std::string& experiment) {
  return compare_row(c, paper_choice(experiment, c.label)).first;
}

namespace {

struct ChoiceText {
  std::string title, first, second;
};

ChoiceText choice_text(const std::string& name) {
  if (name == "exp2_new") return {"Experiment 2.1: new resource, choice of E_P (tests stop at ReloadE_P)", "E_P1", "E_P2"};
  if (name == "exp3_danger") return {"Experiment 3.1: danger versus need, choice of E_P (F = 0.2)", "E_P1", "E_P2"};
  return {"Experiment 3.2: T-maze, branch chosen (E = E_P = 0.5)", "left (E_P)", "right (E_P + E)"};
}

void add_fisher_between_rows(Analysis& a, const std::vector<ChoiceRow>& rows) {
  const ChoiceRow *r01 = nullptr, *r05 = nullptr;
  for (const auto& r : rows) {
    if (r.label == row::kDangerEp01) r01 = &r;
    if (r.label == row::kDangerEp05) r05 = &r;
  }
  if (!r01 || !r05) return;
  const double p = fisher_exact_two_sided(r01->first, r01->second, r05->first, r05->second);
  const PaperChoice &q01 = *paper_choice("exp3_danger", row::kDangerEp01), &q05 = *paper_choice("exp3_danger", row::kDangerEp05);
  const double paper_p = fisher_exact_two_sided(q01.first, q01.second, q05.first, q05.second);  // Table 3: 13/7 and 2/18
  a.results["fisher"] = {{"table", {{r01->first, r01->second}, {r05->first, r05->second}}}, {"p_two_sided", p}, {"paper_table_p", paper_p}};
  a.doc.text("The paper's test on our data: Fisher's exact test (two-sided) on E_P1/E_P2 at E_P = 0.1 versus 0.5: ours p = " + fmt_p(p) +
             "; on the paper's counts p = " + fmt_p(paper_p) + " (the paper prints p " + paper_results().exp3_fisher_p + ").");
}

Analysis analyse_choices(const std::string& name, const std::vector<RunRow>& rows, const ExperimentPlan& plan) {
  Analysis a;
  const ChoiceText txt = choice_text(name);
  const std::vector<ChoiceRow> counts = choice_rows(rows, plan);
  a.results["experiment"] = name;
  a.results["paper"] = nlohmann::ordered_json::object();
  Table t{{"row", "paper " + txt.first + " / " + txt.second, "our " + txt.first + " / " + txt.second, "neither (timeout or elsewhere)",
           "our share " + txt.first + " [95 % CI]", "paper share [95 % CI]", "vs paper (our decided runs)"},
          {}};
  for (const auto& c : counts) {
    const PaperChoice* p = paper_choice(name, c.label);
    auto [said, pv] = compare_row(c, p);
    const Interval ci = wilson_interval(c.first, c.runs);
    a.results["rows"].push_back({{"row", c.label}, {"runs", c.runs}, {choice::kFirst, c.first}, {choice::kSecond, c.second}, {"other", c.other},
                                 {"Ep1_share_ci", interval_json(ci)}, {"fisher_vs_paper_p", pv}});
    if (p) a.results["paper"][c.label] = {p->first, p->second};
    t.rows.push_back({c.label, paper_counts(p), std::to_string(c.first) + " / " + std::to_string(c.second), std::to_string(c.other),
                      share_text(c.first, c.runs), p && p->first >= 0 ? share_text(p->first, p->first + p->second) : "-", said});
  }
  a.doc.heading(3, txt.title);
  a.doc.table(t);
  if (name == "exp3_danger") add_fisher_between_rows(a, counts);
  a.doc.text("Intervals are Wilson 95 % intervals on the share of all runs of the row. The comparison with the paper is Fisher's exact "
             "test (two-sided) of our " + txt.first + "/" + txt.second + " counts against the paper's; runs that chose neither are "
             "left out of it. " + kConsistentMeans + " Sources: " +
             [&] {
               std::string s;
               for (const auto& c : counts)
                 if (const PaperChoice* p = paper_choice(name, c.label)) s += (s.empty() ? "" : "; ") + c.label + ": " + p->source;
               return s.empty() ? std::string("-") : s;
             }() + ".");
  return a;
}

// The most direct path start -> E_P2 -> E_P1, driven with the world's own kinematics.
std::pair<double, double> direct_path(const world::Scene& s) {
  const int i1 = s.resource_index(choice::kFirst), i2 = s.resource_index(choice::kSecond);
  if (i1 < 0 || i2 < 0) return {-1, -1};
  // Clearance: the body radius plus 5 cm, so the driven disc does not scrape the walls.
  const world::FreeSpace space(s, 0.05, s.body.radius_m + 0.05);
  const world::Vec2 start{s.start.x_m, s.start.y_m};
  auto p1 = shortest_path(space, start, s.resources[i2].centre, s.sensors.usable_distance_m - 0.05);
  if (p1.empty()) return {-1, -1};
  auto p2 = shortest_path(space, p1.back(), s.resources[i1].centre, s.sensors.usable_distance_m - 0.05);
  if (p2.empty()) return {-1, -1};
  p1.insert(p1.end(), p2.begin() + 1, p2.end());
  return {drive_along(s, world::Phase::Mapping, p1, s.resources[i1].centre, s.sensors.usable_distance_m, 0.05, 600), path_length(p1)};
}

Analysis analyse_exhausted(const std::vector<RunRow>& rows, const ExperimentPlan& plan) {
  Analysis a;
  const PaperResults& paper = paper_results();
  const auto [direct_s, direct_m] = direct_path(plan.scenes.at(0));
  std::vector<double> forget;
  for (const auto& r : rows)
    if (r.choice == choice::kFirst) forget.push_back(r.survival_s - direct_s);
  const int reached = static_cast<int>(forget.size()), runs = static_cast<int>(rows.size());
  const Summary f = summarize(forget);
  const MedianInterval mi = median_interval(forget);
  const double p_reach = fisher_exact_two_sided(reached, runs - reached, paper.exp2_exhausted_reached,
                                                paper.exp2_exhausted_runs - paper.exp2_exhausted_reached);
  const double p_mean = welch_t_two_sided(f.mean, f.sd, f.n, paper.forget_mean_s, paper.forget_sd_s, paper.exp2_exhausted_reached);
  a.results["experiment"] = "exp2_exhausted";
  a.results["direct_path_s"] = direct_s;
  a.results["direct_path_m"] = direct_m;
  a.results["runs"] = runs;
  a.results["reached_Ep1"] = reached;
  a.results["reached_Ep1_ci"] = interval_json(wilson_interval(reached, runs));
  a.results["forgetting_s"] = {{"mean", f.mean}, {"sd", f.sd}, {"max", f.max}, {"median", f.median}, {"median_ci", {mi.lo, mi.hi}}, {"values", forget}};
  a.results["vs_paper"] = {{"reached_fisher_p", p_reach}, {"mean_welch_p", p_mean}};
  a.results["paper"] = {{"reached_Ep1", paper.exp2_exhausted_reached}, {"runs", paper.exp2_exhausted_runs}, {"mean_s", paper.forget_mean_s},
                        {"sd_s", paper.forget_sd_s}, {"max_s", paper.forget_max_s}, {"direct_path_s", paper.direct_path_s}};
  Table t{{"", "paper", "ours", "vs paper"}, {}};
  t.rows.push_back({"runs reaching E_P1 [95 % CI]", share_text(paper.exp2_exhausted_reached, paper.exp2_exhausted_runs), share_text(reached, runs),
                    verdict(p_reach, "Fisher")});
  t.rows.push_back({"direct path start -> E_P2 -> E_P1 (s)", fmt(paper.direct_path_s, 0), fmt(direct_s) + " (" + fmt(direct_m, 2) + " m, driven)", ""});
  t.rows.push_back({"forgetting time mean (s)", fmt(paper.forget_mean_s, 0), fmt(f.mean), f.n >= 2 ? verdict(p_mean, "Welch t") : "-"});
  t.rows.push_back({"forgetting time sd (s)", fmt(paper.forget_sd_s, 0), fmt(f.sd), ""});
  t.rows.push_back({"forgetting time median [95 % CI] (s)", "-", fmt(f.median) + " [" + fmt(mi.lo) + ", " + fmt(mi.hi) + "]", ""});
  t.rows.push_back({"forgetting time max (s)", fmt(paper.forget_max_s, 0), fmt(f.max), ""});
  a.doc.heading(3, "Experiment 2.2: exhausted resource, time to forget E_P2");
  a.doc.table(t);
  a.doc.text("The paper gives the forgetting time's mean, sd and maximum over its 15 tests (text of section 2.2), so our mean is compared "
             "with Welch's t-test from the two summaries (the forgetting times are skewed; the test assumes roughly normal means).");
  return a;
}

// Trap time per row (issue "The paper's five results, robust on any seed"; sim/traps.hpp):
// the share of all simulated time the runs of a row spent stuck, and under the reflex.
void add_traps(Analysis& a, const std::vector<RunRow>& rows, const ExperimentPlan& plan) {
  Table t{{"row", "runs", "time stuck (share of run time)", "time under the reflex (share)"}, {}};
  for (std::size_t r = 0; r < plan.row_labels.size(); ++r) {
    double total = 0, stuck = 0, reflex = 0;
    int n = 0;
    for (const RunRow& x : rows)
      if (x.row == static_cast<int>(r)) total += x.survival_s, stuck += x.stuck_s, reflex += x.reflex_s, ++n;
    const double share_stuck = total > 0 ? stuck / total : 0.0, share_reflex = total > 0 ? reflex / total : 0.0;
    t.rows.push_back({plan.row_labels[r], std::to_string(n), fmt(stuck, 0) + " s (" + fmt(100 * share_stuck, 1) + " %)",
                      fmt(reflex, 0) + " s (" + fmt(100 * share_reflex, 1) + " %)"});
    a.results["traps"][plan.row_labels[r]] = {{"stuck_s", stuck}, {"reflex_s", reflex}, {"run_time_s", total}};
  }
  a.doc.heading(3, "Traps");
  a.doc.text("Stuck: within 0.5 m of one point for at least 60 s while not reloading (src/sim/traps.hpp). "
             "Reflex: the avoidance reflex overrode the BG (pushing along or against walls).");
  a.doc.table(t);
}

}  // namespace

Analysis analyse(const std::string& name, const std::vector<RunRow>& rows, const ExperimentPlan& plan) {
  Analysis a = name == "exp1" ? analyse_exp1(rows, plan) : name == "exp2_exhausted" ? analyse_exhausted(rows, plan) : analyse_choices(name, rows, plan);
  add_traps(a, rows, plan);
  a.markdown = a.doc.markdown();
  return a;
}

void write_experiment_outputs(const std::string& out_dir, const std::vector<RunRow>& rows, const Analysis& a) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir)) throw InputError(out_dir, "cannot create the output directory");
  AtomicFile runs((fs::path(out_dir) / "runs.csv").string());
  AtomicFile res((fs::path(out_dir) / "results.json").string());
  AtomicFile md((fs::path(out_dir) / "results.md").string());
  runs.write(rows_csv(rows));
  res.write(a.results.dump(2) + "\n");
  md.write(a.markdown);
  runs.commit();
  res.commit();
  md.commit();
}

}  // namespace animat::sim
