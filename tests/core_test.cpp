// Tests of src/core: strict number parsing, round-trip formatting, durations, atomic files.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"
#include "test_util.hpp"

using namespace animat;

TEST(Csv, ParseFiniteIsStrict) {
  EXPECT_EQ(parse_finite("0.25"), 0.25);
  EXPECT_EQ(parse_finite(" -1e-3 "), -1e-3);
  EXPECT_EQ(parse_finite("+2"), 2.0);
  EXPECT_FALSE(parse_finite(""));
  EXPECT_FALSE(parse_finite("1.0x"));
  EXPECT_FALSE(parse_finite("nan"));
  EXPECT_FALSE(parse_finite("inf"));
  EXPECT_FALSE(parse_finite("1e999"));
}

TEST(Csv, AppendDoubleRoundTrips) {
  for (double v : {0.1, 1.0 / 3.0, 1e-300, 123456.789, -0.0, 0.001 * 37}) {
    std::string s;
    append_double(s, v);
    EXPECT_EQ(*parse_finite(s), v) << s;
  }
}

TEST(Units, Durations) {
  EXPECT_DOUBLE_EQ(parse_duration_s("4h", "--duration"), 14400);
  EXPECT_DOUBLE_EQ(parse_duration_s("30min", "--duration"), 1800);
  EXPECT_DOUBLE_EQ(parse_duration_s("90s", "--duration"), 90);
  EXPECT_DOUBLE_EQ(parse_duration_s("250ms", "--duration"), 0.25);
  EXPECT_DOUBLE_EQ(parse_duration_s("12.5", "--duration"), 12.5);
  EXPECT_THROW(parse_duration_s("4 hours", "--duration"), InputError);
  EXPECT_THROW(parse_duration_s("-1s", "--duration"), InputError);
  EXPECT_THROW(parse_duration_s("h", "--duration"), InputError);
  try {
    parse_duration_s("x", "--sample");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--sample"), std::string::npos);
  }
}

TEST(AtomicFile, OnlyCompleteFilesAppear) {
  const auto dir = test::scratch_dir("atomic");
  const std::string path = (dir / "a.txt").string();
  {
    AtomicFile f(path);
    f.write("half");
    EXPECT_FALSE(std::filesystem::exists(path));
  }  // destroyed without commit
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  {
    AtomicFile f(path);
    f.write("whole");
    f.commit();
  }
  EXPECT_EQ(test::read_file(path), "whole");
  EXPECT_THROW(AtomicFile((dir / "no/such/dir/x").string()), InputError);
}
