// The reproduction report of `animat reproduce`: report.md and index.html (one Document, two
// renderings) and the figures under figures/ (PNG + SVG + CSV each), from the outcomes of every
// experiment at one or more scene seeds (sim::plan_experiment's seed_index, or the explicit seeds
// of `--scene-seeds`). Seed index 0, the scenes' own seeds (or the first explicit seed), gives the
// main tables (paper beside ours, per-row tests, the paper's tests
// on our data); with more seeds the report adds, per row, the pooled counts and the spread over
// seeds (a table and a figure, one point per seed and the pooled value), and, per qualitative
// result of the paper (issue 11's list, report/criteria.hpp), in how many seeds it appears.
// Nothing here runs a simulation: the caller passes the rows (and an E/E_P trace for the
// energy figure), so tests can feed small synthetic outcomes.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "report/chart.hpp"
#include "sim/analysis.hpp"

namespace animat::report {

struct ExperimentOutcome {
  std::string name;
  sim::ExperimentPlan plan;
  std::vector<sim::RunRow> rows;
  sim::Analysis analysis;
};

struct SeedOutcome {
  int seed_index = 0;
  std::optional<std::uint64_t> scene_seed;  // set: the scenes ran at this seed (`--scene-seeds`), not at an index
  std::vector<ExperimentOutcome> experiments;  // in sim::experiment_names() order; fewer if interrupted
};

struct ReportInput {
  std::string command;             // how the report was made, printed at its top
  std::vector<SeedOutcome> seeds;  // seeds[0] is seed index 0
  std::optional<LineChart> energy;  // E and E_P of one exp 1 run
};

// The document (tables + figure references) and the charts it refers to, by file stem.
struct Report {
  sim::Document doc;
  std::vector<std::pair<std::string, DotChart>> dot_figures;
  std::vector<std::pair<std::string, LineChart>> line_figures;
};
Report build_report(const ReportInput& in);

// Writes out_dir/report.md, out_dir/index.html and out_dir/figures/*.{png,svg,csv}.
void write_report(const std::string& out_dir, const ReportInput& in);

}  // namespace animat::report
