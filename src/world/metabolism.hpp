// The virtual metabolism (paper, "Environment and survival task"; MODEL.md §4).
//
// Two internal variables in [0, 1]: Energy E, which the animat spends to live, and Potential
// Energy E_P, which it ingests at E_P resources and converts into E at E resources.
//   - E falls by `e_decay_per_s` every second, whatever the animat does: a full E lasts
//     1980 s = 33 min (the paper). E = 0 is death; the state then stops changing.
//   - ReloadE_P at a usable E_P resource: E_P rises at `ep_reload_per_s` (paper: not given;
//     default 0.05 /s, i.e. 20 s from empty to full), up to 1, and limited by what the
//     resource still holds when it has a capacity.
//   - ReloadE at a usable E resource: E_P is converted into E one for one at
//     `e_reload_per_s` (paper: not given; default 0.05 /s), limited by the E_P available and by
//     the room left below E = 1.
//   - `ep_decay_per_s` (default 0): an optional slow loss of E_P, off as in the paper.
// An act whose resource is not usable does nothing (the BG may select it anyway).
// Order inside one step: the act first (from the state at the start of the step), then the
// decay; death is checked last, so a step that ends at E <= 0 kills even if it reloaded.
#pragma once

namespace animat::world {

struct MetabolismParams {
  double e_decay_per_s = 1.0 / 1980.0;  // paper: a full E lasts 33 min
  double ep_reload_per_s = 0.05;        // not in the paper: 20 s from empty to full
  double e_reload_per_s = 0.05;         // not in the paper: conversion E_P -> E rate
  double ep_decay_per_s = 0.0;          // not in the paper: E_P is stable
};

enum class ConsummatoryAct { None, ReloadE, ReloadEp };

struct MetabolismState {
  double E = 1.0, Ep = 1.0;
  bool dead = false;
};

// One step of the metabolism on E and E_P held by the caller (the simulation keeps them in its
// SimState, once): the act, then the decay, as above. Returns what was taken from the resource.
// E <= 0 afterwards is death; the caller stops stepping then.
double metabolism_step(const MetabolismParams& p, double dt_s, ConsummatoryAct act, bool usable, double available,
                       double& E, double& Ep);

// The metabolism with its own state (the world's step_metabolism, tests).
class Metabolism {
 public:
  Metabolism() = default;
  Metabolism(const MetabolismParams& p, double E, double Ep) : p_(p) { s_.E = E, s_.Ep = Ep; }

  // Advances dt_s seconds performing `act`; `usable` says whether the act's resource is in
  // reach (A(res) of MODEL.md §4). `available` caps what the resource can still give (its
  // remaining capacity; infinity when unlimited). Returns the amount taken from the resource
  // (E_P ingested for ReloadEp, E_P converted for ReloadE), so the world can deplete it.
  double step(double dt_s, ConsummatoryAct act, bool usable, double available = 1e300);

  const MetabolismState& state() const { return s_; }
  MetabolismState& state() { return s_; }  // set E / E_P (protocols, live window)
  const MetabolismParams& params() const { return p_; }
  bool dead() const { return s_.dead; }

 private:
  MetabolismParams p_;
  MetabolismState s_;
};

}  // namespace animat::world
