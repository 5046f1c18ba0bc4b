// The reproduction report on small synthetic outcomes (never a real reproduce run): what each
// figure plots (golden CSVs), that figure text stays inside the image and does not collide
// (Cairo's measured extents), the per-row verdicts against the paper, the qualitative criteria,
// and that every file index.html refers to exists and decodes.
#include <cairo.h>
#include <gtest/gtest.h>

#include <set>

#include "report/chart.hpp"
#include "report/criteria.hpp"
#include "report/figures.hpp"
#include "report/report.hpp"
#include "sim/analysis.hpp"
#include "sim/statistics.hpp"
#include "test_util.hpp"

using namespace animat;
using namespace animat::report;

namespace {

const std::string kScenes = std::string(ANIMAT_SOURCE_DIR) + "/scenes";

// An outcome of experiment `name` with `runs` runs per row, rows filled by `fill(row, rep)`.
ExperimentOutcome outcome(const std::string& name, int runs, int seed_index,
                          const std::function<void(sim::RunRow&)>& fill) {
  ExperimentOutcome o;
  o.name = name;
  o.plan = sim::plan_experiment(name, kScenes, runs, 1.0, "/tmp", seed_index);
  for (const auto& r : o.plan.runs) {
    sim::RunRow row;
    row.index = r.index;
    row.row = r.row;
    row.replicate = r.replicate;
    row.row_label = r.row_label;
    fill(row);
    o.rows.push_back(row);
  }
  o.analysis = sim::analyse(name, o.rows, o.plan);
  return o;
}

// exp1: A survives 1000 + 1000 * replicate, B 500 + 100 * replicate.
ExperimentOutcome exp1(int runs, int seed_index = 0) {
  return outcome("exp1", runs, seed_index, [](sim::RunRow& r) {
    r.survival_s = r.row == 0 ? 1000.0 + 1000 * r.replicate : 500.0 + 100 * r.replicate;
  });
}

// A choice experiment where replicate < first_of(row) chose Ep1 and the rest Ep2.
ExperimentOutcome choices(const std::string& name, int runs, const std::function<int(int)>& first_of, int seed_index = 0) {
  return outcome(name, runs, seed_index, [&](sim::RunRow& r) { r.choice = r.replicate < first_of(r.row) ? "Ep1" : "Ep2"; });
}

void expect_inside_and_apart(const std::vector<TextBox>& boxes) {
  ASSERT_FALSE(boxes.empty());
  for (const auto& b : boxes) {
    EXPECT_GE(b.x0, 0) << b.text;
    EXPECT_GE(b.y0, 0) << b.text;
    EXPECT_LE(b.x1, kWidth) << b.text;
    EXPECT_LE(b.y1, kHeight) << b.text;
  }
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const TextBox &a = boxes[i], &b = boxes[j];
      const bool apart = a.x1 <= b.x0 + 0.5 || b.x1 <= a.x0 + 0.5 || a.y1 <= b.y0 + 0.5 || b.y1 <= a.y0 + 0.5;
      EXPECT_TRUE(apart) << "'" << a.text << "' overlaps '" << b.text << "'";
    }
}

}  // namespace

TEST(Chart, TextStaysInsideTheImageAndApart) {
  DotChart c;
  c.title = "A deliberately long title that cannot fit on one line of a nine hundred pixel wide figure, so it must wrap";
  c.ylabel = "share of runs choosing the first resource";
  for (int g = 0; g < 6; ++g) c.groups.push_back("row number " + std::to_string(g) + " with a long label");
  for (int l = 0; l < 5; ++l) {
    Layer layer{"legend entry " + std::to_string(l) + " that is rather long, 95 % CI (Wilson)", Layer::Style::Estimate, {0, 0, 1}, {}};
    for (int g = 0; g < 6; ++g) layer.marks.push_back({g, 0.1 * g, 0.05 * g, 0.15 * g});
    c.layers.push_back(layer);
  }
  expect_inside_and_apart(layout_text(c));
  LineChart l{"Experiment 1, condition A, run 0: E and E_P", "time (s)", "level", {{"E", {1, 0, 0}, {0, 7000, 14400}, {1, 0.2, 0.5}}}, 0, 1};
  expect_inside_and_apart(layout_text(l));
  // The real figures too.
  expect_inside_and_apart(layout_text(experiment_chart(choices("exp3_danger", 4, [](int) { return 2; }))));
  expect_inside_and_apart(layout_text(experiment_chart(exp1(10))));
}

