#include "sim/experiment.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>
#include <type_traits>
#include <variant>

#include "core/csv.hpp"
#include "core/errors.hpp"

namespace animat::sim {

namespace fs = std::filesystem;

std::vector<std::string> experiment_names() {
  return {"exp1", "exp2_new", "exp2_exhausted", "exp3_danger", "exp3_tmaze"};
}

namespace {

int scaled(int paper_runs, int runs_override, double scale) {
  if (runs_override > 0) return runs_override;
  return std::max(1, static_cast<int>(std::lround(paper_runs * scale)));
}

std::uint64_t run_seed(std::uint64_t scene_seed, const std::string& exp, int row, int rep) {
  const std::string key = exp + "/" + std::to_string(row) + "/" + std::to_string(rep);
  return derive_seed(scene_seed, key.c_str());
}

int add_scene(ExperimentPlan& p, const std::string& dir, const std::string& file) {
  const std::string path = (fs::path(dir) / file).string();
  p.scenes.push_back(world::load_scene(path));
  p.scenes.back().seed = p.scene_seed_value ? *p.scene_seed_value : scene_seed(p.scenes.back().seed, p.seed_index);
  p.scene_paths.push_back(path);
  return static_cast<int>(p.scenes.size()) - 1;
}

// Mapping spec for scene i if its protocol has a mapping phase; returns the map path or "".
// `test` empty: the protocol's one pre-built map (the paper's); "row/replicate": that test's own
// map (ExperimentPlan::map_per_test), from its own mapping seed.
std::string add_mapping(ExperimentPlan& p, int scene, const std::string& out_dir, const std::string& test = "") {
  const world::Scene& s = p.scenes[scene];
  if (s.protocol.mapping_duration_s <= 0) return "";
  MappingSpec m;
  m.scene = scene;
  m.seed = test.empty() ? mapping_seed(s) : derive_seed(s.seed, ("mapping/" + test).c_str());
  m.duration_s = s.protocol.mapping_duration_s;
  std::string file = s.name + (test.empty() ? "" : "." + test) + ".map.json";
  std::replace(file.begin(), file.end(), '/', '_');
  m.map_path = (fs::path(out_dir) / "maps" / file).string();
  p.mappings.push_back(m);
  return m.map_path;
}

// Rows of a scene's protocol (or one default row) as runs.
void add_protocol_rows(ExperimentPlan& p, int scene, const std::string& out_dir, int runs_override, double scale,
                       const std::string& label_prefix) {
  const std::string shared_map = p.map_per_test ? "" : add_mapping(p, scene, out_dir);
  const world::Scene& s = p.scenes[scene];
  std::vector<world::ProtocolRow> rows = s.protocol.rows;
  if (rows.empty()) rows.push_back(world::ProtocolRow{});
  for (const auto& r : rows) {
    const int row = static_cast<int>(p.row_labels.size());
    const std::string label = label_prefix + (r.label.empty() ? s.name : r.label);
    p.row_labels.push_back(label);
    const int n = scaled(r.runs.value_or(s.protocol.runs), runs_override, scale);
    for (int i = 0; i < n; ++i) {
      RunSpec rs;
      rs.index = static_cast<int>(p.runs.size());
      rs.row = row;
      rs.row_label = label;
      rs.replicate = i;
      rs.scene = scene;
      rs.params.run.seed = run_seed(s.seed, p.name, row, i);
      rs.params.run.map_in =
          p.map_per_test ? add_mapping(p, scene, out_dir, std::to_string(row) + "/" + std::to_string(i)) : shared_map;
      rs.params.run.absent = r.absent;
      rs.params.run.overrides = r.overrides;
      rs.rule.max_duration_s = s.protocol.max_duration_s;
      rs.rule.stop_on_reload_ep = s.protocol.stop_on == world::StopOn::ReloadEp;
      p.runs.push_back(rs);
    }
  }
}

}  // namespace

std::uint64_t scene_seed(std::uint64_t own, int seed_index) {
  if (seed_index == 0) return own;
  const std::string key = "scene seed " + std::to_string(seed_index);
  return derive_seed(own, key.c_str());
}

ExperimentPlan plan_experiment(const std::string& name, const std::string& scenes_dir, int runs_override,
                               double runs_scale, const std::string& out_dir, int seed_index, bool map_per_test,
                               std::optional<std::uint64_t> scene_seed_value) {
  ExperimentPlan p;
  p.name = name;
  p.seed_index = seed_index;
  p.scene_seed_value = scene_seed_value;
  p.map_per_test = map_per_test;
  if (name == "exp1") {
    const int sc = add_scene(p, scenes_dir, "exp1.json");
    const world::Scene& s = p.scenes[sc];
    for (int c = 0; c < 2; ++c) {
      const int row = c;
      p.row_labels.push_back(kExp1RowLabels[c]);
      const int n = scaled(s.protocol.runs, runs_override, runs_scale);
      for (int i = 0; i < n; ++i) {
        RunSpec rs;
        rs.index = static_cast<int>(p.runs.size());
        rs.row = row;
        rs.row_label = p.row_labels.back();
        rs.replicate = i;
        rs.scene = sc;
        rs.params.run.condition = c == 0 ? Condition::A : Condition::B;
        rs.params.run.seed = run_seed(s.seed, name, row, i);
        rs.rule.max_duration_s = s.protocol.max_duration_s;
        p.runs.push_back(rs);
      }
    }
  } else if (name == "exp2_new" || name == "exp2_exhausted") {
    const int sc = add_scene(p, scenes_dir, name + ".json");
    add_protocol_rows(p, sc, out_dir, runs_override, runs_scale, "");
  } else if (name == "exp3_danger") {
    const int sc = add_scene(p, scenes_dir, "exp3_danger.json");
    add_protocol_rows(p, sc, out_dir, runs_override, runs_scale, "DA, ");
    const int nc = add_scene(p, scenes_dir, "exp3_nodanger.json");
    add_protocol_rows(p, nc, out_dir, runs_override, runs_scale, "no DA, ");
  } else if (name == "exp3_tmaze") {
    for (const char* f : {"exp3_tmaze_1.json", "exp3_tmaze_1.5.json", "exp3_tmaze_2.json"}) {
      const int sc = add_scene(p, scenes_dir, f);
      add_protocol_rows(p, sc, out_dir, runs_override, runs_scale, "");
    }
  } else {
    std::string known;
    for (const auto& n : experiment_names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("experiment", "unknown experiment '" + name + "' (known: " + known + ")");
  }
  return p;
}

namespace {

// Runs f(i) for i in items on `jobs` threads; f must only write its own slot.
void parallel_for(int count, int jobs, const std::function<void(int)>& f, const Progress& progress) {
  std::atomic<int> next{0}, done{0};
  std::mutex m;
  std::exception_ptr error;
  auto worker = [&]() {
    while (true) {
      const int i = next.fetch_add(1);
      if (i >= count) return;
      try {
        f(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!error) error = std::current_exception();
        next.store(count);
        return;
      }
      const int d = done.fetch_add(1) + 1;
      if (progress) {
        std::lock_guard<std::mutex> lock(m);
        progress(d, count);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < std::max(1, std::min(jobs, count)); ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace

std::unique_ptr<Simulation> mapping_simulation(const world::Scene& scene, std::uint64_t seed, const nav::NavParams& nav) {
  SimParams p;
  p.run.seed = seed;
  p.run.phase = world::Phase::Mapping;
  p.run.condition = Condition::A;
  p.run.overrides.E = 1.0;
  p.run.overrides.Ep = 1.0;
  p.model.nav = nav;
  // The mapping run explores with the exp1_2 ventral weights: exp 3.1's preset weighs
  // Expl by 0.05 (SalComputVentral2), which moves no ventral channel when nothing is
  // needed (E = E_P = 1): its mapping run stood at the start and saved a one-node map.
  // The paper only says the map was "previously built".
  world::Scene mapping_scene = scene;
  mapping_scene.saliences.preset = "exp1_2";
  return std::make_unique<Simulation>(mapping_scene, p);
}

bool run_mapping(const world::Scene& scene, std::uint64_t seed, double duration_s, const std::string& map_path,
                 const std::atomic<bool>* interrupt) {
  const std::unique_ptr<Simulation> sim = mapping_simulation(scene, seed);
  StopRule rule;
  rule.max_duration_s = duration_s;
  if (run_to_end(*sim, rule, nullptr, interrupt).cause == EndCause::Interrupted) return false;
  sim->save_map(map_path);
  return true;
}

std::uint64_t mapping_seed(const world::Scene& scene) { return derive_seed(scene.seed, "mapping"); }

void run_mappings(const ExperimentPlan& plan, int jobs, const Progress& progress, const std::atomic<bool>* interrupt) {
  parallel_for(
      static_cast<int>(plan.mappings.size()), jobs,
      [&](int i) {
        const MappingSpec& m = plan.mappings[i];
        if (fs::exists(m.map_path)) return;  // saved whole by an earlier attempt at this plan
        fs::create_directories(fs::path(m.map_path).parent_path());
        run_mapping(plan.scenes[m.scene], m.seed, m.duration_s, m.map_path, interrupt);
      },
      progress);
}

int shard_size(const ExperimentPlan& plan, int shard_index, int shard_count) {
  int n = 0;
  for (const auto& r : plan.runs) n += r.index % shard_count == shard_index;
  return n;
}

std::vector<RunRow> run_experiment(const ExperimentPlan& plan, int jobs, int shard_index, int shard_count,
                                   const std::atomic<bool>* interrupt, const Progress& progress,
                                   const std::vector<RunRow>& done, const std::function<void(const RunRow&)>& on_finished) {
  std::vector<bool> finished(plan.runs.size(), false);
  for (const auto& r : done) finished.at(r.index) = true;
  std::vector<int> mine;
  for (const auto& r : plan.runs)
    if (r.index % shard_count == shard_index && !finished[r.index]) mine.push_back(r.index);
  std::vector<RunRow> rows(mine.size());
  std::vector<char> kept(mine.size(), 0);
  std::mutex log_mu;
  parallel_for(
      static_cast<int>(mine.size()), jobs,
      [&](int k) {
        if (interrupt && interrupt->load(std::memory_order_relaxed)) return;
        const RunSpec& r = plan.runs[mine[k]];
        Simulation sim(plan.scenes[r.scene], r.params);
        const RunSummary s = run_to_end(sim, r.rule, nullptr, interrupt);
        if (s.cause == EndCause::Interrupted) return;  // not a result
        RunRow& out = rows[k];
        out.index = r.index;
        out.row = r.row;
        out.replicate = r.replicate;
        out.row_label = r.row_label;
        out.scene = plan.scenes[r.scene].name;
        out.condition = s.condition;
        out.end_cause = end_cause_name(s.cause);
        out.choice = s.cause == EndCause::ReloadEp ? s.reload_ep_resource : (r.rule.stop_on_reload_ep ? "timeout" : "");
        out.first_reload = s.first_reload_resource;
        out.seed = s.seed;
        out.survival_s = s.survival_s;
        out.distance_m = s.distance_m;
        out.stuck_s = s.stuck_s;
        out.reflex_s = s.reflex_s;
        out.wall_s = s.wall_s;
        kept[k] = 1;
        if (on_finished) {
          std::lock_guard<std::mutex> lock(log_mu);
          on_finished(out);
        }
      },
      progress);
  std::vector<RunRow> all = done;
  for (size_t k = 0; k < rows.size(); ++k)
    if (kept[k]) all.push_back(rows[k]);
  std::sort(all.begin(), all.end(), [](const RunRow& x, const RunRow& y) { return x.index < y.index; });
  return all;
}

namespace {

// runs.csv's columns in file order, named once: the header, the writer and the reader all walk
// this table, so a column is added in one place and the field count follows from it.
using RowField = std::variant<int RunRow::*, std::uint64_t RunRow::*, double RunRow::*, std::string RunRow::*>;
struct RowColumn {
  const char* name;
  RowField field;
};
const RowColumn kRowColumns[] = {
    {"index", &RunRow::index},          {"row", &RunRow::row},
    {"row_label", &RunRow::row_label},  {"replicate", &RunRow::replicate},
    {"scene", &RunRow::scene},          {"seed", &RunRow::seed},
    {"condition", &RunRow::condition},  {"end_cause", &RunRow::end_cause},
    {"survival_s", &RunRow::survival_s}, {"choice", &RunRow::choice},
    {"first_reload", &RunRow::first_reload}, {"distance_m", &RunRow::distance_m},
    {"stuck_s", &RunRow::stuck_s},      {"reflex_s", &RunRow::reflex_s},
    {"wall_s", &RunRow::wall_s},
};
constexpr std::size_t kRowFields = std::size(kRowColumns);

std::string rows_header() {
  std::string h;
  // Built with append(): GCC 12's -Wrestrict misfires on `h += "," + std::string(name)`.
  for (const RowColumn& c : kRowColumns) h.append(h.empty() ? "" : ",").append(c.name);
  return h;
}

void append_field(std::string& out, const RunRow& r, const RowField& field) {
  std::visit(
      [&](auto member) {
        const auto& v = r.*member;
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, double>) {
          append_double(out, v);
        } else if constexpr (std::is_same_v<T, std::string>) {
          std::string text = v;  // the analysis takes labels from the plan; keep the CSV flat
          std::replace(text.begin(), text.end(), ',', ';');
          out += text;
        } else {
          out += std::to_string(v);
        }
      },
      field);
}

// Field c (0-based) of line n into its column of r; InputError naming the file, line and column.
void read_field(RunRow& r, const RowField& field, std::string_view text, const std::string& file, long n, int c) {
  std::visit(
      [&](auto member) {
        auto& v = r.*member;
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>) {
          v = std::string(text);
        } else if constexpr (std::is_same_v<T, std::uint64_t>) {
          try {
            v = std::stoull(std::string(text));
          } catch (...) {
            throw InputError(location(file, n, c + 1), "expected an unsigned seed, got '" + std::string(text) + "'");
          }
        } else {
          const auto x = parse_finite(text);
          if (!x) throw InputError(location(file, n, c + 1), "expected a number, got '" + std::string(text) + "'");
          v = static_cast<T>(*x);
        }
      },
      field);
}

}  // namespace

std::string rows_csv(const std::vector<RunRow>& rows) {
  std::string out = rows_header() + '\n';
  for (const auto& r : rows) {
    for (const RowColumn& c : kRowColumns) {
      append_field(out, r, c.field);
      out += ',';
    }
    out.back() = '\n';
  }
  return out;
}

std::vector<RunRow> parse_rows_csv(const std::string& text, const std::string& file) {
  std::vector<RunRow> rows;
  std::istringstream in(text);
  std::string line;
  long n = 0;
  const std::string header = rows_header();
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (n == 1) {
      if (line != header) throw InputError(location(file, 1), "bad header: expected '" + header + "'");
      continue;
    }
    if (line.empty()) continue;
    const auto f = split_csv_line(line);
    if (f.size() != kRowFields)
      throw InputError(location(file, n), "expected " + std::to_string(kRowFields) + " fields, got " + std::to_string(f.size()));
    RunRow r;
    for (std::size_t c = 0; c < kRowFields; ++c) read_field(r, kRowColumns[c].field, f[c], file, n, static_cast<int>(c));
    rows.push_back(r);
  }
  if (n == 0) throw InputError(file, "empty file: expected the runs.csv header");
  return rows;
}

}  // namespace animat::sim
