// A live session: one Simulation driven by a script and/or the user (issue 7). The same class
// drives `animat view` (the window) and `animat run --script` (headless), so that a script
// replays the same states, and hence the same frames, in both.
//
// The driver's loop, in both:
//   while (!session.ended()) {
//     session.fire_due();                          // script actions due now, in file order
//     if (session.running()) session.advance();    // one tick (the window paces these)
//     else if (headless) ...                       // check_script rules out a stuck script
//   }
// Actions that concern the picture (screenshot, record, layer, plot) go to the driver's hooks;
// the rest change the simulation here, between ticks (or between BG steps). Every completed
// tick calls hooks.on_tick (recorder, frame builder, capture).
#pragma once
#include <functional>
#include <limits>
#include <string>

#include "sim/runner.hpp"
#include "sim/script.hpp"
#include "sim/simulation.hpp"

namespace animat::sim {

struct SessionHooks {
  std::function<void()> on_tick;  // after every completed tick
  std::function<void(const std::string& path)> screenshot;
  std::function<void(const std::string& path)> record_start;
  std::function<void()> record_stop;
  std::function<void(const std::string& layer, bool on)> layer;
  std::function<void(bool dorsal, int channel)> plot;
  // After every action applied (script's or user's), at the simulated time it was applied.
  std::function<void(const ScriptAction& a, double t_s)> applied;
};

class Session {
 public:
  Session(Simulation& sim, Script script, SessionHooks hooks, StopRule rule = {});

  // Fires every script action due at the current state (tick), in file order, and stops at
  // the first that is not due yet (or when the session ends).
  void fire_due();
  // Applies one action now (the window's controls build actions too; at_s is ignored).
  void apply(const ScriptAction& a);

  // Should the simulation advance on its own? (running, or a jump in progress)
  bool running() const;
  bool jumping() const { return sim_.state().t_s + 1e-9 < jump_to_s_; }
  // Is a script action due now? (the driver fires it before anything else)
  bool action_due() const;
  bool script_done() const { return next_ >= script_.actions.size(); }
  // One tick (finishing a partial tick first), with the stop rule of run_to_end.
  void advance();

  bool paused() const { return paused_; }
  double speed() const { return speed_; }  // real-time factor; infinity: as fast as possible
  bool ended() const { return cause_ != EndCause::None; }
  EndCause cause() const { return cause_; }
  void end(EndCause c) { if (cause_ == EndCause::None) cause_ = c; }
  const std::string& error() const { return error_; }
  Simulation& simulation() { return sim_; }
  const Script& script() const { return script_; }

  // The summary of the session so far (as run_to_end's).
  RunSummary summary(double wall_s) const;

 private:
  Simulation& sim_;
  Script script_;
  SessionHooks hooks_;
  StopRule rule_;
  std::size_t next_ = 0;
  bool paused_ = false;
  double speed_ = 1.0;
  double jump_to_s_ = -1;
  EndCause cause_ = EndCause::None;
  std::string error_;
  void apply_now(const ScriptAction& a);
  void step_tick();
  void step_bg();
  void after_tick();
};

}  // namespace animat::sim