TEST(Figures, Exp1SurvivalPlotsRunsMedianIntervalAndPaper) {
  const DotChart c = experiment_chart(exp1(6));
  // n = 6: the 95 % median interval is the range (ranks 1 and 6, coverage 0.969).
  EXPECT_EQ(chart_csv(c),
            "group,layer,style,value,lo,hi\n"
            "A: taxon + planning,our runs,point,1000,,\nA: taxon + planning,our runs,point,2000,,\n"
            "A: taxon + planning,our runs,point,3000,,\nA: taxon + planning,our runs,point,4000,,\n"
            "A: taxon + planning,our runs,point,5000,,\nA: taxon + planning,our runs,point,6000,,\n"
            "B: taxon only,our runs,point,500,,\nB: taxon only,our runs,point,600,,\nB: taxon only,our runs,point,700,,\n"
            "B: taxon only,our runs,point,800,,\nB: taxon only,our runs,point,900,,\nB: taxon only,our runs,point,1000,,\n"
            "A: taxon + planning,\"our median, 95 % CI (order statistics)\",estimate,3500,1000,6000\n"
            "B: taxon only,\"our median, 95 % CI (order statistics)\",estimate,750,500,1000\n"
            "A: taxon + planning,paper: median and range (Table 1),reference,14431.5,2531,17274\n"
            "B: taxon only,paper: median and range (Table 1),reference,4908,2518,8831\n");
}

TEST(Figures, LineChartCsvIsItsPoints) {
  const LineChart l{"t", "time (s)", "level", {{"E", {1, 0, 0}, {0, 0.5}, {1, 0.25}}, {"E_P, \"x\"", {0, 0, 1}, {0}, {0.5}}}, 0, 1};
  EXPECT_EQ(chart_csv(l), "series,x,y\nE,0,1\nE,0.5,0.25\n\"E_P, \"\"x\"\"\",0,0.5\n");
}

TEST(Figures, ChoiceSharesWithWilsonIntervalsBesideThePaper) {
  // exp 3.2 with 15 runs per ratio: 3, 4, 8 lefts (the paper's own counts).
  const int lefts[] = {3, 4, 8};
  const DotChart c = experiment_chart(choices("exp3_tmaze", 15, [&](int row) { return lefts[row]; }));
  const std::string csv = chart_csv(c);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "group,layer,style,value,lo,hi");
  // 3/15 = 0.2, Wilson [0.0705, 0.4519]: ours and the paper's coincide.
  EXPECT_NE(csv.find("exp3_tmaze_1,\"ours, 95 % CI (Wilson)\",estimate,0.2,0.0704"), std::string::npos) << csv;
  EXPECT_NE(csv.find("exp3_tmaze_1,\"paper, 95 % CI (Wilson)\",reference,0.2,0.0704"), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3 + 3);
}

TEST(Figures, SeedsChartOnePointPerSeedAndPooled) {
  // exp 2.1 at two seeds: 15 E_P1 at W_plan 0.65 in seed 0, 5 in seed 1.
  const auto s0 = choices("exp2_new", 15, [](int row) { return row == 0 ? 15 : 0; }, 0);
  const auto s1 = choices("exp2_new", 15, [](int row) { return row == 0 ? 5 : 0; }, 1);
  const std::vector<Pooled> p = pool_over_seeds({&s0, &s1});
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].row, "W_plan 0.65");
  EXPECT_EQ(p[0].k, 20);
  EXPECT_EQ(p[0].n, 30);
  EXPECT_EQ(p[0].per_seed, (std::vector<double>{1.0, 5.0 / 15}));
  EXPECT_NEAR(p[0].paper, 13.0 / 15, 1e-12);
  const std::string csv = chart_csv(seeds_chart({&s0, &s1}));
  EXPECT_NE(csv.find("W_plan 0.65,one scene seed,point,1,,\nW_plan 0.65,one scene seed,point,0.33333"), std::string::npos) << csv;
  EXPECT_NE(csv.find("W_plan 0.65,\"pooled over seeds, 95 % CI\",estimate,0.66666"), std::string::npos) << csv;
}

