// `animat experiment NAME`, `animat reproduce`, `animat merge DIR...`: the paper's protocols
// over seeded runs (see sim/experiment.hpp); their analysis is sim/analysis.hpp, and reproduce's
// report (all five experiments, optionally at several scene seeds) is report/report.hpp.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "app/commands.hpp"
#include "app/gfx.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/stop.hpp"
#include "report/report.hpp"
#include "sim/analysis.hpp"
#include "sim/experiment.hpp"
#include "sim/run_log.hpp"

namespace animat::app {
namespace {

namespace fs = std::filesystem;


// "[exp1] runs  7/20 [#######.............]  35%" on stderr, redrawn in place.
sim::Progress progress_bar(const std::string& what) {
  return [what](int done, int total) {
    const int width = 30, filled = total ? done * width / total : width;
    std::fprintf(stderr, "\r[%s] %3d/%-3d [%s%s] %3d%%", what.c_str(), done, total, std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), total ? 100 * done / total : 100);
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  };
}

struct ExpArgs {
  std::string name, out, scenes = "scenes", shard;
  int runs = 0;  // 0: the paper's counts
  bool runs_given = false;
  double runs_scale = 1.0;
  int jobs = 0;
  int seeds = 1;       // reproduce: scene seed indices 0 .. seeds - 1
  int seed_index = 0;  // the one run_one plans with (sim::plan_experiment)
  bool map_per_test = false;  // experiments 2 and 3: each test from its own map
  std::optional<std::uint64_t> scene_seed;  // set: every scene's `seed` replaced by it (run_one)
  std::string scene_seeds, experiments;     // reproduce: --scene-seeds and --experiments as given
};

// A scene seed: decimal digits, below 10^19 (CLI11 would take "-1" as 2^64 - 1).
std::optional<std::uint64_t> parse_seed(const std::string& t) {
  if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || t.size() > 19) return std::nullopt;
  return static_cast<std::uint64_t>(std::stoull(t));
}

// "101-132,140": the seeds and ranges of --scene-seeds, in order, each once.
std::vector<std::uint64_t> parse_scene_seeds(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return InputError("--scene-seeds", "expected seeds or ranges A-B separated by commas (" + why + "), got '" + text + "'");
  };
  const auto number = [&](const std::string& t) {
    const auto v = parse_seed(t);
    if (!v) throw bad("'" + t + "' is not a seed");
    return *v;
  };
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const auto dash = item.find('-');
    const std::uint64_t lo = number(item.substr(0, dash)), hi = dash == std::string::npos ? lo : number(item.substr(dash + 1));
    if (hi < lo) throw bad("the range " + item + " runs backwards");
    if (hi - lo >= 10000 || seeds.size() + (hi - lo) >= 10000) throw bad("more than 10,000 seeds");
    for (std::uint64_t v = lo;; ++v) {
      if (!seen.insert(v).second) throw bad("seed " + std::to_string(v) + " twice");
      seeds.push_back(v);
      if (v == hi) break;
    }
  }
  if (seeds.empty() || text.back() == ',') throw bad("no seed");
  return seeds;
}

// "exp2_new,exp3_danger": --experiments, checked against sim::experiment_names() and run in
// that order; empty: all of them.
std::vector<std::string> parse_experiments(const std::string& text) {
  const std::vector<std::string> all = sim::experiment_names();
  if (text.empty()) return all;
  std::set<std::string> asked;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (std::find(all.begin(), all.end(), item) == all.end()) {
      std::string known;
      for (const auto& n : all) known += (known.empty() ? "" : ", ") + n;
      throw InputError("--experiments", "unknown experiment '" + item + "' (known: " + known + ")");
    }
    asked.insert(item);
  }
  std::vector<std::string> v;
  for (const auto& n : all)
    if (asked.count(n)) v.push_back(n);
  return v;
}

int default_jobs() { return std::max(1u, std::thread::hardware_concurrency()); }

std::pair<int, int> parse_shard(const std::string& s) {
  int k = 0, n = 0;
  char slash = 0, extra = 0;
  std::istringstream in(s);
  if (!(in >> k >> slash >> n) || slash != '/' || (in >> extra) || n < 1 || k < 1 || k > n)
    throw InputError("--shard", "expected K/N with 1 <= K <= N, got '" + s + "'");
  return {k - 1, n};
}

void check_args(const ExpArgs& a) {
  if (a.runs_given && a.runs <= 0) throw InputError("--runs", "expected a positive number of runs per row, got " + std::to_string(a.runs));
  if (!(a.runs_scale > 0)) throw InputError("--runs-scale", "expected a positive factor");
  if (a.jobs < 0) throw InputError("--jobs", "expected a positive number of worker threads");
  if (a.seeds < 1) throw InputError("--seeds", "expected a positive number of scene seeds, got " + std::to_string(a.seeds));
}

