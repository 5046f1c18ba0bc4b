#include "world/metabolism.hpp"

#include <algorithm>

namespace animat::world {

double Metabolism::step(double dt_s, ConsummatoryAct act, bool usable, double available) {
  if (s_.dead) return 0.0;
  double taken = 0.0;
  if (usable && available > 0.0) {
    if (act == ConsummatoryAct::ReloadEp) {
      taken = std::min({p_.ep_reload_per_s * dt_s, 1.0 - s_.Ep, available});
      taken = std::max(taken, 0.0);
      s_.Ep += taken;
    } else if (act == ConsummatoryAct::ReloadE) {
      taken = std::min({p_.e_reload_per_s * dt_s, s_.Ep, 1.0 - s_.E, available});
      taken = std::max(taken, 0.0);
      s_.Ep -= taken;
      s_.E += taken;
    }
  }
  s_.E = std::clamp(s_.E - p_.e_decay_per_s * dt_s, 0.0, 1.0);
  s_.Ep = std::clamp(s_.Ep - p_.ep_decay_per_s * dt_s, 0.0, 1.0);
  if (s_.E <= 0.0) s_.dead = true;
  return taken;
}

}  // namespace animat::world
