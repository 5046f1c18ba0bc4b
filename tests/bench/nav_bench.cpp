// Benchmark of one navigation update (issue 4) with maps of 100 and 1,000 nodes.
// The map is a 0.5 m grid of nodes in a square arena of the synthetic test world
// (tests/nav_synth.hpp), each node storing the noiseless perception of its place, linked to its
// 8 grid neighbours; the animat then drives a circle through the map with the paper's noise.
// Two cases: "steady" (known map, no resource in reach: the planning cache stays valid, the
// usual case) and "learning" (a resource usable at every read: associations change, so the
// three goal fields are recomputed at every update: the worst case). A third, "frontiers", runs
// the simulation's NavParams on a map of the arena's lower half whose nodes start as frontiers:
// those of its top row stay frontiers (their sonars see the unmapped upper half), and the
// update re-tests frontier_refresh_per_update of them in turn, and looks for local novelty.
// "Turning" is that case with the animat turning on the spot (the estimate stands still, the
// sonars turn with the body): what Expl keeps while the estimate is still.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "nav/navigation.hpp"
#include "sim/params.hpp"
#include "../nav_synth.hpp"

using namespace animat;
using namespace animat::nav;

namespace {

struct Setup {
  TopoMap map;
  std::vector<Perception> reads;
};

// rows < side: only the lower `rows` rows of nodes, every one marked a frontier. turning: the
// reads turn on the spot at the circle's first point.
Setup make(int side, int rows, bool turning) {
  const double spacing = 0.5, size = spacing * (side + 1);
  synth::World w;
  w.rng.seed(3);
  w.walls.push_back({0, 0, size, 0, 60});
  w.walls.push_back({size, 0, size, size, 100});
  w.walls.push_back({size, size, 0, size, 160});
  w.walls.push_back({0, size, 0, 0, 210});
  for (int k = 1; k < 4; ++k) w.walls.push_back({k * size / 4, size / 2 - 0.3, k * size / 4 + 0.4, size / 2 + 0.3, 40.0 + 50 * k});
  Setup s;
  w.noise = false;
  const double x0 = spacing, y0 = spacing;  // map frame origin = first node
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < side; ++i) {
      w.x = spacing * (i + 1), w.y = spacing * (j + 1), w.heading = 0.0;
      const Perception p = w.sense(0.0);
      Node n;
      n.gray = p.camera_gray, n.sonar_m = p.sonar_m, n.sonar_heading_rad = p.compass_heading_rad;
      n.x_m = w.x - x0, n.y_m = w.y - y0;
      if (i >= side - 2 && j >= side - 2) n.assoc[static_cast<std::size_t>(ResourceType::E)] = 1.0;
      if (i < 2 && j >= side - 2) n.assoc[static_cast<std::size_t>(ResourceType::Ep)] = 1.0;
      n.frontier = rows < side;
      s.map.add_node(n);
    }
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < side; ++i)
      for (auto [di, dj] : {std::pair{1, 0}, {0, 1}, {1, 1}, {1, -1}}) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= side || b >= rows) continue;
        s.map.add_link(j * side + i, b * side + a, di * spacing, dj * spacing);
      }
  s.map.rebuild_grid();
  // A circle of radius size/6 around (size/2, size/4), 0.04 m per read (0.4 m/s at 10 Hz); or
  // as many reads turning on the spot at its first point, 0.5 deg per read.
  w.noise = true;
  const double cx = size / 2, cy = size / 4, r = size / 6;
  const int n = static_cast<int>(2 * synth::kPi * r / 0.04);
  w.x = cx + r, w.y = cy, w.heading = synth::kPi / 2;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * synth::kPi * (k + 1) / n;
    if (turning) {
      w.heading = synth::kPi / 2 + (k + 1) * synth::kPi / 360;
      s.reads.push_back(w.sense(0.0));
      continue;
    }
    w.x = cx + r * std::cos(a), w.y = cy + r * std::sin(a), w.heading = a + synth::kPi / 2;
    s.reads.push_back(w.sense(2 * synth::kPi * r / n));
  }
  return s;
}

void run(benchmark::State& state, bool learning, bool frontiers = false, bool turning = false) {
  const int side = static_cast<int>(state.range(0));
  const Setup s = make(side, frontiers ? side / 2 : side, turning);
  Navigation nav(frontiers ? sim::simulation_nav_params() : NavParams{}, 1);
  nav.set_map(s.map);
  const double size = 0.5 * (side + 1);
  nav.reset_pose(size / 2 + size / 6 - 0.5, size / 4 - 0.5, 0.3);
  std::size_t k = 0;
  double t = 0.0;
  for (auto _ : state) {
    Perception p = s.reads[k];
    p.t_s = t;
    if (learning) p.usable[static_cast<std::size_t>(ResourceType::DA)] = true;
    benchmark::DoNotOptimize(nav.update(p).p[0].data());
    k = (k + 1) % s.reads.size();
    t += 0.1;
  }
  state.counters["nodes"] = nav.map().size();
  state.counters["links"] = static_cast<double>(nav.map().links().size());
  const auto& nodes = nav.map().nodes();
  state.counters["frontiers"] = static_cast<double>(std::count_if(nodes.begin(), nodes.end(), [](const Node& n) { return n.frontier; }));
}

void BM_NavUpdateSteady(benchmark::State& state) { run(state, false); }
void BM_NavUpdateLearning(benchmark::State& state) { run(state, true); }
void BM_NavUpdateFrontiers(benchmark::State& state) { run(state, false, true); }
void BM_NavUpdateTurning(benchmark::State& state) { run(state, false, true, true); }

}  // namespace

// side 10 -> 100 nodes, side 32 -> 1,024 nodes (a 16.5 m square).
BENCHMARK(BM_NavUpdateSteady)->Arg(10)->Arg(32)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NavUpdateLearning)->Arg(10)->Arg(32)->Unit(benchmark::kMicrosecond);
// side 10: 50 nodes (5 rows), side 32: 512 (16 rows).
BENCHMARK(BM_NavUpdateFrontiers)->Arg(10)->Arg(32)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NavUpdateTurning)->Arg(10)->Unit(benchmark::kMicrosecond);