struct Outcome {
  sim::ExperimentPlan plan;
  std::vector<sim::RunRow> rows;
  sim::Analysis analysis;
};

// The analysis of the finished runs, saying how many of the plan's are missing (results.json
// "missing_runs"; a line above the tables of results.md when some are).
sim::Analysis analyse_with_missing(const std::string& name, const std::vector<sim::RunRow>& rows,
                                   const sim::ExperimentPlan& plan, int missing) {
  sim::Analysis an = sim::analyse(name, rows, plan);
  an.results["missing_runs"] = missing;
  if (missing > 0)
    an.markdown = "**Incomplete: " + std::to_string(missing) + " of the runs are missing (stopped by a signal); rerun the " +
                  "same command to finish them.**\n\n" + an.markdown;
  return an;
}

// The plan manifest of out_dir (sim/run_log.hpp): written for a new folder, checked for one
// that holds an earlier attempt, so that a rerun resumes the same plan and never mixes two.
void claim_folder(const std::string& out_dir, const nlohmann::ordered_json& meta) {
  const fs::path mp = fs::path(out_dir) / "shard.json";
  std::error_code ec;
  if (fs::exists(mp, ec)) {
    nlohmann::json old;
    try {
      std::ifstream f(mp);
      old = nlohmann::json::parse(f);
    } catch (const std::exception&) {
      throw InputError(mp.string(), "not a valid plan manifest; choose another --out or remove the folder");
    }
    for (const char* k : {"plan", "shard", "shards"})
      if (!old.contains(k) || old[k] != meta[k])
        throw InputError(mp.string(), std::string("holds runs of another plan (its '") + k +
                                          "' differs: other options or scene files); choose another --out or remove the folder");
    if (!old.contains("binary") || old["binary"] != meta["binary"])
      throw InputError(mp.string(), "holds runs made by another build of animat (its 'binary' differs: the model's "
                                    "defaults may differ); choose another --out or remove the folder");
  } else if (fs::exists(fs::path(out_dir) / "runs.csv", ec)) {
    throw InputError((fs::path(out_dir) / "runs.csv").string(), "exists without shard.json; choose another --out or remove the folder");
  }
  AtomicFile m(mp.string());  // rewritten: `scenes` may be spelt differently this time
  m.write(meta.dump(2) + "\n");
  m.commit();
}

// Runs one experiment into out_dir, resuming an earlier attempt at the same plan there.
// Stopped by a signal, it keeps every finished run and writes results that say how many are
// missing (rows holds only finished runs).
Outcome run_one(const ExpArgs& a, const std::string& name, const std::string& out_dir) {
  const sim::ExperimentPlan plan =
      sim::plan_experiment(name, a.scenes, a.runs, a.runs_scale, out_dir, a.seed_index, a.map_per_test, a.scene_seed);
  const int jobs = a.jobs > 0 ? a.jobs : default_jobs();
  auto [shard, shards] = a.shard.empty() ? std::pair{0, 1} : parse_shard(a.shard);
  const nlohmann::ordered_json meta = {{"experiment", name}, {"runs", a.runs}, {"runs_scale", a.runs_scale},
                                       {"scenes", a.scenes}, {"seed_index", a.seed_index}, {"shard", shard + 1},
                                       {"shards", shards}, {"total_runs", plan.runs.size()},
                                       {"map_per_test", a.map_per_test},
                                       {"scene_seed", a.scene_seed ? nlohmann::json(*a.scene_seed) : nlohmann::json()},
                                       {"plan", sim::plan_fingerprint(plan)},
                                       {"binary", sim::binary_fingerprint()}};
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir)) throw InputError(out_dir, "cannot create the output directory");
  claim_folder(out_dir, meta);
  // "seed 3/8 exp1", or with --scene-seeds "seed 103 (3/8) exp1".
  std::string what = name;
  if (a.seeds > 1) {
    const std::string k = std::to_string(a.seed_index + 1) + "/" + std::to_string(a.seeds);
    what = "seed " + (a.scene_seed ? std::to_string(*a.scene_seed) + " (" + k + ")" : k) + " " + name;
  }
  if (!plan.mappings.empty()) sim::run_mappings(plan, jobs, progress_bar(what + " maps"), &stop::flag());
  if (stop::requested()) {
    std::fprintf(stderr, "animat experiment: stopped by a signal while building the maps; rerun the same command to resume\n");
    return {plan, {}, {}};
  }
  std::vector<sim::RunRow> rows;
  {
    sim::RunLog log((fs::path(out_dir) / "runs.csv").string(), plan);
    if (!log.rows().empty())
      std::fprintf(stderr, "animat experiment: resuming %s: %zu runs already finished\n", out_dir.c_str(), log.rows().size());
    rows = sim::run_experiment(plan, jobs, shard, shards, &stop::flag(), progress_bar(what + " runs"), log.rows(),
                               [&log](const sim::RunRow& r) { log.append(r); });
  }
  const int missing = sim::shard_size(plan, shard, shards) - static_cast<int>(rows.size());
  sim::Analysis an = analyse_with_missing(name, rows, plan, missing);
  if (missing > 0)
    std::fprintf(stderr, "animat experiment: stopped by a signal: %d runs missing; rerun the same command to resume\n", missing);
  sim::write_experiment_outputs(out_dir, rows, an);
  return {plan, rows, an};
}

