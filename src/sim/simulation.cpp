#include "sim/simulation.hpp"

#include <cmath>
#include <stdexcept>

#include "core/csv.hpp"

namespace animat::sim {

const char* end_cause_name(EndCause c) {
  switch (c) {
    case EndCause::None: return "none";
    case EndCause::Death: return "death";
    case EndCause::MaxDuration: return "max_duration";
    case EndCause::ReloadEp: return "reload_Ep";
    case EndCause::Interrupted: return "interrupted";
    case EndCause::NonFinite: return "non_finite";
    case EndCause::Quit: return "quit";
  }
  return "?";
}

std::uint64_t derive_seed(std::uint64_t seed, const char* stream) {
  // FNV-1a of the name, mixed with the seed by SplitMix64's finaliser.
  std::uint64_t h = 1469598103934665603ull;
  for (const char* c = stream; *c; ++c) h = (h ^ static_cast<unsigned char>(*c)) * 1099511628211ull;
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ull * (h | 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::string step_error(double tick_s, double bg_dt_s) {
  if (!(tick_s > 0) || tick_s > 1.0) return "expected a step in (0, 1] s";
  if (!(bg_dt_s > 0) || !std::isfinite(bg_dt_s)) return "expected a BG step bg_dt_s > 0";
  const long sub = std::lround(tick_s / bg_dt_s);
  if (sub < 1 || std::abs(static_cast<double>(sub) * bg_dt_s - tick_s) > 1e-9)
  {
    std::string e = "expected a whole number of BG steps of ";
    append_double(e, bg_dt_s);
    return e + " s";
  }
  return "";
}

namespace {

bg::CoupledModel make_bg_model(const bg::BgPreset& p, double dt) {
  return {bg::LoopModel(p.gpr, bg::LateralShape::Uniform, control::kDorsalChannels, dt),
          bg::LoopModel(p.gpr, bg::LateralShape::Circular, control::kVentralChannels, dt)};
}

control::SalienceWeights make_weights(const world::Scene& s, const world::StateOverrides& o) {
  control::SalienceWeights w = control::salience_preset(s.saliences.preset);
  if (s.saliences.w_plan) w.ventral.plan = *s.saliences.w_plan;
  if (s.saliences.w_taxon_ep) w.ventral.taxon_ep = *s.saliences.w_taxon_ep;
  if (o.w_plan) w.ventral.plan = *o.w_plan;
  if (o.w_taxon_ep) w.ventral.taxon_ep = *o.w_taxon_ep;
  return w;
}

// Whether every value is finite: x - x is 0 for a finite x and NaN for an infinity or a NaN, and
// a sum of zeros and NaNs is 0 only without a NaN, in any order (so Eigen's vectorised sum; its
// allFinite tested each of the 304 outputs one by one).
bool all_finite(const Eigen::ArrayXd& v) { return (v - v).sum() == 0.0; }

bool finite_state(const SimState& s) {
  if (!std::isfinite(s.pose.x_m) || !std::isfinite(s.pose.y_m) || !std::isfinite(s.internal.energy)) return false;
  for (int n = 0; n < bg::kNucleusCount; ++n)
    if (!all_finite(s.bg.dorsal.y[n]) || !all_finite(s.bg.ventral.y[n])) return false;
  return true;
}

bg::BgPreset with_readout(bg::BgPreset p, const std::optional<bg::ReadoutParams>& r) {
  if (r) p.readout = *r;
  return p;
}

// A map of format 3 names the scene it was built in; one from another layout (other walls or
// start, world::layout_fingerprint) is refused. Older maps carry no origin and are not checked.
void check_map_origin(const nav::MapOrigin& o, const world::Scene& scene, const std::string& path) {
  const std::string here = world::layout_fingerprint(scene);
  if (o.layout.empty() || o.layout == here) return;
  throw InputError(path + ": scene.layout", "this map was built in scene " + in_quotes(o.scene) + " (layout " + o.layout +
                                                "), not among the walls and start of scene " + in_quotes(scene.name) +
                                                " (layout " + here + "); use a map saved in this scene");
}

const char* act_name(int act) {
  return act == control::kReloadE ? "ReloadE" : act == control::kReloadEp ? "ReloadEp" : "none";
}

}  // namespace

Simulation::Simulation(const world::Scene& scene, const SimParams& params)
    : scene_(scene),
      params_(params),
      bg_preset_(with_readout(bg::preset(scene.bg_preset), params.model.readout)),
      weights_(make_weights(scene, params.run.overrides)),
      bg_model_(make_bg_model(bg_preset_, params.run.bg_dt_s)),
      state_(bg_model_) {
  if (const std::string e = step_error(params.run.tick_s, params.run.bg_dt_s); !e.empty())
    throw std::invalid_argument("Simulation: tick_s " + std::to_string(params.run.tick_s) + ": " + e);
  if (params.run.bg_dt_s > bg_preset_.gpr.tau_s) throw std::invalid_argument("Simulation: bg_dt_s must be <= the BG's tau");
  if (const auto e = world::override_error(params.run.overrides))
    throw std::invalid_argument(std::string("Simulation: overrides.") + e->field->key + ": " + e->message);
  bg_substeps_ = static_cast<int>(std::lround(params.run.tick_s / params.run.bg_dt_s));

  world_ = std::make_unique<world::World>(scene_, params.run.phase, params.run.absent);
  world_->set_turn_commit(params.model.turn_commit);
  senses_ = std::make_unique<Senses>(scene_, derive_seed(params.run.seed, "senses"));
  nav::NavParams np = params.model.nav;
  np.use_map = params.run.condition == Condition::A;
  nav_ = std::make_unique<nav::Navigation>(np, derive_seed(params.run.seed, "navigation"));
  if (!params.run.map_in.empty() && np.use_map) {
    nav_->load_map(params.run.map_in);
    check_map_origin(nav_->map().origin(), scene_, params.run.map_in);
  }

  const world::StateOverrides& o = params.run.overrides;
  state_.internal = {o.E.value_or(scene.initial.E), o.Ep.value_or(scene.initial.Ep), o.fear.value_or(scene.initial.fear), 0.0};
  state_.pose = world_->pose();
  state_.dorsal_external = Eigen::ArrayXd::Zero(control::kDorsalChannels);
  state_.ventral_external = Eigen::ArrayXd::Zero(control::kVentralChannels);
  state_.dorsal_salience = state_.dorsal_external;
  state_.ventral_salience = state_.ventral_external;
  state_.motor = {false, world_->pose().heading_rad, false};
  for (const auto& r : world_->resources()) state_.prev_resource_state.push_back(r.state);
}

Simulation::~Simulation() = default;

void Simulation::set_energy(double E, double Ep) {
  state_.internal.energy = E;
  state_.internal.potential_energy = Ep;
}

void Simulation::tick() {
  if (state_.dead) return;
  if (state_.bg_step == 0) begin_tick();
  run_bg_steps(bg_substeps_ - state_.bg_step);
  end_tick();
}

bool Simulation::step_bg() {
  if (state_.dead) return false;
  if (state_.bg_step == 0) begin_tick();
  run_bg_steps(1);
  if (state_.bg_step < bg_substeps_) return false;
  end_tick();
  return true;
}

void Simulation::set_hebbian_gain(double forget_rate_per_s) { nav_->set_hebb_forget_rate_per_s(forget_rate_per_s); }

int Simulation::add_resource(const world::ResourceSpec& spec) {
  const int i = world_->add_resource(spec);
  state_.prev_resource_state.push_back(world_->resources()[static_cast<std::size_t>(i)].state);
  return i;
}

// Stages 1-5 of a tick (the world moves, then senses, navigation, motivations, saliences).
void Simulation::begin_tick() {
  SimState& s = state_;
  s.events.clear();
  const double dt = params_.run.tick_s;

  // 1. World: the motor command of the previous tick.
  const world::Pose before = world_->pose();
  world_->step(dt, s.motor);
  s.tick += 1;
  s.t_s = static_cast<double>(s.tick) * dt;  // no accumulated rounding in the recorded time
  s.pose = world_->pose();
  s.distance_m += std::hypot(s.pose.x_m - before.x_m, s.pose.y_m - before.y_m);
  const auto& res = world_->resources();
  for (std::size_t i = 0; i < res.size(); ++i) {
    if (res[i].state == s.prev_resource_state[i]) continue;
    const EventKind what = res[i].state == world::ResourceState::Present   ? EventKind::ResourceAppeared
                           : res[i].state == world::ResourceState::Absent ? EventKind::ResourceRemoved
                                                                           : EventKind::ResourceExhausted;
    s.events.push_back({s.t_s, what, res[i].spec.label});
    s.prev_resource_state[i] = res[i].state;
  }

  // 2. Senses.
  senses_->read(*world_, s.perception);

  // 3. Navigation (sees the perception only).
  s.nav = nav_->update(s.perception);
  if (s.nav.created) s.events.push_back({s.t_s, EventKind::NodeCreated, std::to_string(s.nav.node_count - 1)});

  // 4. Motivations.
  s.internal.disorientation = s.nav.d;
  s.motivations = control::motivations(s.internal);

  // 5. Saliences (external part; persistence is added at every BG step).
  s.plan = params_.run.condition == Condition::A
               ? nav_->plan({s.motivations.e, s.motivations.ep, s.motivations.da})
               : control::Vec36{};
  control::external_saliences(weights_, salience_inputs(s), s.dorsal_external, s.ventral_external);
}

control::SalienceInputs Simulation::salience_inputs(const SimState& s) {
  control::SalienceInputs in;
  in.perception = &s.perception;
  in.plan = &s.plan;
  in.expl = &s.nav.expl;
  in.bka = &s.nav.bka;
  in.m = s.motivations;
  return in;
}

control::VentralTerms Simulation::ventral_terms() const { return control::ventral_terms(weights_, salience_inputs(state_)); }

// Stage 6: `count` BG steps at the loops' own dt, with the tick's external saliences held
// (control::add_persistence's sum done inside the step: bg::step_with_persistence).
void Simulation::run_bg_steps(int count) {
  SimState& s = state_;
  bg::step_with_persistence(bg_model_, s.bg, s.dorsal_external, s.ventral_external, weights_.dorsal.persistence,
                            weights_.ventral.persistence, s.dorsal_salience, s.ventral_salience, count);
  s.bg_step += count;
}

// Stages 7-10: readouts, reflex, motor command, metabolism.
void Simulation::end_tick() {
  SimState& s = state_;
  s.bg_step = 0;
  const double dt = params_.run.tick_s;
  const auto& res = world_->resources();

  // 7. Readouts.
  const int prev_act = s.dorsal_act;
  s.dorsal_act = bg::dorsal_select(s.bg.dorsal.y[bg::EP], bg_preset_.readout.dorsal_threshold);
  s.ventral_threshold = bg::ventral_threshold_now(s.bg.ventral.y[bg::EP], bg_preset_.readout);
  s.bg_heading_rad = bg::ventral_heading_rad(s.bg.ventral.y[bg::EP], s.ventral_threshold);
  if (s.dorsal_act != prev_act) {
    if (prev_act >= 0) s.events.push_back({s.t_s, EventKind::ReloadStop, act_name(prev_act)});
    if (s.dorsal_act >= 0) s.events.push_back({s.t_s, EventKind::ReloadStart, act_name(s.dorsal_act)});
  }

  // 8-9. Reflex override, motor command.
  world::MotorCommand desired;
  const bool stand = stands_for_act(s, params_.model.stand);
  // No orbit: the world drives at 0.4 cos(error) m/s while turning at 10 deg/s, so a target
  // about 90 deg off is a stable circle of radius v / omega (0.15 m at 87 deg: an exp1 run
  // circled a planned node from 2520 s until its death). Beyond max_drive_error_rad the BG's
  // command turns in place; inside it the distance to a fixed target always shrinks. (The
  // reflex's own commands keep the cosine law: it slides along walls by asking for 90 deg.)
  desired.translate = s.bg_heading_rad.has_value() && !stand;
  desired.rotate = s.bg_heading_rad.has_value();
  desired.heading_rad = s.bg_heading_rad.value_or(s.pose.heading_rad);
  const ReflexOutput reflex =
      avoidance_reflex(params_.model.reflex, s.perception.sonar_m, s.perception.compass_heading_rad, desired, s.reflex_memory);
  s.reflex_memory = reflex.next;
  s.reflex = reflex.command.has_value();
  // The reflex sees the command as the BG gives it (it slides along a wall by overriding a
  // translating command); the no-orbit rule applies to the BG's command only when the reflex
  // leaves it alone: applied before, it made the command stop translating whenever the reflex had
  // turned the body away, the reflex let go, the body turned back into the wall (50 % reflex).
  if (!s.reflex && desired.translate &&
      std::abs(world::wrap_pi(desired.heading_rad - s.perception.compass_heading_rad)) > params_.model.max_drive_error_rad)
    desired.translate = false;
  s.motor = reflex.command.value_or(desired);

  // 10. Metabolism: the selected act at the resource in reach, if any (ground truth: this is
  // physics, not perception).
  world::ConsummatoryAct act = world::ConsummatoryAct::None;
  ResourceType rtype = ResourceType::E;
  if (s.dorsal_act == control::kReloadE) act = world::ConsummatoryAct::ReloadE;
  if (s.dorsal_act == control::kReloadEp) act = world::ConsummatoryAct::ReloadEp, rtype = ResourceType::Ep;
  for (int t = 0; t < kResourceTypes; ++t) {
    const int u = world_->usable_resource(static_cast<ResourceType>(t));
    if (u >= 0 && u != s.prev_usable[static_cast<std::size_t>(t)]) s.events.push_back({s.t_s, EventKind::ResourceReached, res[u].spec.label});
    s.prev_usable[static_cast<std::size_t>(t)] = u;
  }
  const int ri = act == world::ConsummatoryAct::None ? -1 : world_->usable_resource(rtype);
  const double available = ri >= 0 ? res[ri].remaining : 0.0;
  const double taken =
      world::metabolism_step(scene_.metabolism, dt, act, ri >= 0, available, s.internal.energy, s.internal.potential_energy);
  if (ri >= 0 && taken > 0) {
    world_->consume(ri, taken);
    if (s.first_reload_resource.empty()) s.first_reload_resource = res[ri].spec.label;
  }
  if (s.internal.energy <= 0.0 && !s.dead) {
    s.dead = true;
    s.events.push_back({s.t_s, EventKind::Death, ""});
  }
  if (!finite_state(s))
    throw NonFiniteState("non-finite simulation state at tick " + std::to_string(s.tick) + " (t = " +
                             std::to_string(s.t_s) + " s)");
}

bool stands_for_act(const SimState& s, ModelParams::StandRule rule) {
  if (s.dorsal_act < 0 || rule == ModelParams::StandRule::Never) return false;
  if (rule == ModelParams::StandRule::Selected) return true;
  return s.perception.usable[static_cast<int>(s.dorsal_act == control::kReloadE ? ResourceType::E : ResourceType::Ep)];
}

}  // namespace animat::sim
