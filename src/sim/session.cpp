// Session (see session.hpp).
#include "sim/session.hpp"

#include <stdexcept>

#include "core/errors.hpp"

namespace animat::sim {

Session::Session(Simulation& sim, Script script, SessionHooks hooks, StopRule rule)
    : sim_(sim), script_(std::move(script)), hooks_(std::move(hooks)), rule_(rule) {}

bool Session::action_due() const {
  if (ended() || script_done()) return false;
  return ticks_at_or_after(script_.actions[next_].at_s, sim_.params().run.tick_s) <= sim_.state().tick;
}

void Session::fire_due() {
  while (action_due()) apply(script_.actions[next_++]);
}

bool Session::running() const { return !ended() && (!paused_ || jumping()); }

void Session::after_tick() {
  if (hooks_.on_tick) hooks_.on_tick();
  const SimState& s = sim_.state();
  if (s.dead) end(EndCause::Death);
  else if (rule_.stop_on_reload_ep && s.dorsal_act == control::kReloadEp) end(EndCause::ReloadEp);
}

void Session::step_tick() {
  if (ended()) return;
  if (sim_.state().t_s + 0.5 * sim_.params().run.tick_s >= rule_.max_duration_s && sim_.bg_step_in_tick() == 0) {
    end(EndCause::MaxDuration);
    return;
  }
  try {
    sim_.tick();
  } catch (const NonFiniteState& e) {
    error_ = e.what();
    end(EndCause::NonFinite);
    return;
  }
  after_tick();
}

void Session::step_bg() {
  if (ended()) return;
  if (sim_.state().t_s + 0.5 * sim_.params().run.tick_s >= rule_.max_duration_s && sim_.bg_step_in_tick() == 0) {
    end(EndCause::MaxDuration);
    return;
  }
  bool completed = false;
  try {
    completed = sim_.step_bg();
  } catch (const NonFiniteState& e) {
    error_ = e.what();
    end(EndCause::NonFinite);
    return;
  }
  if (completed) after_tick();
}

void Session::advance() {
  if (running()) step_tick();
}

void Session::apply(const ScriptAction& a) {
  if (ended()) return;
  const double t_s = sim_.state().t_s;
  apply_now(a);
  if (hooks_.applied) hooks_.applied(a, t_s);
}

void Session::apply_now(const ScriptAction& a) {
  const std::string where = a.line > 0 ? location(script_.path, a.line) : std::string("animat view");
  auto resource = [&](const std::string& label) {
    const int i = sim_.world().resource_index(label);
    if (i < 0) throw InputError(where, "no resource labelled '" + label + "'");
    return i;
  };
  switch (a.kind) {
    case ActionKind::Pause: paused_ = true; break;
    case ActionKind::Resume: paused_ = false; break;
    case ActionKind::Quit: end(EndCause::Quit); break;
    case ActionKind::Step:
      for (long k = 0; k < a.count && !ended(); ++k) a.unit == StepUnit::Tick ? step_tick() : step_bg();
      break;
    case ActionKind::Speed: speed_ = a.value; break;
    case ActionKind::Jump: jump_to_s_ = a.value; break;
    case ActionKind::Set: {
      control::SalienceWeights w = sim_.salience_weights();
      const SimState& s = sim_.state();
      switch (a.param) {
        case LiveParam::WPlan: w.ventral.plan = a.value, sim_.set_salience_weights(w); break;
        case LiveParam::WTaxon: w.ventral.taxon_ep = a.value, sim_.set_salience_weights(w); break;
        case LiveParam::Fear: sim_.set_fear(a.value); break;
        case LiveParam::E: sim_.set_energy(a.value, s.internal.potential_energy); break;
        case LiveParam::Ep: sim_.set_energy(s.internal.energy, a.value); break;
        case LiveParam::Gain: sim_.set_hebbian_gain(a.value); break;
      }
      break;
    }
    case ActionKind::Screenshot: if (hooks_.screenshot) hooks_.screenshot(a.text); break;
    case ActionKind::RecordStart: if (hooks_.record_start) hooks_.record_start(a.text); break;
    case ActionKind::RecordStop: if (hooks_.record_stop) hooks_.record_stop(); break;
    case ActionKind::Layer: if (hooks_.layer) hooks_.layer(a.text, a.on); break;
    case ActionKind::Plot: if (hooks_.plot) hooks_.plot(a.text == "dorsal", a.channel); break;
    case ActionKind::Move: sim_.world_mut().move_resource(resource(a.text), {a.x_m, a.y_m}); break;
    case ActionKind::Remove: sim_.world_mut().set_removed(resource(a.text), true); break;
    case ActionKind::Restore: sim_.world_mut().set_removed(resource(a.text), false); break;
    case ActionKind::Add: {
      if (sim_.world().resource_index(a.text) >= 0) throw InputError(where, "a resource labelled '" + a.text + "' exists already");
      world::ResourceSpec r;
      r.type = a.type;
      r.label = a.text;
      r.centre = {a.x_m, a.y_m};
      sim_.add_resource(r);
      break;
    }
  }
}

RunSummary Session::summary(double wall_s) const {
  RunSummary out;
  const SimState& s = sim_.state();
  out.scene = sim_.scene().name;
  out.seed = sim_.params().run.seed;
  out.condition.assign(1, sim_.params().run.condition == Condition::A ? 'A' : 'B');
  out.cause = cause_;
  out.error = error_;
  if (cause_ == EndCause::ReloadEp) {
    const int u = sim_.world().usable_resource(ResourceType::Ep);
    out.reload_ep_resource = u >= 0 ? sim_.world().resources()[static_cast<std::size_t>(u)].spec.label : std::string("none");
  }
  add_end_state(s, out);
  out.wall_s = wall_s;
  out.sim_to_wall = wall_s > 0 ? s.t_s / wall_s : 0.0;
  return out;
}

}  // namespace animat::sim
