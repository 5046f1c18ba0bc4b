// `animat_profile SCENE SECONDS [SEED]`: one condition-A run of SCENE for SECONDS of simulated
// time (or to death), nothing recorded, for profilers (callgrind: README, "Speed"). It links the
// simulation library alone. (`animat run` no longer loads the render stack, whose libhwy
// executes rdtscp, which valgrind 3.19 cannot run; but it writes a trace, which this does not.)
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "sim/runner.hpp"
#include "sim/simulation.hpp"
#include "world/scene.hpp"

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: animat_profile SCENE SECONDS [SEED]\n");
    return 2;
  }
  try {
    const animat::world::Scene scene = animat::world::load_scene(argv[1]);
    animat::sim::SimParams params;
    params.run.seed = argc == 4 ? std::stoull(argv[3]) : scene.seed;
    animat::sim::Simulation sim(scene, params);
    animat::sim::StopRule rule;
    rule.max_duration_s = std::stod(argv[2]);
    const animat::sim::RunSummary s = animat::sim::run_to_end(sim, rule, nullptr, nullptr);
    std::printf("%s seed %llu: %s at t = %.1f s, %ld ticks, %d nodes, %.3f s wall\n", s.scene.c_str(),
                static_cast<unsigned long long>(s.seed), animat::sim::end_cause_name(s.cause), s.survival_s, s.ticks,
                s.map_nodes, s.wall_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "animat_profile: %s\n", e.what());
    return 2;
  }
  return 0;
}
