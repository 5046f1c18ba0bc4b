#include "world/metabolism.hpp"

#include <algorithm>

namespace animat::world {

double metabolism_step(const MetabolismParams& p, double dt_s, ConsummatoryAct act, bool usable, double available,
                       double& E, double& Ep) {
  double taken = 0.0;
  if (usable && available > 0.0) {
    if (act == ConsummatoryAct::ReloadEp) {
      taken = std::min({p.ep_reload_per_s * dt_s, 1.0 - Ep, available});
      taken = std::max(taken, 0.0);
      Ep += taken;
    } else if (act == ConsummatoryAct::ReloadE) {
      taken = std::min({p.e_reload_per_s * dt_s, Ep, 1.0 - E, available});
      taken = std::max(taken, 0.0);
      Ep -= taken;
      E += taken;
    }
  }
  E = std::clamp(E - p.e_decay_per_s * dt_s, 0.0, 1.0);
  Ep = std::clamp(Ep - p.ep_decay_per_s * dt_s, 0.0, 1.0);
  return taken;
}

double Metabolism::step(double dt_s, ConsummatoryAct act, bool usable, double available) {
  if (s_.dead) return 0.0;
  const double taken = metabolism_step(p_, dt_s, act, usable, available, s_.E, s_.Ep);
  if (s_.E <= 0.0) s_.dead = true;
  return taken;
}

}  // namespace animat::world
