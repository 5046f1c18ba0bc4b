// Tests of src/core: strict number parsing, round-trip formatting, durations, atomic files.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <random>
#include <vector>

#include "core/angles.hpp"
#include "core/csv.hpp"
#include "core/event_kind.hpp"
#include "core/exp.hpp"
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

TEST(Angles, TheTwoWrapsKeepTheirIntervals) {
  // (-pi, pi]: +pi stays, -pi becomes +pi; [-pi, pi): the other way round.
  EXPECT_EQ(wrap_pi(kPi), kPi);
  EXPECT_EQ(wrap_pi(-kPi), kPi);
  EXPECT_EQ(wrap_neg_pi(-kPi), -kPi);
  EXPECT_EQ(wrap_neg_pi(kPi), -kPi);
  for (double a : {0.3, -2.0, 7.0, -13.5, 100.0}) {
    const double w = wrap_pi(a), v = wrap_neg_pi(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_GE(v, -kPi);
    EXPECT_LT(v, kPi);
    EXPECT_NEAR(std::remainder(w - a, kTwoPi), 0.0, 1e-12);
    EXPECT_NEAR(w, v, 1e-12);  // the same angle; the last bits may differ (core/angles.hpp)
  }
  EXPECT_DOUBLE_EQ(rad_to_deg(deg_to_rad(75.0)), 75.0);
}

namespace {
std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }
// Angles for the wraps' fast paths: zeros, the edges +-e and their neighbours on both sides,
// far ones, and 200,000 uniform in +-5 turns.
std::vector<double> angles_around(std::initializer_list<double> edges) {
  std::vector<double> as = {0.0, -0.0, 1e300, -7e5};
  for (double edge : edges)
    for (double a : {edge, -edge}) as.insert(as.end(), {a, std::nextafter(a, 0.0), std::nextafter(a, 2.0 * a)});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-5.0 * kTwoPi, 5.0 * kTwoPi);
  for (int i = 0; i < 200000; ++i) as.push_back(u(rng));
  return as;
}
}  // namespace

TEST(Angles, FmodTwoPiIsStdFmodBitForBit) {
  // Its fast paths (|a| < 4 pi) and the library call must agree in every bit, sign of 0 included.
  for (double a : angles_around({kTwoPi, 2.0 * kTwoPi, kPi})) ASSERT_EQ(bits(fmod_two_pi(a)), bits(std::fmod(a, kTwoPi))) << a;
  EXPECT_TRUE(std::isnan(fmod_two_pi(INFINITY)));
}

TEST(Angles, WrapPiIsStdRemainderBitForBit) {
  // Its fast paths (|a| < 3 pi) and the library call must agree in every bit, sign of 0 included.
  auto reference = [](double a) {
    a = std::remainder(a, kTwoPi);
    return a <= -kPi ? a + kTwoPi : a;
  };
  for (double a : angles_around({kPi, kTwoPi, 3.0 * kPi, 2.0 * kTwoPi})) ASSERT_EQ(bits(wrap_pi(a)), bits(reference(a))) << a;
  EXPECT_TRUE(std::isnan(wrap_pi(INFINITY)));
  EXPECT_TRUE(std::isnan(wrap_pi(NAN)));
}

TEST(EventKind, EveryKindHasOneNameAndBack) {
  for (const auto& [kind, name] : kEventNames) {
    EXPECT_EQ(event_name(kind), name);
    EXPECT_EQ(event_kind(name), kind);
  }
  EXPECT_EQ(event_kind("reload"), std::nullopt);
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

// exp_kernel (core/exp.hpp) is std::exp without glibc's errno wrapper: every bit the same, over
// random arguments in the navigation's range and beyond, and at the edges (zeros, infinities,
// NaN, overflow, underflow to subnormals and to 0).
TEST(Exp, WithoutTheWrapperIsStdExpBitForBit) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> near(-50.0, 1.0), wide(-800.0, 800.0);
  std::vector<double> xs{0.0, -0.0, 1.0, -1.0, 709.78, 709.79, -708.39, -745.13, -745.14, -1e300, 1e300,
                         std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::denorm_min(),
                         -std::numeric_limits<double>::denorm_min(), 1e-300, -1e-300};
  for (int i = 0; i < 1000000; ++i) xs.push_back(i % 2 ? near(rng) : wide(rng));
  for (double x : xs)
    ASSERT_EQ(std::bit_cast<uint64_t>(exp_kernel(x)), std::bit_cast<uint64_t>(std::exp(x))) << x;
}
