// Tests of src/control: motivations and the appendix's salience equations on hand values.
#include <gtest/gtest.h>

#include <cmath>

#include "control/motivations.hpp"
#include "control/saliences.hpp"
#include "core/errors.hpp"

using namespace animat;
using namespace animat::control;

TEST(Motivations, PaperFormulas) {
  InternalState s{.energy = 0.5, .potential_energy = 0.5, .fear = 0.2, .disorientation = 0.3};
  Motivations m = motivations(s);
  EXPECT_NEAR(m.e, 0.5 * std::sqrt(1 - 0.25), 1e-12);
  EXPECT_NEAR(m.ep, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(m.da, 0.2);
  EXPECT_DOUBLE_EQ(m.bka, 0.3);
  // No E_P: nothing to convert, E's resource is not wanted.
  EXPECT_DOUBLE_EQ(motivations({.energy = 0.2, .potential_energy = 0.0}).e, 0.0);
  EXPECT_DOUBLE_EQ(motivations({.energy = 1.0, .potential_energy = 1.0}).e, 0.0);
  EXPECT_DOUBLE_EQ(motivations({.energy = 0.0, .potential_energy = 1.0}).e, 1.0);
}

namespace {
struct Fixture {
  Perception p;
  Vec36 plan{}, expl{}, bka{};
  SalienceInputs in;
  Fixture() {
    constexpr int E = 0, EP = 1, DA = 2;
    p.prox[E][3] = 0.25;
    p.prox[EP][7] = 0.64;
    p.prox[DA][7] = 0.5;
    p.mprox = {0.25, 0.64, 0.5};
    p.usable = {false, true, false};
    plan[3] = 0.81;
    expl[20] = 0.5;
    bka[7] = 1.0;
    in.perception = &p;
    in.plan = &plan;
    in.expl = &expl;
    in.bka = &bka;
    in.m = Motivations{.e = 0.4, .ep = 0.5, .da = 0.2, .bka = 0.3};
  }
};
}  // namespace

TEST(Saliences, Exp12HandValues) {
  Fixture f;
  Eigen::ArrayXd d, v;
  external_saliences(salience_preset("exp1_2"), f.in, d, v);
  EXPECT_NEAR(d[kReloadE], 1.2 * 0 * 0.4 + 0.6 * 0.25 * 0.4, 1e-12);
  EXPECT_NEAR(d[kReloadEp], 1.0 * 1 * 0.5 + 0.2 * 0.64 * 0.5, 1e-12);
  const double expl_gain = 0.25 + 0.05 * (1 - 0.64) * 0.5 + 0.05 * (1 - 0.25) * 0.4;
  EXPECT_NEAR(v[3], 0.65 * 0.9 + 0.55 * 0.5 * 0.4, 1e-12);
  EXPECT_NEAR(v[7], 0.55 * 0.8 * 0.5 + 0.4 * 1.0 * 0.3, 1e-12);
  EXPECT_NEAR(v[20], 0.5 * expl_gain, 1e-12);
  EXPECT_NEAR(v[0], 0.0, 1e-12);
}

TEST(Saliences, Exp31DangerTerm) {
  Fixture f;
  Eigen::ArrayXd d, v;
  external_saliences(salience_preset("exp3_1"), f.in, d, v);
  // Direction 7: taxon 0.35 sqrt(0.64) m(EP) + danger 0.19 (1 - 0.5) m(DA) + BKA.
  EXPECT_NEAR(v[7], 0.35 * 0.8 * 0.5 + 0.19 * 0.5 * 0.2 + 0.4 * 0.3, 1e-12);
  // Any direction without DA gets the full 0.19 m(DA): danger pushes away from DA.
  EXPECT_NEAR(v[0], 0.19 * 0.2, 1e-12);
  EXPECT_NEAR(v[3], 0.45 * 0.9 + 0.35 * 0.5 * 0.4 + 0.19 * 0.2, 1e-12);
}

TEST(Saliences, Exp32LowerDorsalAndGatedPlan) {
  Fixture f;
  Eigen::ArrayXd d, v;
  external_saliences(salience_preset("exp3_2"), f.in, d, v);
  EXPECT_NEAR(d[kReloadEp], 0.9 * 0.5 + 0.1 * 0.64 * 0.5, 1e-12);
  EXPECT_NEAR(v[3], 0.55 * 0.9 * (1 - 0.25) * (1 - 0.64) + 0.55 * 0.5 * 0.4, 1e-12);
}

TEST(Saliences, PersistenceAddsLoopCortexOutputs) {
  const SalienceWeights w = salience_preset("exp1_2");
  Eigen::ArrayXd de = Eigen::ArrayXd::Constant(2, 0.1), ve = Eigen::ArrayXd::Constant(36, 0.1);
  Eigen::ArrayXd dp = Eigen::ArrayXd::Constant(2, 0.5), vp = Eigen::ArrayXd::Constant(36, 1.0), d, v;
  add_persistence(w, de, ve, dp, vp, d, v);
  EXPECT_NEAR(d[0], 0.1 + 0.4 * 0.5, 1e-12);
  EXPECT_NEAR(v[5], 0.1 + 0.2 * 1.0, 1e-12);
}

TEST(Saliences, UnknownPresetIsAnInputError) {
  EXPECT_THROW(salience_preset("exp9"), InputError);
}

TEST(Saliences, VentralTermsSumToTheVentralSalience) {
  Fixture f;
  for (const char* preset : {"exp1_2", "exp3_1", "exp3_2"}) {
    const SalienceWeights w = salience_preset(preset);
    Eigen::ArrayXd d, v;
    external_saliences(w, f.in, d, v);
    const VentralTerms t = ventral_terms(w, f.in);
    for (int i = 0; i < kVentralChannels; ++i) {
      double sum = t.term[0][i];
      for (int k = 1; k < VentralTerms::kCount; ++k) sum += t.term[k][i];
      EXPECT_EQ(sum, v[i]) << preset << " channel " << i;  // bit for bit: the same sum
    }
  }
  // Each term where the fixture puts its input (exp1_2): plan at 3, taxon E at 3, taxon E_P and
  // BKA at 7, Expl at 20; danger weighs 0 in exp1_2.
  const VentralTerms t = ventral_terms(salience_preset("exp1_2"), f.in);
  EXPECT_NEAR(t.term[0][3], 0.65 * 0.9, 1e-12);
  EXPECT_NEAR(t.term[1][3], 0.55 * 0.5 * 0.4, 1e-12);
  EXPECT_NEAR(t.term[2][7], 0.55 * 0.8 * 0.5, 1e-12);
  EXPECT_NEAR(t.term[4][7], 0.4 * 0.3, 1e-12);
  EXPECT_GT(t.term[5][20], 0.1);
  EXPECT_EQ(t.term[3][0], 0.0);
  EXPECT_STREQ(VentralTerms::kNames[5], "expl");
}
