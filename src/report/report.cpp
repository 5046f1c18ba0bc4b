#include "report/report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/csv.hpp"
#include "report/criteria.hpp"
#include "report/figures.hpp"

namespace animat::report {
namespace {

namespace fs = std::filesystem;
using sim::fmt;

// One experiment's outcomes at every seed, in seed order (seeds that lack it are skipped).
std::vector<const ExperimentOutcome*> across_seeds(const ReportInput& in, const std::string& name) {
  std::vector<const ExperimentOutcome*> v;
  for (const auto& s : in.seeds)
    for (const auto& e : s.experiments)
      if (e.name == name) v.push_back(&e);
  return v;
}

// How a seed is named in the tables: its index (0 = the scenes' own), or its explicit value.
std::string seed_name(const SeedOutcome& s) {
  return s.scene_seed ? std::to_string(*s.scene_seed) : std::to_string(s.seed_index);
}
std::string seed_title(const SeedOutcome& s) { return (s.scene_seed ? "scene seed " : "scene seed index ") + seed_name(s); }

std::string value_text(double v, bool share) { return std::isfinite(v) ? fmt(v, share ? 2 : 1) : "-"; }

std::string spread_text(const std::vector<double>& v, bool share) {
  if (v.empty()) return "-";
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ", ") + value_text(x, share);
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return value_text(*lo, share) + " to " + value_text(*hi, share) + " (" + s + ")";
}

void criteria_section(Report& r, const ReportInput& in) {
  const bool named = !in.seeds.empty() && in.seeds.front().scene_seed;
  sim::Table t{{"experiment", "the paper's result", "scene seeds where ours shows it",
                std::string("seed by seed (") + (named ? "scene seed" : "index") + ": yes / no / -)"},
               {}};
  int pairs = 0, held = 0;
  std::vector<bool> all_hold(in.seeds.size(), true);  // every result asked of the seed holds
  for (const auto& c : paper_criteria()) {
    int yes = 0, asked = 0;
    std::string marks;
    for (std::size_t i = 0; i < in.seeds.size(); ++i) {
      const SeedOutcome& s = in.seeds[i];
      std::optional<bool> h;
      for (const auto& e : s.experiments)
        if (e.name == c.experiment) h = c.holds(e.analysis.results);
      if (h) ++asked, yes += *h, all_hold[i] = all_hold[i] && *h;
      marks += (marks.empty() ? "" : ", ") + seed_name(s) + ": " + (h ? (*h ? "yes" : "no") : "-");
    }
    if (asked == 0) continue;  // an experiment not run here (reproduce --experiments)
    pairs += asked, held += yes;
    t.rows.push_back({c.experiment, c.text, std::to_string(yes) + " of " + std::to_string(asked), marks});
  }
  r.doc.heading(3, "The paper's qualitative results, seed by seed");
  r.doc.table(t);
  const auto every = std::count(all_hold.begin(), all_hold.end(), true);
  r.doc.text(std::to_string(held) + " of " + std::to_string(pairs) + " (result, seed) pairs hold; every result holds at " +
             std::to_string(every) + " of " + std::to_string(in.seeds.size()) + " scene seeds.");
}

std::string pooled_text(const Pooled& p) {
  const bool share = p.k >= 0;
  if (!std::isfinite(p.value)) return "-";
  return (share ? std::to_string(p.k) + "/" + std::to_string(p.n) + " = " : "") + value_text(p.value, share) + " [" + value_text(p.lo, share) +
         ", " + value_text(p.hi, share) + "]" + (share ? "" : " (n = " + std::to_string(p.n) + ")");
}

// The p of the paper's own test on one seed's results (exp 1: Mann-Whitney, exp 3.1: Fisher).
std::optional<double> paper_test_p(const ExperimentOutcome& o) {
  const auto& r = o.analysis.results;
  if (o.name == "exp1" && r.contains("mann_whitney")) return r["mann_whitney"]["p_two_sided_exact"].get<double>();
  if (o.name == "exp3_danger" && r.contains("fisher")) return r["fisher"]["p_two_sided"].get<double>();
  return std::nullopt;
}

// The summary table (the README's reproduction table): per row the paper, ours at seed index 0
// with its test against the paper, and with several seeds the pooled value, its test and the
// spread; plus a row per experiment for the paper's own test.
sim::Table summary_table(const ReportInput& in) {
  const bool many = in.seeds.size() > 1;
  const std::string n = std::to_string(in.seeds.size());
  sim::Table t{{"experiment", "row", "measure", "paper", "ours, " + seed_title(in.seeds.front()) + " [95 % CI]", "vs paper"}, {}};
  if (many) t.header.insert(t.header.end(), {"pooled over " + n + " seeds [95 % CI]", "pooled vs paper", "spread over seeds: min to max (each seed)"});
  for (const auto& name : sim::experiment_names()) {
    const auto seeds = across_seeds(in, name);
    if (seeds.empty()) continue;
    const std::vector<Pooled> first = pool_over_seeds({seeds.front()}), all = pool_over_seeds(seeds);
    for (std::size_t i = 0; i < first.size(); ++i) {
      const Pooled &f = first[i], &p = all[i];
      std::vector<std::string> row{name, f.row, f.what, value_text(f.paper, f.k >= 0), pooled_text(f), f.vs_paper.empty() ? "-" : f.vs_paper};
      if (many) row.insert(row.end(), {pooled_text(p), p.vs_paper.empty() ? "-" : p.vs_paper, spread_text(p.per_seed, p.k >= 0)});
      t.rows.push_back(row);
    }
    std::vector<double> ps;
    for (const auto* o : seeds)
      if (auto pv = paper_test_p(*o)) ps.push_back(*pv);
    if (ps.empty()) continue;
    const std::string test = name == "exp1" ? "A vs B, exact Mann-Whitney p" : "E_P 0.1 vs 0.5, Fisher p";
    std::vector<std::string> row{name, test, "p", "< 0.01", sim::fmt_p(ps.front()), "-"};
    if (many) {
      std::string each;
      for (double x : ps) each += (each.empty() ? "" : ", ") + sim::fmt_p(x);
      row.insert(row.end(), {"-", "-", each});
    }
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace

Report build_report(const ReportInput& in) {
  Report r;
  r.doc.heading(1, "Reproduction of Girard et al. (2005)");
  r.doc.text("Generated by `" + in.command + "`. The paper's numbers are the cited table in src/sim/paper.cpp (its Tables 1-4 and the "
             "text of sections 2.1, 2.2 and 3.1). Every share carries a Wilson 95 % interval and every median an exact "
             "order-statistic 95 % interval; each row of ours is tested against the paper's row (\"consistent with the paper\" "
             "when p >= 0.05, else \"differs, p = ...\").");
  if (in.seeds.empty()) return r;
  r.doc.heading(2, "Summary");
  r.doc.text("Each row: the paper's value, ours at the scenes' own seeds with the test against the paper" +
             std::string(in.seeds.size() > 1 ? ", and over all " + std::to_string(in.seeds.size()) +
                                                   " scene seeds pooled (counts of every seed; exp 1 every run's survival; exp 2.2 every "
                                                   "forgetting time, mean with a normal interval) with its test and the spread of the "
                                                   "per-seed values. Seeds build different maps, so a pooled interval (that of "
                                                   "independent runs) is narrower than the spread over maps warrants: read the two together"
                                             : "") +
             ". Shares are of E_P1 (T-maze: of the left branch).");
  r.doc.table(summary_table(in));
  if (in.seeds.size() > 1) criteria_section(r, in);
  const SeedOutcome& first = in.seeds.front();
  r.doc.heading(2, first.scene_seed ? "The paper's experiments at " + seed_title(first)
                                     : "The paper's experiments at the scenes' own seeds (" + seed_title(first) + ")");
  for (const auto& e : first.experiments) {
    r.doc.append(e.analysis.doc);
    const std::string stem = "figures/" + e.name;
    r.dot_figures.emplace_back(stem, experiment_chart(e));
    r.doc.figure(stem, r.dot_figures.back().second.title);
    if (e.name == "exp1" && in.energy) {
      r.line_figures.emplace_back("figures/exp1_energy", *in.energy);
      r.doc.figure("figures/exp1_energy", in.energy->title);
    }
  }
  if (in.seeds.size() > 1) {
    r.doc.heading(2, "Robustness over " + std::to_string(in.seeds.size()) + " scene seeds");
    r.doc.text(std::string(first.scene_seed ? "Each scene seed replaces every scene's `seed` (as editing the scene files would), so each "
                                              "builds its own maps and draws its own runs; the tables above are the first seed's."
                                            : "Scene seed index k > 0 replaces every scene's `seed` by one derived from it (sim::scene_seed), so "
                                              "each index builds its own maps and draws its own runs; index 0 is the scenes' own seeds (the "
                                              "tables above).") +
               " The pooled values and the seed-by-seed results are in the summary at the top.");
    for (const auto& name : sim::experiment_names()) {
      const auto seeds = across_seeds(in, name);
      if (seeds.empty()) continue;
      r.dot_figures.emplace_back("figures/seeds_" + name, seeds_chart(seeds));
      r.doc.figure("figures/seeds_" + name, r.dot_figures.back().second.title + ": one point per scene seed, the pooled value [95 % CI] and the paper's");
    }
  }
  return r;
}

void write_report(const std::string& out_dir, const ReportInput& in) {
  const Report r = build_report(in);
  for (const auto& [stem, c] : r.dot_figures) write_figure(out_dir, stem, c);
  for (const auto& [stem, c] : r.line_figures) write_figure(out_dir, stem, c);
  AtomicFile md((fs::path(out_dir) / "report.md").string()), html((fs::path(out_dir) / "index.html").string());
  md.write(r.doc.markdown());
  html.write(r.doc.html("Reproduction of Girard et al. (2005)"));
  md.commit();
  html.commit();
}

}  // namespace animat::report
