#include "report/figures.hpp"

#include <cmath>

#include "sim/paper.hpp"
#include "sim/statistics.hpp"

namespace animat::report {
namespace {

const Rgb kOurs{0.12, 0.47, 0.71}, kPaper{0.45, 0.45, 0.45}, kOrange{0.85, 0.37, 0.01};

std::vector<double> forgetting(const sim::Analysis& a) {
  std::vector<double> v;
  if (a.results.contains("forgetting_s"))
    for (const auto& x : a.results["forgetting_s"]["values"]) v.push_back(x.get<double>());
  return v;
}

// The paper's share of first choices for a row (1 for "always" without a count), NaN if none.
Mark paper_share(const std::string& exp, const std::string& row, int group) {
  const sim::PaperChoice* p = sim::paper_choice(exp, row);
  if (!p) return {group, kNone};
  if (p->first < 0) return {group, 1.0};
  const int n = p->first + p->second;
  const sim::Interval ci = sim::wilson_interval(p->first, n);
  return {group, static_cast<double>(p->first) / n, ci.lo, ci.hi};
}

DotChart exp1_chart(const ExperimentOutcome& o) {
  DotChart c{"Experiment 1: survival time per run", "survival (s)", {sim::kExp1RowLabels[0], sim::kExp1RowLabels[1]}, {}};
  Layer runs{"our runs", Layer::Style::Points, kOurs, {}}, med{"our median, 95 % CI (order statistics)", Layer::Style::Estimate, kOrange, {}},
      paper{"paper: median and range (Table 1)", Layer::Style::Reference, kPaper, {}};
  const sim::PaperResults& p = sim::paper_results();
  for (int g = 0; g < 2; ++g) {
    const std::vector<double> v = sim::survival_of(o.rows, g);
    for (double x : v) runs.marks.push_back({g, x});
    if (!v.empty()) {
      const sim::MedianInterval mi = sim::median_interval(v);
      med.marks.push_back({g, sim::summarize(v).median, mi.lo, mi.hi});
    }
    const sim::PaperSurvival& s = g == 0 ? p.exp1_a : p.exp1_b;
    paper.marks.push_back({g, s.median_s, s.min_s, s.max_s});
  }
  c.layers = {runs, med, paper};
  c.ymin = 0;
  return c;
}

DotChart exhausted_chart(const ExperimentOutcome& o) {
  DotChart c{"Experiment 2.2: time to forget the exhausted E_P2", "forgetting time (s)", {"forgetting time after the direct path"}, {}};
  Layer runs{"our tests", Layer::Style::Points, kOurs, {}}, mean{"our mean ± sd", Layer::Style::Estimate, kOrange, {}},
      paper{"paper: mean ± sd (text of 2.2)", Layer::Style::Reference, kPaper, {}};
  const std::vector<double> v = forgetting(o.analysis);
  for (double x : v) runs.marks.push_back({0, x});
  if (!v.empty()) {
    const sim::Summary s = sim::summarize(v);
    mean.marks.push_back({0, s.mean, s.mean - s.sd, s.mean + s.sd});
  }
  const sim::PaperResults& p = sim::paper_results();
  paper.marks.push_back({0, p.forget_mean_s, p.forget_mean_s - p.forget_sd_s, p.forget_mean_s + p.forget_sd_s});
  c.layers = {runs, mean, paper};
  c.ymin = 0;
  return c;
}

DotChart choice_chart(const ExperimentOutcome& o) {
  const bool tmaze = o.name == "exp3_tmaze";
  DotChart c{tmaze ? "Experiment 3.2: share of runs choosing the left branch (E_P only)"
                   : o.name == "exp2_new" ? "Experiment 2.1: share of runs choosing E_P1" : "Experiment 3.1: share of runs choosing E_P1",
             tmaze ? "share left" : "share E_P1", {}, {}};
  Layer ours{"ours, 95 % CI (Wilson)", Layer::Style::Estimate, kOurs, {}}, paper{"paper, 95 % CI (Wilson)", Layer::Style::Reference, kPaper, {}};
  const auto rows = sim::choice_rows(o.rows, o.plan);
  for (int g = 0; g < static_cast<int>(rows.size()); ++g) {
    c.groups.push_back(rows[g].label);
    if (rows[g].runs > 0) {
      const sim::Interval ci = sim::wilson_interval(rows[g].first, rows[g].runs);
      ours.marks.push_back({g, static_cast<double>(rows[g].first) / rows[g].runs, ci.lo, ci.hi});
    }
    paper.marks.push_back(paper_share(o.name, rows[g].label, g));
  }
  c.layers = {ours, paper};
  c.ymin = 0;
  c.ymax = 1;
  return c;
}

Pooled pooled_share(const std::vector<const ExperimentOutcome*>& seeds, const std::string& exp, int row, const std::string& label) {
  Pooled p{label, exp == "exp3_tmaze" ? "share left" : "share E_P1", {}, 0};
  sim::ChoiceRow all{label};
  for (const auto* o : seeds) {
    const auto rows = sim::choice_rows(o->rows, o->plan);
    if (row >= static_cast<int>(rows.size()) || rows[row].runs == 0) continue;
    p.per_seed.push_back(static_cast<double>(rows[row].first) / rows[row].runs);
    all.runs += rows[row].runs;
    all.first += rows[row].first;
    all.second += rows[row].second;
    all.other += rows[row].other;
  }
  p.k = all.first;
  p.n = all.runs;
  p.vs_paper = sim::choice_vs_paper(all, exp);
  const sim::Interval ci = sim::wilson_interval(p.k, p.n);
  p.value = p.n ? static_cast<double>(p.k) / p.n : kNone;
  p.lo = ci.lo;
  p.hi = ci.hi;
  p.paper = paper_share(exp, label, 0).value;
  return p;
}

}  // namespace

std::string experiment_title(const std::string& name) {
  if (name == "exp1") return "Experiment 1 (survival)";
  if (name == "exp2_new") return "Experiment 2.1 (new resource)";
  if (name == "exp2_exhausted") return "Experiment 2.2 (exhausted resource)";
  if (name == "exp3_danger") return "Experiment 3.1 (danger versus need)";
  if (name == "exp3_tmaze") return "Experiment 3.2 (T-maze)";
  return name;
}

DotChart experiment_chart(const ExperimentOutcome& o) {
  if (o.name == "exp1") return exp1_chart(o);
  if (o.name == "exp2_exhausted") return exhausted_chart(o);
  return choice_chart(o);
}

std::vector<Pooled> pool_over_seeds(const std::vector<const ExperimentOutcome*>& seeds) {
  std::vector<Pooled> out;
  if (seeds.empty()) return out;
  const std::string& exp = seeds.front()->name;
  if (exp == "exp1") {
    const sim::PaperResults& pr = sim::paper_results();
    for (int g = 0; g < 2; ++g) {
      Pooled p{sim::kExp1RowLabels[g], "median survival (s)", {}, 0};
      std::vector<double> all;
      for (const auto* o : seeds) {
        const auto v = sim::survival_of(o->rows, g);
        if (v.empty()) continue;
        p.per_seed.push_back(sim::summarize(v).median);
        all.insert(all.end(), v.begin(), v.end());
      }
      const sim::MedianInterval mi = sim::median_interval(all);
      p.value = all.empty() ? kNone : sim::summarize(all).median;
      p.lo = mi.lo;
      p.hi = mi.hi;
      p.n = static_cast<int>(all.size());
      p.paper = g == 0 ? pr.exp1_a.median_s : pr.exp1_b.median_s;
      const double cap = seeds.front()->plan.scenes.empty() ? 14400 : seeds.front()->plan.scenes[0].protocol.max_duration_s;
      if (!all.empty()) p.vs_paper = sim::verdict(sim::sign_test_vs_median(all, p.paper, cap), "sign test");
      out.push_back(p);
    }
  } else if (exp == "exp2_exhausted") {
    const sim::PaperResults& pr = sim::paper_results();
    Pooled reach{"runs reaching E_P1", "share reaching E_P1", {}, 0};
    reach.k = 0;
    for (const auto* o : seeds) {
      const auto& r = o->analysis.results;
      if (!r.contains("reached_Ep1") || r["runs"].get<int>() == 0) continue;
      reach.per_seed.push_back(r["reached_Ep1"].get<double>() / r["runs"].get<int>());
      reach.k += r["reached_Ep1"].get<int>();
      reach.n += r["runs"].get<int>();
    }
    const sim::Interval ci = sim::wilson_interval(reach.k, reach.n);
    reach.value = reach.n ? static_cast<double>(reach.k) / reach.n : kNone;
    reach.lo = ci.lo;
    reach.hi = ci.hi;
    reach.paper = static_cast<double>(pr.exp2_exhausted_reached) / pr.exp2_exhausted_runs;
    reach.vs_paper = sim::verdict(sim::fisher_exact_two_sided(reach.k, reach.n - reach.k, pr.exp2_exhausted_reached,
                                                              pr.exp2_exhausted_runs - pr.exp2_exhausted_reached), "Fisher");
    out.push_back(reach);
    Pooled p{"forgetting time", "mean forgetting time (s)", {}, 0};
    std::vector<double> all;
    for (const auto* o : seeds) {
      const auto v = forgetting(o->analysis);
      if (v.empty()) continue;
      p.per_seed.push_back(sim::summarize(v).mean);
      all.insert(all.end(), v.begin(), v.end());
    }
    const sim::Summary s = sim::summarize(all);
    const double half = s.n > 1 ? sim::kZ95 * s.sd / std::sqrt(s.n) : kNone;
    p.value = s.n ? s.mean : kNone;
    p.lo = s.mean - half;
    p.hi = s.mean + half;
    p.n = s.n;
    p.paper = pr.forget_mean_s;
    if (s.n >= 2) p.vs_paper = sim::verdict(sim::welch_t_two_sided(s.mean, s.sd, s.n, pr.forget_mean_s, pr.forget_sd_s, pr.exp2_exhausted_reached), "Welch t");
    out.push_back(p);
  } else {
    const auto& labels = seeds.front()->plan.row_labels;
    for (int r = 0; r < static_cast<int>(labels.size()); ++r) out.push_back(pooled_share(seeds, exp, r, labels[r]));
  }
  return out;
}

DotChart seeds_chart(const std::vector<const ExperimentOutcome*>& seeds) {
  // One measure per chart (one y axis): exp 2.2 also pools the share reaching E_P1, which its
  // table shows; the chart shows the forgetting time, the last measure.
  std::vector<Pooled> pooled = pool_over_seeds(seeds);
  if (!pooled.empty()) {
    const std::string measure = pooled.back().what;
    std::erase_if(pooled, [&](const Pooled& p) { return p.what != measure; });
  }
  DotChart c;
  c.title = (seeds.empty() ? std::string() : experiment_title(seeds.front()->name)) + " over " + std::to_string(seeds.size()) + " scene seeds";
  c.ylabel = pooled.empty() ? "" : pooled.front().what;
  Layer one{"one scene seed", Layer::Style::Points, kOurs, {}}, all{"pooled over seeds, 95 % CI", Layer::Style::Estimate, kOrange, {}},
      paper{"paper", Layer::Style::Reference, kPaper, {}};
  for (int g = 0; g < static_cast<int>(pooled.size()); ++g) {
    c.groups.push_back(pooled[g].row);
    for (double v : pooled[g].per_seed) one.marks.push_back({g, v});
    all.marks.push_back({g, pooled[g].value, pooled[g].lo, pooled[g].hi});
    paper.marks.push_back({g, pooled[g].paper});
  }
  c.layers = {one, all, paper};
  c.ymin = 0;
  if (!pooled.empty() && pooled.front().k >= 0) c.ymax = 1;
  return c;
}

}  // namespace animat::report
