// End-to-end tests of `animat bg`: output format, and every bad input is one line naming
// file, line and column, exit code 2, and no output file left behind.
#include <gtest/gtest.h>

#include <charconv>

#include "core/csv.hpp"
#include "test_util.hpp"

using namespace animat::test;
namespace fs = std::filesystem;

namespace {

class CliBg : public ::testing::Test {
 protected:
  fs::path dir = scratch_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::path out = dir / "trace.csv";

  RunResult bg(const std::string& schedule_text, const std::string& extra, const std::string& loop = "dorsal") {
    write_file(dir / "s.csv", schedule_text);
    return run_animat("bg --loop " + loop + " --saliences '" + (dir / "s.csv").string() + "' --out '" + out.string() + "' " + extra, dir);
  }

  // Asserts the contract for bad input.
  void expect_clean_error(const RunResult& r, const std::string& must_contain) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(must_contain), std::string::npos) << "stderr: " << r.err << " expected: " << must_contain;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out.string() + ".partial"));
  }
};

}  // namespace

TEST_F(CliBg, DorsalTraceHasTheDocumentedColumnsAndRows) {
  auto r = bg("t,d0,d1\n0,0,0\n0.5,0.7,0\n", "--duration 1 --every 10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = read_file(out);
  std::istringstream in(text);
  std::string header;
  std::getline(in, header);
  auto cols = animat::split_csv_line(header);
  ASSERT_EQ(cols.size(), 1u + 8 * 2 + 1);
  EXPECT_EQ(cols[0], "t");
  EXPECT_EQ(cols[1], "dorsal.d1.0");
  EXPECT_EQ(cols[2], "dorsal.d1.1");
  EXPECT_EQ(cols[9], "dorsal.ep.0");
  EXPECT_EQ(cols[16], "dorsal.p.1");
  EXPECT_EQ(cols[17], "dorsal.selected");
  EXPECT_EQ(count_lines(text), 1 + 100);
  std::string line, last;
  std::getline(in, line);
  EXPECT_EQ(animat::split_csv_line(line)[0], "0.01");  // end of step 10
  while (std::getline(in, line)) last = line;
  auto f = animat::split_csv_line(last);
  EXPECT_EQ(f[0], "1");
  EXPECT_EQ(f[17], "0");  // channel 0 executed under 0.7
}

TEST_F(CliBg, TimeRoundTripsAsADouble) {
  auto r = bg("t,d0\n0,0\n", "--duration 0.01 --dt 0.0003");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(read_file(out));
  std::string line;
  std::getline(in, line);
  long i = 0;
  while (std::getline(in, line)) {
    ++i;
    auto t = animat::split_csv_line(line)[0];
    double v = 0;
    std::from_chars(t.data(), t.data() + t.size(), v);
    EXPECT_EQ(v, i * 0.0003);
  }
  EXPECT_EQ(i, 33);
}

TEST_F(CliBg, CoupledHasBothLoopsAndTheHeading) {
  std::string hdr = "t,d0,d1", row = "0,0,0", row2 = "1,0.8,0";
  for (int k = 0; k < 36; ++k) {
    hdr += ",v" + std::to_string(k);
    row += (k == 9 || k == 10) ? ",0.5" : ",0";
    row2 += (k == 9 || k == 10) ? ",0.5" : ",0";
  }
  auto r = bg(hdr + "\n" + row + "\n" + row2 + "\n", "--duration 2 --every 100 --persistence", "coupled");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(read_file(out));
  std::string header, line, at1, at2;
  std::getline(in, header);
  auto cols = animat::split_csv_line(header);
  ASSERT_EQ(cols.size(), 1u + 8 * 2 + 8 * 36 + 2);
  EXPECT_EQ(cols[17], "ventral.d1.0");
  EXPECT_EQ(cols[cols.size() - 2], "dorsal.selected");
  EXPECT_EQ(cols.back(), "ventral.heading_deg");
  while (std::getline(in, line)) {
    auto f = animat::split_csv_line(line);
    if (f[0] == "1") at1 = line;
    if (f[0] == "2") at2 = line;
  }
  auto f1 = animat::split_csv_line(at1), f2 = animat::split_csv_line(at2);
  EXPECT_EQ(f1.back().substr(0, 2), "95");  // heading between channels 9 and 10
  EXPECT_EQ(f2[f2.size() - 2], "0");        // dorsal act selected ...
  EXPECT_EQ(f2.back(), "");                 // ... and the ventral output is shunted
}

TEST_F(CliBg, MissingFile) {
  auto r = run_animat("bg --loop dorsal --saliences '" + (dir / "nope.csv").string() + "' --duration 1 --out '" + out.string() + "'", dir);
  expect_clean_error(r, "nope.csv");
}

TEST_F(CliBg, BadHeader) {
  expect_clean_error(bg("time,d0\n0,0\n", "--duration 1"), "s.csv:1:1");
  expect_clean_error(bg("t,d0,d2\n0,0,0\n", "--duration 1"), "s.csv:1:3");
  expect_clean_error(bg("t,d0,x\n0,0,0\n", "--duration 1"), "s.csv:1:3");
  expect_clean_error(bg("t,v0,d0\n0,0,0\n", "--duration 1"), "s.csv:1:3");
  expect_clean_error(bg("t,v0\n0,0\n", "--duration 1"), "needs dorsal columns");
  expect_clean_error(bg("t,d0\n0,0\n", "--duration 1", "ventral"), "needs ventral columns");
  expect_clean_error(bg("", "--duration 1"), "empty file");
  expect_clean_error(bg("t,d0\n", "--duration 1"), "no data rows");
}

TEST_F(CliBg, NonNumericAndNonFiniteValues) {
  expect_clean_error(bg("t,d0,d1\n0,0,0\n1,abc,0\n", "--duration 1"), "s.csv:3:2");
  expect_clean_error(bg("t,d0,d1\n0,0,nan\n", "--duration 1"), "s.csv:2:3");
  expect_clean_error(bg("t,d0,d1\n0,0,inf\n", "--duration 1"), "s.csv:2:3");
  expect_clean_error(bg("t,d0,d1\n0,0,\n", "--duration 1"), "s.csv:2:3");
  expect_clean_error(bg("t,d0,d1\n0,0\n", "--duration 1"), "s.csv:2:3");
}

TEST_F(CliBg, UnsortedOrNegativeTime) {
  expect_clean_error(bg("t,d0\n0,0\n1,0\n0.5,0\n", "--duration 1"), "s.csv:4:1");
  expect_clean_error(bg("t,d0\n0,0\n0,0\n", "--duration 1"), "s.csv:3:1");
  expect_clean_error(bg("t,d0\n-1,0\n", "--duration 1"), "s.csv:2:1");
  expect_clean_error(bg("t,d0\n0.5,0\n", "--duration 1"), "s.csv:2:1");
}

TEST_F(CliBg, BadOptions) {
  expect_clean_error(bg("t,d0\n0,0\n", "--duration 1", "sideways"), "--loop");
  expect_clean_error(bg("t,d0\n0,0\n", "--duration 1 --dt 0"), "--dt");
  expect_clean_error(bg("t,d0\n0,0\n", "--duration 1 --dt -0.001"), "--dt");
  expect_clean_error(bg("t,d0\n0,0\n", "--duration 1 --dt 0.03"), "--dt");  // > tau = 0.025
  expect_clean_error(bg("t,d0\n0,0\n", "--duration 0"), "--duration");
  expect_clean_error(bg("t,d0\n0,0\n", "--duration 1 --every 0"), "--every");
  expect_clean_error(bg("t,d0\n0,0\n", "--duration 1 --preset nope"), "unknown preset");
  expect_clean_error(bg("t,d0\n0,0\n", "--duration abc"), "--duration");
}

TEST_F(CliBg, UnwritableOutput) {
  write_file(dir / "s.csv", "t,d0\n0,0\n");
  auto r = run_animat("bg --loop dorsal --saliences '" + (dir / "s.csv").string() + "' --duration 1 --out '" + (dir / "no/such/dir/x.csv").string() + "'", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1);
  EXPECT_NE(r.err.find("x.csv"), std::string::npos) << r.err;
}

TEST_F(CliBg, ShippedExamplesRun) {
  for (const char* name : {"gpr_switching.csv", "coupled_shunt.csv"}) {
    const bool classic = std::string(name).starts_with("gpr");
    const std::string loop = classic ? "dorsal" : "coupled";
    auto r = run_animat(std::string("bg --loop ") + loop + " --saliences '" + ANIMAT_SOURCE_DIR + "/assets/bg/" + name +
                            "' --duration 5 --every 50 " + (classic ? "" : "--persistence ") + "--out '" + out.string() + "'",
                        dir);
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
  }
}