TEST(Analysis, RowsAreTestedAgainstThePaper) {
  // exp 2.1: the paper's own counts at W_plan 0.65 (13 / 2), the opposite at 0.45 (13 E_P1, 2 E_P2).
  const auto o = choices("exp2_new", 15, [](int row) { return row == 3 ? 10 : 13; });
  const std::string md = o.analysis.markdown;
  EXPECT_NE(md.find("| W_plan 0.65 | 13 / 2 | 13 / 2 | 0 | 13/15 = 0.87 [0.62, 0.96] | 13/15 = 0.87 [0.62, 0.96] | consistent with the paper (Fisher p = 1) |"),
            std::string::npos) << md;
  // 13 / 2 against 2 / 13: Fisher p = 0.000222.
  EXPECT_NE(md.find("| W_plan 0.45 | 2 / 13 | 13 / 2 | 0 | 13/15 = 0.87 [0.62, 0.96] | 2/15 = 0.13 [0.04, 0.38] | differs, Fisher p = 0.000"), std::string::npos) << md;
  const auto& rows = o.analysis.results["rows"];
  EXPECT_NEAR(rows[2]["fisher_vs_paper_p"].get<double>(), sim::fisher_exact_two_sided(13, 2, 2, 13), 1e-12);
  // exp 3.1's no-DA controls have no count in the paper: said, not tested.
  const auto d = choices("exp3_danger", 4, [](int row) { return row >= 2 ? 3 : 2; });
  EXPECT_NE(d.analysis.markdown.find("differs: 1 of 4 not E_P1 (no count to test)"), std::string::npos) << d.analysis.markdown;
  // exp 1: every A run below the paper's median: sign test p = 2 / 2^10.
  const auto e = exp1(10);
  EXPECT_NEAR(e.analysis.results["A"]["sign_test_vs_paper_p"].get<double>(), 2.0 / 1024, 1e-12);
  EXPECT_NE(e.analysis.markdown.find("differs, sign test p = 0.00195"), std::string::npos) << e.analysis.markdown;
}

TEST(Criteria, PredicatesOverOneSeedsResults) {
  auto holds = [](const std::string& text, const ExperimentOutcome& o) {
    for (const auto& c : paper_criteria())
      if (c.text == text) return c.holds(o.analysis.results);
    ADD_FAILURE() << "no criterion '" << text << "'";
    return std::optional<bool>{};
  };
  // exp 2.1 rows 0.65, 0.55, 0.45, control: 13, 7, 2, 10 of 15 (control 10 of 15 < 0.9).
  const int e21[] = {13, 7, 2, 10};
  const auto a = choices("exp2_new", 15, [&](int row) { return e21[row]; });
  EXPECT_EQ(holds("E_P1 the majority at W_plan 0.65", a), true);
  EXPECT_EQ(holds("E_P2 the majority at W_plan 0.45", a), true);
  EXPECT_EQ(holds("E_P1 count not rising as W_plan falls", a), true);
  EXPECT_EQ(holds("control >= 9/10 E_P1", a), false);
  const int rising[] = {2, 7, 13, 15};
  const auto b = choices("exp2_new", 15, [&](int row) { return rising[row]; });
  EXPECT_EQ(holds("E_P1 count not rising as W_plan falls", b), false);
  EXPECT_EQ(holds("E_P1 the majority at W_plan 0.65", b), false);
  // exp 1: A medians far above B but p with 3 + 3 runs cannot reach 0.01 (minimum 0.1).
  EXPECT_EQ(holds("A median above B with exact p < 0.01", exp1(3)), false);
  EXPECT_EQ(holds("A median above B with exact p < 0.01", exp1(10)), true);
  EXPECT_EQ(holds("A median >= 10,000 s", exp1(10)), false);
  // T-maze 3, 4, 8 lefts of 15: rights 12, 11, 7.
  const int lefts[] = {3, 4, 8};
  const auto t = choices("exp3_tmaze", 15, [&](int row) { return lefts[row]; });
  EXPECT_EQ(holds("right the majority at ratio 1 and 1.5", t), true);
  EXPECT_EQ(holds("fewer rights at ratio 2 than at 1", t), true);
  // A criterion of another experiment's results answers nothing.
  EXPECT_EQ(holds("every test reaches E_P1", t), std::nullopt);
}

