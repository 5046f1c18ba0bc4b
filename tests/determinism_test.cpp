// Determinism as Box2D pins it (test_determinism.c): exp1, condition A, seed 4, run for
// kTicks ticks; a portable FNV-1a hash over the bytes of the state is compared with one pinned
// constant, for a run alone (1 job) and for two runs at once on two threads (2 jobs).
//
// The hash covers what the model's behaviour is: the pose, the distance, E and E_P, the
// motivations, the saliences and every nucleus's a and y of both loops, the readouts and the
// motor command, the perception, and the map (node and link counts, estimate, D, every node's
// position and associations). Doubles and integers are serialised little-endian byte by byte,
// so the number does not depend on the host's byte order or on std::hash.
//
// When a change of the model changes behaviour on purpose, re-pin kPinned with the value this
// test prints, in the same commit, and say why there. A speed-up must leave it unchanged.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <string>
#include <thread>

#include "sim/simulation.hpp"
#include "world/scene.hpp"

using namespace animat;
using namespace animat::sim;

namespace {

constexpr long kTicks = 2000;  // 100 simulated seconds: the map grows, the loops select
constexpr std::uint64_t kPinned = 0xb2ae313c038e36caull;  // session 15: the sonars' axis error in the scenes

class Fnv1a {
 public:
  void byte(unsigned char b) { h_ = (h_ ^ b) * 1099511628211ull; }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) byte(static_cast<unsigned char>(v >> (8 * i)));
  }
  void i64(long long v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  template <class C>
  void all(const C& c) {
    for (double v : c) f64(v);
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 1469598103934665603ull;
};

std::uint64_t state_hash(const Simulation& sim) {
  const SimState& s = sim.state();
  Fnv1a h;
  h.i64(s.tick), h.f64(s.t_s), h.f64(s.pose.x_m), h.f64(s.pose.y_m), h.f64(s.pose.heading_rad);
  h.f64(s.distance_m), h.i64(s.dead);
  h.f64(s.internal.energy), h.f64(s.internal.potential_energy), h.f64(s.internal.fear),
      h.f64(s.internal.disorientation);
  h.f64(s.motivations.e), h.f64(s.motivations.ep), h.f64(s.motivations.da), h.f64(s.motivations.bka);
  h.all(s.plan), h.all(s.dorsal_salience), h.all(s.ventral_salience);
  for (const bg::LoopState* l : {&s.bg.dorsal, &s.bg.ventral})
    for (int n = 0; n < bg::kNucleusCount; ++n) h.all(l->a[n]), h.all(l->y[n]);
  h.i64(s.dorsal_act), h.f64(s.bg_heading_rad.value_or(-100.0)), h.f64(s.ventral_threshold), h.i64(s.reflex);
  h.i64(s.motor.translate), h.i64(s.motor.rotate), h.f64(s.motor.heading_rad);
  const Perception& p = s.perception;
  h.all(p.camera_gray), h.all(p.sonar_m), h.all(p.mprox), h.f64(p.odometry_distance_m), h.f64(p.compass_heading_rad);
  for (const auto& v : p.prox) h.all(v);
  const nav::NavOutput& o = s.nav;
  h.i64(o.node_count), h.i64(o.link_count), h.i64(o.node), h.i64(o.closures);
  h.f64(o.x_m), h.f64(o.y_m), h.f64(o.d);
  h.all(o.expl), h.all(o.bka);
  for (const auto& v : o.p) h.all(v);
  for (const nav::Node& n : sim.navigation().map().nodes()) h.f64(n.x_m), h.f64(n.y_m), h.all(n.assoc);
  return h.value();
}

std::uint64_t run_exp1() {
  const world::Scene scene = world::load_scene(std::string(ANIMAT_SOURCE_DIR) + "/scenes/exp1.json");
  SimParams params;
  params.run.condition = Condition::A;
  params.run.seed = 4;
  Simulation sim(scene, params);
  for (long i = 0; i < kTicks && !sim.state().dead; ++i) sim.tick();
  EXPECT_EQ(sim.state().tick, kTicks) << "the animat died before the pinned tick";
  return state_hash(sim);
}

std::string hex(std::uint64_t v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%016llxull", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

TEST(Determinism, Exp1StateHashIsPinnedAtOneJob) {
  const std::uint64_t h = run_exp1();
  EXPECT_EQ(hex(h), hex(kPinned)) << "behaviour changed: if on purpose, re-pin kPinned to " << hex(h);
}

TEST(Determinism, Exp1StateHashIsPinnedAtTwoJobs) {
  // Two runs at once share the process (any hidden global state, a shared cache or random
  // stream, would show as a difference).
  std::uint64_t a = 0, b = 0;
  std::thread ta([&] { a = run_exp1(); });
  std::thread tb([&] { b = run_exp1(); });
  ta.join();
  tb.join();
  EXPECT_EQ(hex(a), hex(kPinned));
  EXPECT_EQ(hex(b), hex(kPinned));
}