// E and E_P of a typical run for the report: the first condition-A run of exp 1, replayed for at
// most its first 2 h (several E / E_P cycles; the whole 4 h would add a long serial run).
report::LineChart energy_chart(const Outcome& o) {
  const sim::RunSpec& spec = o.plan.runs.front();
  sim::Simulation s(o.plan.scenes[spec.scene], spec.params);
  sim::StopRule rule = spec.rule;
  rule.max_duration_s = std::min(rule.max_duration_s, 7200.0);
  report::Line e{"E", {0.84, 0.15, 0.16}, {}, {}}, ep{"E_P", {0.12, 0.47, 0.71}, {}, {}};
  sim::run_to_end(s, rule, nullptr, nullptr, [&](const sim::Simulation& sm) {
    if (sm.state().tick % 200 == 0) {
      e.x.push_back(sm.state().t_s), e.y.push_back(sm.state().internal.energy);
      ep.x.push_back(sm.state().t_s), ep.y.push_back(sm.state().internal.potential_energy);
    }
  });
  return {"Experiment 1, condition A, run 0: E and E_P (its first 2 h at most)", "time (s)", "level", {e, ep}, 0.0, 1.0};
}

void add_experiment_command(CLI::App& app, Action& run) {
  auto a = std::make_shared<ExpArgs>();
  CLI::App* sub = app.add_subcommand("experiment", "Run one of the paper's experiments over seeded runs");
  sub->add_option("NAME", a->name, "exp1 | exp2_new | exp2_exhausted | exp3_danger | exp3_tmaze")->required();
  sub->add_option("--runs", a->runs, "runs per row (default: the paper's)")->each([a](const std::string&) { a->runs_given = true; });
  sub->add_option("--jobs", a->jobs, "worker threads (default: all cores)");
  sub->add_option("--out", a->out, "output directory (default: out/NAME)");
  sub->add_option("--scenes", a->scenes, "folder of the scene files")->capture_default_str();
  sub->add_option("--shard", a->shard, "K/N: run only the K-th of N shares of the runs (combine with animat merge)");
  sub->add_flag("--map-per-test", a->map_per_test, "experiments 2 and 3: each test from its own map (its own mapping seed)");
  auto seed_text = std::make_shared<std::string>();
  auto* seed_opt = sub->add_option("--scene-seed", *seed_text, "replace every scene's seed by S (as editing the scene files would)");
  sub->callback([a, seed_text, seed_opt, &run] {
    run = [a, seed_text, given = seed_opt->count() > 0]() {
      const stop::StopScope stop_scope;  // SIGINT/SIGTERM: finished runs kept, exit 130 / 143
      check_args(*a);
      if (given) {
        a->scene_seed = parse_seed(*seed_text);
        if (!a->scene_seed) throw InputError("--scene-seed", "expected a seed (decimal digits, below 10^19), got '" + *seed_text + "'");
      }
      const std::string out = a->out.empty() ? "out/" + a->name : a->out;
      const std::string md = run_one(*a, a->name, out).analysis.markdown;
      std::printf("%s\nanimat experiment: results in %s/ (runs.csv, results.json, results.md)\n", md.c_str(), out.c_str());
      return 0;
    };
  });
}

// Output folder of one experiment at scene seed index k: DIR/NAME for k = 0, DIR/seed_K/NAME;
// at an explicit scene seed S (--scene-seeds): DIR/scene_seed_S/NAME.
std::string seed_dir(const std::string& out, const ExpArgs& a, const std::string& name) {
  if (a.scene_seed) return (fs::path(out) / ("scene_seed_" + std::to_string(*a.scene_seed)) / name).string();
  return (a.seed_index == 0 ? fs::path(out) / name : fs::path(out) / ("seed_" + std::to_string(a.seed_index)) / name).string();
}