namespace {

int csv_fields(const std::string& line) {
  int n = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) ++n;
  }
  return n;
}

// The file decodes as what its extension says.
void expect_decodes(const std::filesystem::path& p) {
  const std::string ext = p.extension().string(), bytes = test::read_file(p);
  if (ext == ".png") {
    cairo_surface_t* s = cairo_image_surface_create_from_png(p.c_str());
    EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS) << p;
    EXPECT_EQ(cairo_image_surface_get_width(s), kWidth) << p;
    EXPECT_EQ(cairo_image_surface_get_height(s), kHeight) << p;
    cairo_surface_destroy(s);
  } else if (ext == ".svg") {
    EXPECT_EQ(bytes.rfind("<?xml", 0), 0u) << p;
    EXPECT_NE(bytes.find("<svg"), std::string::npos) << p;
    EXPECT_NE(bytes.find("</svg>"), std::string::npos) << p;
  } else if (ext == ".csv") {
    std::istringstream in(bytes);
    std::string line;
    ASSERT_TRUE(std::getline(in, line)) << p;
    const int fields = csv_fields(line);
    int lines = 0;
    while (std::getline(in, line)) {
      EXPECT_EQ(csv_fields(line), fields) << p << ": " << line;
      ++lines;
    }
    EXPECT_GT(lines, 0) << p;
  } else {
    ADD_FAILURE() << "unexpected file type " << p;
  }
}

}  // namespace

TEST(Report, IndexHtmlReferencesFilesThatExistAndDecode) {
  ReportInput in;
  in.command = "animat reproduce --seeds 2";
  for (int k = 0; k < 2; ++k) {
    SeedOutcome s{k, std::nullopt, {}};
    s.experiments.push_back(exp1(4, k));
    s.experiments.push_back(choices("exp3_tmaze", 3, [k](int row) { return (row + k) % 3; }, k));
    in.seeds.push_back(s);
  }
  in.energy = LineChart{"E and E_P", "time (s)", "level", {{"E", {1, 0, 0}, {0, 10, 20}, {1, 0.5, 0.9}}}, 0, 1};
  const auto d = test::scratch_dir("report");
  write_report(d.string(), in);
  const std::string html = test::read_file(d / "index.html");
  ASSERT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  // Every src="..." and href="..." value, by a scan (std::regex drew GCC 12's
  // -Wmaybe-uninitialized false positives in the ASan build).
  std::set<std::string> refs;
  for (const std::string key : {"src=\"", "href=\""})
    for (auto at = html.find(key); at != std::string::npos; at = html.find(key, at + 1)) {
      const auto b = at + key.size(), e = html.find('"', b);
      if (e != std::string::npos && e > b) refs.insert(html.substr(b, e - b));
    }
  // Per figure a PNG, an SVG and a CSV: exp1, its energy trace, the T-maze, and a seeds figure per experiment.
  EXPECT_EQ(refs.size(), 3u * 5);
  for (const auto& r : refs) {
    ASSERT_TRUE(std::filesystem::exists(d / r)) << r;
    expect_decodes(d / r);
  }
  const std::string md = test::read_file(d / "report.md");
  EXPECT_NE(md.find("![Experiment 1: survival time per run](figures/exp1.png)"), std::string::npos);
  EXPECT_NE(md.find("| exp3_tmaze | fewer rights at ratio 2 than at 1 | "), std::string::npos) << md;
  EXPECT_NE(md.find("Robustness over 2 scene seeds"), std::string::npos);
  // The summary: T-maze ratio 1 has 0 lefts of 3 at seed 0 and 1 of 3 at seed 1 (row + k) % 3.
  EXPECT_NE(md.find("| exp3_tmaze | exp3_tmaze_1 | share left | 0.20 | 0/3 = 0.00 [0.00, 0.56] | consistent with the paper (Fisher p = 1) | "
                    "1/6 = 0.17 [0.03, 0.56] | consistent with the paper (Fisher p = 1) | 0.00 to 0.33 (0.00, 0.33) |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| exp1 | A vs B, exact Mann-Whitney p | p | < 0.01 | "), std::string::npos) << md;
}

