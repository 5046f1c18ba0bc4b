#include "sim/experiment.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <thread>

#include "core/csv.hpp"
#include "core/errors.hpp"
#include "sim/paths.hpp"
#include "sim/statistics.hpp"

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
  p.scenes.back().seed = scene_seed(p.scenes.back().seed, p.seed_index);
  p.scene_paths.push_back(path);
  return static_cast<int>(p.scenes.size()) - 1;
}

// Mapping spec for scene i if its protocol has a mapping phase; returns the map path or "".
std::string add_mapping(ExperimentPlan& p, int scene, const std::string& out_dir) {
  const world::Scene& s = p.scenes[scene];
  if (s.protocol.mapping_duration_s <= 0) return "";
  MappingSpec m;
  m.scene = scene;
  m.seed = derive_seed(s.seed, "mapping");
  m.duration_s = s.protocol.mapping_duration_s;
  m.map_path = (fs::path(out_dir) / "maps" / (s.name + ".map.json")).string();
  p.mappings.push_back(m);
  return m.map_path;
}

// Rows of a scene's protocol (or one default row) as runs.
void add_protocol_rows(ExperimentPlan& p, int scene, const std::string& map_path, int runs_override, double scale,
                       const std::string& label_prefix) {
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
      rs.params.seed = run_seed(s.seed, p.name, row, i);
      rs.params.map_in = map_path;
      rs.params.absent = r.absent;
      rs.params.E = r.E;
      rs.params.Ep = r.Ep;
      rs.params.fear = r.fear;
      rs.params.w_plan = r.w_plan;
      rs.params.w_taxon_ep = r.w_taxon_ep;
      rs.rule.max_duration_s = s.protocol.max_duration_s;
      rs.rule.stop_on_reload_ep = s.protocol.stop_on == "reload_Ep";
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
                               double runs_scale, const std::string& out_dir, int seed_index) {
  ExperimentPlan p;
  p.name = name;
  p.seed_index = seed_index;
  if (name == "exp1") {
    const int sc = add_scene(p, scenes_dir, "exp1.json");
    const world::Scene& s = p.scenes[sc];
    for (int c = 0; c < 2; ++c) {
      const int row = c;
      p.row_labels.push_back(c == 0 ? "A: taxon + planning" : "B: taxon only");
      const int n = scaled(s.protocol.runs, runs_override, runs_scale);
      for (int i = 0; i < n; ++i) {
        RunSpec rs;
        rs.index = static_cast<int>(p.runs.size());
        rs.row = row;
        rs.row_label = p.row_labels.back();
        rs.replicate = i;
        rs.scene = sc;
        rs.params.condition = c == 0 ? Condition::A : Condition::B;
        rs.params.seed = run_seed(s.seed, name, row, i);
        rs.rule.max_duration_s = s.protocol.max_duration_s;
        p.runs.push_back(rs);
      }
    }
  } else if (name == "exp2_new" || name == "exp2_exhausted") {
    const int sc = add_scene(p, scenes_dir, name + ".json");
    add_protocol_rows(p, sc, add_mapping(p, sc, out_dir), runs_override, runs_scale, "");
  } else if (name == "exp3_danger") {
    const int sc = add_scene(p, scenes_dir, "exp3_danger.json");
    add_protocol_rows(p, sc, add_mapping(p, sc, out_dir), runs_override, runs_scale, "DA, ");
    const int nc = add_scene(p, scenes_dir, "exp3_nodanger.json");
    add_protocol_rows(p, nc, add_mapping(p, nc, out_dir), runs_override, runs_scale, "no DA, ");
  } else if (name == "exp3_tmaze") {
    for (const char* f : {"exp3_tmaze_1.json", "exp3_tmaze_1.5.json", "exp3_tmaze_2.json"}) {
      const int sc = add_scene(p, scenes_dir, f);
      add_protocol_rows(p, sc, add_mapping(p, sc, out_dir), runs_override, runs_scale, "");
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

void run_mappings(const ExperimentPlan& plan, int jobs, const Progress& progress) {
  parallel_for(
      static_cast<int>(plan.mappings.size()), jobs,
      [&](int i) {
        const MappingSpec& m = plan.mappings[i];
        fs::create_directories(fs::path(m.map_path).parent_path());
        SimParams p;
        p.seed = m.seed;
        p.phase = world::Phase::Mapping;
        p.condition = Condition::A;
        p.E = 1.0;
        p.Ep = 1.0;
        // The mapping run explores with the exp1_2 ventral weights: exp 3.1's preset weighs
        // Expl by 0.05 (SalComputVentral2), which moves no ventral channel when nothing is
        // needed (E = E_P = 1): its mapping run stood at the start and saved a one-node map.
        // The paper only says the map was "previously built".
        world::Scene mapping_scene = plan.scenes[m.scene];
        mapping_scene.saliences.preset = "exp1_2";
        Simulation sim(mapping_scene, p);
        StopRule rule;
        rule.max_duration_s = m.duration_s;
        run_to_end(sim, rule, nullptr, nullptr);
        sim.save_map(m.map_path);
      },
      progress);
}

std::vector<RunRow> run_experiment(const ExperimentPlan& plan, int jobs, int shard_index, int shard_count,
                                   const std::atomic<bool>* interrupt, const Progress& progress) {
  std::vector<int> mine;
  for (const auto& r : plan.runs)
    if (r.index % shard_count == shard_index) mine.push_back(r.index);
  std::vector<RunRow> rows(mine.size());
  parallel_for(
      static_cast<int>(mine.size()), jobs,
      [&](int k) {
        const RunSpec& r = plan.runs[mine[k]];
        Simulation sim(plan.scenes[r.scene], r.params);
        const RunSummary s = run_to_end(sim, r.rule, nullptr, interrupt);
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
        out.wall_s = s.wall_s;
      },
      progress);
  return rows;
}

std::string rows_csv(const std::vector<RunRow>& rows) {
  std::string out = "index,row,row_label,replicate,scene,seed,condition,end_cause,survival_s,choice,first_reload,distance_m,wall_s\n";
  for (const auto& r : rows) {
    std::string label = r.row_label;  // the analysis takes labels from the plan; keep the CSV flat
    std::replace(label.begin(), label.end(), ',', ';');
    out += std::to_string(r.index) + ',' + std::to_string(r.row) + ',' + label + ',' + std::to_string(r.replicate) +
           ',' + r.scene + ',' + std::to_string(r.seed) + ',' + r.condition + ',' + r.end_cause + ',';
    append_double(out, r.survival_s);
    out += ',' + r.choice + ',' + r.first_reload + ',';
    append_double(out, r.distance_m);
    out += ',';
    append_double(out, r.wall_s);
    out += '\n';
  }
  return out;
}

std::vector<RunRow> parse_rows_csv(const std::string& text, const std::string& file) {
  std::vector<RunRow> rows;
  std::istringstream in(text);
  std::string line;
  long n = 0;
  const std::string header = "index,row,row_label,replicate,scene,seed,condition,end_cause,survival_s,choice,first_reload,distance_m,wall_s";
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (n == 1) {
      if (line != header) throw InputError(location(file, 1), "bad header: expected '" + header + "'");
      continue;
    }
    if (line.empty()) continue;
    auto f = split_csv_line(line);
    if (f.size() != 13) throw InputError(location(file, n), "expected 13 fields, got " + std::to_string(f.size()));
    auto num = [&](int c) {
      auto v = parse_finite(f[c]);
      if (!v) throw InputError(location(file, n, c + 1), "expected a number, got '" + std::string(f[c]) + "'");
      return *v;
    };
    RunRow r;
    r.index = static_cast<int>(num(0));
    r.row = static_cast<int>(num(1));
    r.row_label = f[2];
    r.replicate = static_cast<int>(num(3));
    r.scene = f[4];
    try {
      r.seed = std::stoull(std::string(f[5]));
    } catch (...) {
      throw InputError(location(file, n, 6), "expected an unsigned seed, got '" + std::string(f[5]) + "'");
    }
    r.condition = f[6];
    r.end_cause = f[7];
    r.survival_s = num(8);
    r.choice = f[9];
    r.first_reload = f[10];
    r.distance_m = num(11);
    r.wall_s = num(12);
    rows.push_back(r);
  }
  if (n == 0) throw InputError(file, "empty file: expected the runs.csv header");
  return rows;
}

// ---------------------------------------------------------------------------------------------
// Analysis: the paper's numbers (MODEL.md §6) beside ours.
namespace {

std::string fmt(double v, int prec = 1) {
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

std::map<int, std::vector<const RunRow*>> by_row(const std::vector<RunRow>& rows) {
  std::map<int, std::vector<const RunRow*>> m;
  for (const auto& r : rows) m[r.row].push_back(&r);
  return m;
}

int count_choice(const std::vector<const RunRow*>& v, const std::string& c) {
  return static_cast<int>(std::count_if(v.begin(), v.end(), [&](const RunRow* r) { return r->choice == c; }));
}

Analysis analyse_exp1(const std::vector<RunRow>& rows, const ExperimentPlan& plan) {
  Analysis a;
  auto rr = by_row(rows);
  std::vector<double> A, B;
  for (auto* r : rr[0]) A.push_back(r->survival_s);
  for (auto* r : rr[1]) B.push_back(r->survival_s);
  const Summary sa = summarize(A), sb = summarize(B);
  const MannWhitney mw = mann_whitney_exact(A, B);
  const double cap = plan.scenes.empty() ? 14400 : plan.scenes[0].protocol.max_duration_s;
  auto capped = [&](const std::vector<double>& v) { return std::count_if(v.begin(), v.end(), [&](double x) { return x >= cap - 1e-6; }); };
  a.results["experiment"] = "exp1";
  a.results["cap_s"] = cap;
  for (auto [key, s, v] : {std::tuple{"A", sa, &A}, std::tuple{"B", sb, &B}}) {
    a.results[key] = {{"runs", s.n}, {"median_s", s.median}, {"min_s", s.min}, {"max_s", s.max}, {"reached_cap", capped(*v)}, {"survival_s", *v}};
  }
  a.results["mann_whitney"] = {{"U", mw.u_min}, {"U_A", mw.u}, {"p_two_sided_exact", mw.p_two_sided}};
  a.results["paper"] = {{"A", {{"median_s", 14431.5}, {"min_s", 2531}, {"max_s", 17274}}}, {"B", {{"median_s", 4908.0}, {"min_s", 2518}, {"max_s", 8831}}}, {"U", 15}, {"p", "< 0.01"}};
  std::ostringstream md;
  md << "### Experiment 1: survival (s), " << sa.n << " + " << sb.n << " runs, cap " << fmt(cap, 0) << " s\n\n"
     << "| condition | paper median | paper range | our median | our range | runs reaching the cap |\n|---|---|---|---|---|---|\n"
     << "| A: taxon + planning | 14431.5 | 2531 : 17274 | " << fmt(sa.median) << " | " << fmt(sa.min, 0) << " : " << fmt(sa.max, 0) << " | " << capped(A) << " / " << sa.n << " |\n"
     << "| B: taxon only | 4908.0 | 2518 : 8831 | " << fmt(sb.median) << " | " << fmt(sb.min, 0) << " : " << fmt(sb.max, 0) << " | " << capped(B) << " / " << sb.n << " |\n"
     << "| Mann-Whitney U | U = 15, p < 0.01 | | U = " << fmt(mw.u_min) << ", exact p = " << fmt_p(mw.p_two_sided) << " | | |\n\n"
     << "The paper's Table 1 caption swaps A and B (MODEL.md §6); its condition-A median and maximum exceed its own "
        "4-hour cap. Here a run that reaches the cap counts as surviving to the cap.\n";
  a.markdown = md.str();
  return a;
}

Analysis analyse_choices(const std::string& name, const std::vector<RunRow>& rows, const ExperimentPlan& plan) {
  Analysis a;
  auto rr = by_row(rows);
  a.results["experiment"] = name;
  std::ostringstream md;
  // Paper rows by our row label.
  std::map<std::string, std::pair<std::string, std::string>> paper;
  std::string c1 = "Ep1", c2 = "Ep2", h1 = "E_P1", h2 = "E_P2";
  if (name == "exp2_new") {
    paper = {{"W_plan 0.65", {"13", "2"}}, {"W_plan 0.55", {"7", "8"}}, {"W_plan 0.45", {"2", "13"}}, {"control, no E_P2", {"10", "0"}}};
    md << "### Experiment 2.1: new resource, choice of E_P (tests stop at ReloadE_P)\n\n";
  } else if (name == "exp3_danger") {
    paper = {{"DA, E_P 0.1", {"13", "7"}}, {"DA, E_P 0.5", {"2", "18"}}, {"no DA, E_P 0.5", {"all", "0"}}, {"no DA, E_P 0.1", {"all", "0"}}};
    md << "### Experiment 3.1: danger versus need, choice of E_P (F = 0.2)\n\n";
  } else {
    paper = {{"exp3_tmaze_1", {"3", "12"}}, {"exp3_tmaze_1.5", {"4", "11"}}, {"exp3_tmaze_2", {"8", "7"}}};
    h1 = "left (E_P)";
    h2 = "right (E_P + E)";
    md << "### Experiment 3.2: T-maze, branch chosen (E = E_P = 0.5)\n\n";
  }
  md << "| row | paper " << h1 << " | paper " << h2 << " | our " << h1 << " | our " << h2 << " | neither (stopped elsewhere / timeout) |\n|---|---|---|---|---|---|\n";
  for (auto& [row, v] : rr) {
    const std::string label = plan.row_labels.at(row);
    const int n1 = count_choice(v, c1), n2 = count_choice(v, c2), other = static_cast<int>(v.size()) - n1 - n2;
    a.results["rows"].push_back({{"row", label}, {"runs", v.size()}, {c1, n1}, {c2, n2}, {"other", other}});
    auto it = paper.find(label);
    md << "| " << label << " | " << (it != paper.end() ? it->second.first : "-") << " | " << (it != paper.end() ? it->second.second : "-")
       << " | " << n1 << " | " << n2 << " | " << other << " |\n";
  }
  if (name == "exp3_danger") {
    // Fisher on the two DA rows: [[Ep1, Ep2] at E_P 0.1, [Ep1, Ep2] at E_P 0.5].
    int r01 = -1, r05 = -1;
    for (size_t i = 0; i < plan.row_labels.size(); ++i) {
      if (plan.row_labels[i] == "DA, E_P 0.1") r01 = static_cast<int>(i);
      if (plan.row_labels[i] == "DA, E_P 0.5") r05 = static_cast<int>(i);
    }
    if (r01 >= 0 && r05 >= 0) {
      const int a1 = count_choice(rr[r01], c1), b1 = count_choice(rr[r01], c2), a2 = count_choice(rr[r05], c1), b2 = count_choice(rr[r05], c2);
      const double p = fisher_exact_two_sided(a1, b1, a2, b2);
      const double paper_p = fisher_exact_two_sided(13, 7, 2, 18);
      a.results["fisher"] = {{"table", {{a1, b1}, {a2, b2}}}, {"p_two_sided", p}, {"paper_table_p", paper_p}};
      md << "\nFisher's exact test (two-sided) on E_P1/E_P2 at E_P = 0.1 versus 0.5: ours p = " << fmt_p(p)
         << "; on the paper's counts p = " << fmt_p(paper_p) << " (the paper: p < 0.01).\n";
    }
  }
  a.results["paper"] = nlohmann::ordered_json::object();
  for (auto& [k, v] : paper) a.results["paper"][k] = {v.first, v.second};
  a.markdown = md.str();
  return a;
}

Analysis analyse_exhausted(const std::vector<RunRow>& rows, const ExperimentPlan& plan) {
  Analysis a;
  // The most direct path start -> E_P2 -> E_P1, driven with the world's own kinematics.
  const world::Scene& s = plan.scenes.at(0);
  const int i1 = s.resource_index("Ep1"), i2 = s.resource_index("Ep2");
  double direct_s = -1, direct_m = -1;
  if (i1 >= 0 && i2 >= 0) {
    // Clearance: the body radius plus 5 cm, so the driven disc does not scrape the walls.
    const world::FreeSpace space(s, 0.05, s.body.radius_m + 0.05);
    const world::Vec2 start{s.start.x_m, s.start.y_m};
    auto p1 = shortest_path(space, start, s.resources[i2].centre, s.sensors.usable_distance_m - 0.05);
    if (!p1.empty()) {
      auto p2 = shortest_path(space, p1.back(), s.resources[i1].centre, s.sensors.usable_distance_m - 0.05);
      if (!p2.empty()) {
        p1.insert(p1.end(), p2.begin() + 1, p2.end());
        direct_m = path_length(p1);
        direct_s = drive_along(s, world::Phase::Mapping, p1, s.resources[i1].centre, s.sensors.usable_distance_m, 0.05, 600);
      }
    }
  }
  std::vector<double> forget;
  int reached = 0;
  for (const auto& r : rows)
    if (r.choice == "Ep1") {
      ++reached;
      forget.push_back(r.survival_s - direct_s);
    }
  const Summary f = summarize(forget);
  a.results["experiment"] = "exp2_exhausted";
  a.results["direct_path_s"] = direct_s;
  a.results["direct_path_m"] = direct_m;
  a.results["runs"] = rows.size();
  a.results["reached_Ep1"] = reached;
  a.results["forgetting_s"] = {{"mean", f.mean}, {"sd", f.sd}, {"max", f.max}, {"values", forget}};
  a.results["paper"] = {{"reached_Ep1", "all 15"}, {"mean_s", 178}, {"sd_s", 78}, {"max_s", 300}, {"direct_path_s", 46}};
  std::ostringstream md;
  md << "### Experiment 2.2: exhausted resource, time to forget E_P2\n\n"
     << "| | paper | ours |\n|---|---|---|\n"
     << "| runs reaching E_P1 | 15 / 15 | " << reached << " / " << rows.size() << " |\n"
     << "| direct path start -> E_P2 -> E_P1 (s) | 46 | " << fmt(direct_s) << " (" << fmt(direct_m, 2) << " m, driven) |\n"
     << "| forgetting time mean (s) | 178 | " << fmt(f.mean) << " |\n"
     << "| forgetting time sd (s) | 78 | " << fmt(f.sd) << " |\n"
     << "| forgetting time max (s) | 300 | " << fmt(f.max) << " |\n";
  a.markdown = md.str();
  return a;
}

}  // namespace

Analysis analyse(const std::string& name, const std::vector<RunRow>& rows, const ExperimentPlan& plan) {
  if (name == "exp1") return analyse_exp1(rows, plan);
  if (name == "exp2_exhausted") return analyse_exhausted(rows, plan);
  return analyse_choices(name, rows, plan);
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
