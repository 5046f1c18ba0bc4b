// Benchmarks of the world and the senses (kept apart from the tests: no test asserts a time).
// What the simulation pays per world tick: one World::step (Box2D) plus one full sensor read
// (camera + Prox + sonars + odometry + compass), with the reflex, in each shipped scene, under
// random commanded headings as in the reflex test. Also the camera alone, raster versus brute
// force; reads in place (turning), and wrap_pi. Target: a few microseconds per tick (4 simulated
// hours at 20 Hz is 288,000 ticks).
#include <benchmark/benchmark.h>

#include <string>

#include "animat/reflex.hpp"
#include "animat/senses.hpp"
#include "core/random_stream.hpp"
#include "world/scene.hpp"
#include "world/world.hpp"

using namespace animat;
using namespace animat::world;

namespace {
const char* kScenes[] = {"exp1",         "exp2_new",       "exp2_exhausted", "exp3_danger",
                         "exp3_nodanger", "exp3_tmaze_1", "exp3_tmaze_1.5", "exp3_tmaze_2"};
Scene scene(int i) { return load_scene(std::string(ANIMAT_SOURCE_DIR) + "/scenes/" + kScenes[i] + ".json"); }
}  // namespace

static void BM_StepAndSense(benchmark::State& state) {
  const Scene s = scene(static_cast<int>(state.range(0)));
  World w(s);
  Senses senses(s);
  RandomStream rng(1, "bench");
  Perception p;
  ReflexState rs;
  double heading = 0;
  long i = 0;
  for (auto _ : state) {
    if (i++ % 100 == 0) heading = rng.uniform(-kPi, kPi);
    const auto r = avoidance_reflex(ReflexParams{}, p.sonar_m, p.compass_heading_rad, {true, heading}, rs);
    rs = r.next;
    w.step(0.05, r.command ? *r.command : MotorCommand{true, heading});
    senses.read(w, p);
    benchmark::DoNotOptimize(p.camera_gray.data());
  }
  state.SetLabel(kScenes[state.range(0)]);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StepAndSense)->DenseRange(0, 7);

static void BM_WorldStepOnly(benchmark::State& state) {
  const Scene s = scene(static_cast<int>(state.range(0)));
  World w(s);
  RandomStream rng(1, "bench");
  double heading = 0;
  long i = 0;
  for (auto _ : state) {
    if (i++ % 100 == 0) heading = rng.uniform(-kPi, kPi);
    w.step(0.05, {true, heading});
    benchmark::DoNotOptimize(w.pose());
  }
  state.SetLabel(kScenes[state.range(0)]);
}
BENCHMARK(BM_WorldStepOnly)->Arg(0)->Arg(3);

static void BM_Camera(benchmark::State& state) {
  const Scene s = scene(0);
  World w(s);
  Camera cam(s.sensors.camera_rays_per_sector);
  CameraImage im;
  const bool brute = state.range(0) != 0;
  for (auto _ : state) {
    if (brute)
      camera_brute_force(w.visual_segments(), {1.5, 4.5}, s.sensors.camera_rays_per_sector, im);
    else
      cam.capture(w.visual_segments(), {1.5, 4.5}, im);
    benchmark::DoNotOptimize(im.gray.data());
  }
  state.SetLabel(brute ? "brute force" : "raster");
}
BENCHMARK(BM_Camera)->Arg(0)->Arg(1);

// Reads at one place, turning (the animat stands still in ~40 % of exp1's ticks): Senses::read
// casts the camera, sorts the sonars' walls and computes Prox again only when the place, a
// segment or a gray changed, so this is the sonars, the noise and the checks.
static void BM_SenseTurningInPlace(benchmark::State& state) {
  const Scene s = scene(0);
  World w(s);
  Senses senses(s);
  Perception p;
  double heading = 0;
  for (auto _ : state) {
    heading = wrap_pi(heading + 0.1);
    w.set_pose({1.5, 4.5, heading});
    senses.read(w, p);
    benchmark::DoNotOptimize(p.camera_gray.data());
  }
}
BENCHMARK(BM_SenseTurningInPlace);

// wrap_pi on the senses' and the control's angles (within 3 pi: no library call).
static void BM_WrapPi(benchmark::State& state) {
  double a = -2.9 * kPi, sum = 0;
  for (auto _ : state) {
    sum += wrap_pi(a);
    a = a > 2.9 * kPi ? -2.9 * kPi : a + 0.37;
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_WrapPi);
