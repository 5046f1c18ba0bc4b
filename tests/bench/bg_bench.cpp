// Benchmarks of the BG step (kept apart from the tests: no test asserts a time).
// Target (issue 2): one coupled step, 2 dorsal + 36 ventral channels, reference integrator,
// at most 500 ns on the project machine; longer-term goal 100 ns.
#include <benchmark/benchmark.h>

#include "bg/gpr.hpp"

using namespace animat::bg;

static void BM_CoupledStep(benchmark::State& state) {
  GprParams p;
  CoupledModel m{LoopModel(p, LateralShape::Uniform, 2, 0.001), LoopModel(p, LateralShape::Circular, 36, 0.001)};
  CoupledState s(m);
  Eigen::ArrayXd sd(2), sv = Eigen::ArrayXd::Zero(36);
  sd << 0.3, 0.1;
  for (int k = 0; k < 36; ++k) sv[k] = 0.5 * std::exp(-0.5 * (k - 9) * (k - 9) / 4.0);
  for (auto _ : state) {
    step(m, s, sd, sv);
    benchmark::DoNotOptimize(s.ventral.y[EP].data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CoupledStep);

// The simulation's BG steps: the same, with the persistence sums inside the step, a tick's 50
// steps per call (Simulation::tick); the time is per step (items: steps).
static void BM_CoupledStepPersistence(benchmark::State& state) {
  GprParams p;
  CoupledModel m{LoopModel(p, LateralShape::Uniform, 2, 0.001), LoopModel(p, LateralShape::Circular, 36, 0.001)};
  CoupledState s(m);
  Eigen::ArrayXd ed(2), ev = Eigen::ArrayXd::Zero(36), sd, sv;
  ed << 0.3, 0.1;
  for (int k = 0; k < 36; ++k) ev[k] = 0.5 * std::exp(-0.5 * (k - 9) * (k - 9) / 4.0);
  for (auto _ : state) {
    step_with_persistence(m, s, ed, ev, 0.4, 0.2, sd, sv, 50);
    benchmark::DoNotOptimize(s.ventral.y[EP].data());
  }
  state.SetItemsProcessed(state.iterations() * 50);
}
BENCHMARK(BM_CoupledStepPersistence);

static void BM_VentralLateralSum(benchmark::State& state) {
  GprParams p;
  LoopModel m(p, LateralShape::Circular, 36, 0.001);
  Eigen::ArrayXd y = Eigen::ArrayXd::LinSpaced(36, 0.0, 1.0), out(36);
  for (auto _ : state) {
    lateral_sum(m, y, out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_VentralLateralSum);

static void BM_LoopStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  GprParams p;
  LoopModel m(p, n == 2 ? LateralShape::Uniform : LateralShape::Circular, n, 0.001);
  LoopState s(m);
  Eigen::ArrayXd S = Eigen::ArrayXd::LinSpaced(n, 0.0, 0.5);
  for (auto _ : state) {
    step(m, s, S, 0.0);
    benchmark::DoNotOptimize(s.y[EP].data());
  }
}
BENCHMARK(BM_LoopStep)->Arg(2)->Arg(36);