// The outcome of one experiment already on disk (reproduce --report-only): its plan, the rows of
// out_dir/runs.csv, and the analysis redone (results.json / results.md rewritten).
Outcome load_one(const ExpArgs& a, const std::string& name, const std::string& out_dir) {
  sim::ExperimentPlan plan = sim::plan_experiment(name, a.scenes, 0, a.runs_scale, out_dir, a.seed_index, a.map_per_test, a.scene_seed);
  const std::string path = (fs::path(out_dir) / "runs.csv").string();
  std::ifstream f(path);
  if (!f) throw InputError(path, "cannot open (run `animat reproduce` with the same --out and --seeds first)");
  std::stringstream text;
  text << f.rdbuf();
  std::vector<sim::RunRow> rows = sim::parse_rows_csv(text.str(), path);
  if (rows.size() != plan.runs.size())
    throw InputError(path, "holds " + std::to_string(rows.size()) + " runs, the plan " + std::to_string(plan.runs.size()) +
                               " (another --runs-scale or --scenes?)");
  sim::Analysis an = analyse_with_missing(name, rows, plan, 0);
  sim::write_experiment_outputs(out_dir, rows, an);
  return {std::move(plan), std::move(rows), std::move(an)};
}

void add_reproduce_command(CLI::App& app, Action& run) {
  auto a = std::make_shared<ExpArgs>();
  CLI::App* sub = app.add_subcommand("reproduce", "Run all five experiments and write one report");
  sub->add_option("--runs-scale", a->runs_scale, "multiply the paper's run counts by K")->capture_default_str();
  auto* seeds = sub->add_option("--seeds", a->seeds, "run every experiment at N scene seeds (the first: the scenes' own)")->capture_default_str();
  sub->add_option("--scene-seeds", a->scene_seeds, "run every experiment at these scene seeds instead, e.g. 101-132,140 (each replaces every scene's seed)")
      ->excludes(seeds);
  sub->add_option("--experiments", a->experiments, "only these experiments, e.g. exp2_new,exp3_tmaze (default: all five)");
  sub->add_flag("--map-per-test", a->map_per_test, "experiments 2 and 3: each test from its own map (its own mapping seed)");
  sub->add_option("--jobs", a->jobs, "worker threads (default: all cores)");
  sub->add_option("--out", a->out, "output directory")->default_str("out/reproduce");
  sub->add_option("--scenes", a->scenes, "folder of the scene files")->capture_default_str();
  auto report_only = std::make_shared<bool>(false);
  sub->add_flag("--report-only", *report_only, "rewrite the report from the runs.csv already in --out (no runs)");
  sub->callback([a, report_only, &run] {
    run = [a, report_only]() {
      const stop::StopScope stop_scope;  // SIGINT/SIGTERM: finished runs kept, exit 130 / 143
      check_args(*a);
      const std::vector<std::uint64_t> explicit_seeds = a->scene_seeds.empty() ? std::vector<std::uint64_t>{} : parse_scene_seeds(a->scene_seeds);
      const std::vector<std::string> names = parse_experiments(a->experiments);
      if (!explicit_seeds.empty()) a->seeds = static_cast<int>(explicit_seeds.size());
      const gfx::Module& figures = gfx::module();  // the report's charts (Cairo): loaded before any run
      const std::string out = a->out.empty() ? "out/reproduce" : a->out;
      std::ostringstream cmd;
      cmd << "animat reproduce --runs-scale " << a->runs_scale;
      if (explicit_seeds.empty()) cmd << " --seeds " << a->seeds; else cmd << " --scene-seeds " << a->scene_seeds;
      if (!a->experiments.empty()) cmd << " --experiments " << a->experiments;
      report::ReportInput in{cmd.str(), {}, std::nullopt};
      for (int k = 0; k < a->seeds && !stop::requested(); ++k) {
        ExpArgs ak = *a;
        ak.seed_index = k;
        if (!explicit_seeds.empty()) ak.scene_seed = explicit_seeds[static_cast<std::size_t>(k)];
        in.seeds.push_back({k, ak.scene_seed, {}});
        for (const auto& name : names) {
          const std::string dir = seed_dir(out, ak, name);
          Outcome o = *report_only ? load_one(ak, name, dir) : run_one(ak, name, dir);
          if (stop::requested()) break;  // an interrupted experiment's runs are not results
          if (k == 0 && name == "exp1") in.energy = energy_chart(o);
          in.seeds.back().experiments.push_back({name, std::move(o.plan), std::move(o.rows), std::move(o.analysis)});
        }
      }
      figures.write_report(out, in);
      std::printf("animat reproduce: report in %s/report.md and %s/index.html (figures in %s/figures/)\n", out.c_str(), out.c_str(), out.c_str());
      return 0;
    };
  });
}

