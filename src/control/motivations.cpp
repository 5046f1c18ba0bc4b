#include "control/motivations.hpp"

#include <algorithm>
#include <cmath>

namespace animat::control {

Motivations motivations(const InternalState& s) {
  const double e = std::clamp(s.energy, 0.0, 1.0);
  const double ep = std::clamp(s.potential_energy, 0.0, 1.0);
  Motivations m;
  m.e = (1.0 - e) * std::sqrt(1.0 - (1.0 - ep) * (1.0 - ep));
  m.ep = 1.0 - ep;
  m.da = s.fear;
  m.bka = s.disorientation;
  return m;
}

}  // namespace animat::control
