// Motivations from the internal variables (paper §"The animat", MODEL.md §3):
//   m(DA) = F,  m(BKA) = D,  m(E) = (1 - E) sqrt(1 - (1 - E_P)^2),  m(E_P) = 1 - E_P.
// m(E) vanishes when E_P is 0: there is nothing to convert into E, so E's resource is not
// wanted until E_P has been found.
#pragma once

namespace animat::control {

struct InternalState {
  double energy = 1.0;            // E in [0, 1]
  double potential_energy = 1.0;  // E_P in [0, 1]
  double fear = 0.0;              // F, a constant of the experiment
  double disorientation = 0.0;    // D in [0, 1], from navigation
};

struct Motivations {
  double e = 0.0;    // m(E)
  double ep = 0.0;   // m(E_P)
  double da = 0.0;   // m(DA)
  double bka = 0.0;  // m(BKA)
};

Motivations motivations(const InternalState& s);

}  // namespace animat::control