TEST(Report, ExplicitSceneSeedsNameTheSeedsAndCountThePairs) {
  // --scene-seeds: the tables name each seed by its value, and the criteria table says how
  // many (result, seed) pairs hold and at how many seeds all of them do; with one experiment
  // only, the others' results have no row.
  ReportInput in;
  in.command = "animat reproduce --scene-seeds 101-102 --experiments exp3_tmaze";
  for (int k = 0; k < 2; ++k) {
    SeedOutcome s{k, 101u + static_cast<std::uint64_t>(k), {}};
    // seed 101: rights 15, 15, 3 of 15 at ratios 1, 1.5, 2 (both T-maze results hold); 102: all left.
    s.experiments.push_back(choices("exp3_tmaze", 15, [k](int row) { return k == 0 ? (row < 2 ? 0 : 12) : 15; }, k));
    in.seeds.push_back(s);
  }
  const std::string md = build_report(in).doc.markdown();
  EXPECT_NE(md.find("ours, scene seed 101 [95 % CI]"), std::string::npos) << md;
  EXPECT_NE(md.find("seed by seed (scene seed: yes / no / -)"), std::string::npos) << md;
  EXPECT_NE(md.find("101: yes, 102: no"), std::string::npos) << md;
  EXPECT_NE(md.find("The paper's experiments at scene seed 101"), std::string::npos) << md;
  EXPECT_NE(md.find("2 of 4 (result, seed) pairs hold; every result holds at 1 of 2 scene seeds."), std::string::npos) << md;
  EXPECT_EQ(md.find("| exp1 | A median"), std::string::npos) << md;  // exp 1 not run: no row
  EXPECT_EQ(md.find("index"), std::string::npos) << md;
}

TEST(Document, HtmlEscapesTextAndKeepsCodeSpans) {
  sim::Document doc;
  doc.heading(2, "E_P < 1 & more");
  doc.text("run `animat reproduce --seeds 3` <now>");
  doc.table({{"a", "b"}, {{"1 < 2", "`x`"}}});
  const std::string h = doc.html("t");
  EXPECT_NE(h.find("<h2>E_P &lt; 1 &amp; more</h2>"), std::string::npos) << h;
  EXPECT_NE(h.find("<p>run <code>animat reproduce --seeds 3</code> &lt;now&gt;</p>"), std::string::npos) << h;
  EXPECT_NE(h.find("<td>1 &lt; 2</td><td><code>x</code></td>"), std::string::npos) << h;
  EXPECT_EQ(doc.markdown(), "## E_P < 1 & more\n\nrun `animat reproduce --seeds 3` <now>\n\n| a | b |\n| --- | --- |\n| 1 < 2 | `x` |\n\n");
}

TEST(Analysis, TrapTimePerRow) {
  // Row A: every run 1000 s long, 100 s of it stuck and 250 s under the reflex; row B: none.
  const auto o = outcome("exp1", 2, 0, [](sim::RunRow& r) {
    r.survival_s = 1000;
    r.stuck_s = r.row == 0 ? 100 : 0;
    r.reflex_s = r.row == 0 ? 250 : 0;
  });
  const auto& t = o.analysis.results["traps"]["A: taxon + planning"];
  EXPECT_DOUBLE_EQ(t["stuck_s"].get<double>(), 200.0);
  EXPECT_DOUBLE_EQ(t["run_time_s"].get<double>(), 2000.0);
  EXPECT_NE(o.analysis.markdown.find("| A: taxon + planning | 2 | 200 s (10.0 %) | 500 s (25.0 %) |"), std::string::npos)
      << o.analysis.markdown;
  EXPECT_NE(o.analysis.markdown.find("| B: taxon only | 2 | 0 s (0.0 %) | 0 s (0.0 %) |"), std::string::npos);
}