void add_merge_command(CLI::App& app, Action& run) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>("out/merged");
  CLI::App* sub = app.add_subcommand("merge", "Combine shard outputs of one experiment into its results");
  sub->add_option("DIR", *dirs, "shard output directories")->required();
  sub->add_option("--out", *out, "output directory")->capture_default_str();
  sub->callback([dirs, out, &run] {
    run = [dirs, out]() {
      nlohmann::json first;
      std::vector<sim::RunRow> rows;
      std::set<int> seen;
      struct ShardDir {
        std::string dir;
        nlohmann::json meta;
        int rows = 0;
      };
      std::vector<ShardDir> per_dir;
      for (const auto& d : *dirs) {
        const std::string mp = (fs::path(d) / "shard.json").string(), rp = (fs::path(d) / "runs.csv").string();
        std::ifstream mf(mp), rf(rp);
        if (!mf) throw InputError(mp, "cannot open (is this an `animat experiment --shard` output directory?)");
        if (!rf) throw InputError(rp, "cannot open");
        nlohmann::json meta;
        try {
          meta = nlohmann::json::parse(mf);
        } catch (const std::exception& e) {
          throw InputError(mp, std::string("not valid JSON: ") + e.what());
        }
        for (const char* k : {"experiment", "runs", "runs_scale", "scenes", "shards", "total_runs"})
          if (!meta.contains(k)) throw InputError(mp, std::string("missing key '") + k + "'");
        if (first.is_null()) first = meta;
        for (const char* k : {"experiment", "runs", "runs_scale", "shards", "total_runs"})
          if (meta[k] != first[k]) throw InputError(mp + ": " + k, "differs from the first shard's (" + first[k].dump() + ")");
        std::stringstream ss;
        ss << rf.rdbuf();
        per_dir.push_back({d, meta, 0});
        for (auto& r : sim::parse_rows_csv(ss.str(), rp)) {
          if (!seen.insert(r.index).second) throw InputError(rp, "run " + std::to_string(r.index) + " appears in two shards");
          rows.push_back(r);
          ++per_dir.back().rows;
        }
      }
      const std::string name = first["experiment"];
      // The shards' scene seed (experiment --scene-seed; null without), or the plan is another one.
      std::optional<std::uint64_t> scene_seed;
      if (first.contains("scene_seed") && first["scene_seed"].is_number_unsigned()) scene_seed = first["scene_seed"].get<std::uint64_t>();
      const sim::ExperimentPlan plan = sim::plan_experiment(name, first["scenes"], first["runs"], first["runs_scale"], *out,
                                                            first.value("seed_index", 0), first.value("map_per_test", false),
                                                            scene_seed);
      // An interrupted shard holds fewer runs than its share: refuse it by name.
      for (const auto& [d, meta, n] : per_dir) {
        const int k = meta.value("shard", 1), want = sim::shard_size(plan, k - 1, first["shards"]);
        if (n != want)
          throw InputError(in_quotes(d), "shard " + std::to_string(k) + "/" + first["shards"].dump() + " is incomplete: " +
                                          std::to_string(n) + " of " + std::to_string(want) +
                                          " runs (stopped?); rerun its `animat experiment` command to finish it");
        if (meta.contains("plan") && meta["plan"] != sim::plan_fingerprint(plan))
          throw InputError(in_quotes(d), "was run with other scene files or options than these (plan fingerprint differs)");
      }
      if (rows.size() != plan.runs.size())
        throw InputError("merge", "the shards hold " + std::to_string(rows.size()) + " of the " +
                                      std::to_string(plan.runs.size()) + " runs of " + name + "; a shard is missing");
      std::sort(rows.begin(), rows.end(), [](auto& x, auto& y) { return x.index < y.index; });
      const sim::Analysis an = analyse_with_missing(name, rows, plan, 0);
      sim::write_experiment_outputs(*out, rows, an);
      std::printf("%s\nanimat merge: results in %s/\n", an.markdown.c_str(), out->c_str());
      return 0;
    };
  });
}

const Registrar r1{"experiment", add_experiment_command};
const Registrar r2{"reproduce", add_reproduce_command};
const Registrar r3{"merge", add_merge_command};

}  // namespace
}  // namespace animat::app
