#include "control/saliences.hpp"

#include <cassert>
#include <cmath>

#include "core/errors.hpp"

namespace animat::control {

std::vector<std::string> salience_preset_names() { return {"exp1_2", "exp3_1", "exp3_2"}; }

SalienceWeights salience_preset(const std::string& name) {
  SalienceWeights w;
  w.preset = name;
  if (name == "exp1_2") return w;  // the defaults are eqs salE1, salEp1, SalComputVentral1
  if (name == "exp3_1") {          // SalComputVentral2
    w.ventral.plan = 0.45;
    w.ventral.taxon_e = 0.35;
    w.ventral.taxon_ep = 0.35;
    w.ventral.danger = 0.19;
    w.ventral.expl_base = 0.05;
    return w;
  }
  if (name == "exp3_2") {  // salE2, salEp2; gated plan term
    w.dorsal.usable_e = 0.9;
    w.dorsal.prox_e = 0.1;
    w.dorsal.usable_ep = 0.9;
    w.dorsal.prox_ep = 0.1;
    w.ventral.plan = 0.55;
    w.ventral.plan_gated = true;
    return w;
  }
  std::string known;
  for (const auto& n : salience_preset_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("saliences.preset", "unknown salience preset '" + name + "' (known: " + known + ")");
}

void external_saliences(const SalienceWeights& w, const SalienceInputs& in, Eigen::ArrayXd& dorsal,
                        Eigen::ArrayXd& ventral) {
  assert(in.perception && in.plan && in.expl && in.bka);
  const Perception& p = *in.perception;
  const Motivations& m = in.m;
  constexpr int E = static_cast<int>(ResourceType::E), EP = static_cast<int>(ResourceType::Ep);
  const double a_e = p.usable[E] ? 1.0 : 0.0, a_ep = p.usable[EP] ? 1.0 : 0.0;

  dorsal.resize(kDorsalChannels);
  dorsal[kReloadE] = w.dorsal.usable_e * a_e * m.e + w.dorsal.prox_e * p.mprox[E] * m.e;
  dorsal[kReloadEp] = w.dorsal.usable_ep * a_ep * m.ep + w.dorsal.prox_ep * p.mprox[EP] * m.ep;

  const VentralTerms t = ventral_terms(w, in);
  ventral.resize(kVentralChannels);
  for (int i = 0; i < kVentralChannels; ++i) {
    double sum = t.term[0][i];
    for (int k = 1; k < VentralTerms::kCount; ++k) sum += t.term[k][i];
    ventral[i] = sum;
  }
}

VentralTerms ventral_terms(const SalienceWeights& w, const SalienceInputs& in) {
  assert(in.perception && in.plan && in.expl && in.bka);
  const Perception& p = *in.perception;
  const Motivations& m = in.m;
  constexpr int E = static_cast<int>(ResourceType::E), EP = static_cast<int>(ResourceType::Ep),
                DA = static_cast<int>(ResourceType::DA);
  const VentralSalienceWeights& v = w.ventral;
  const double plan_gain =
      v.plan * (v.plan_gated ? (1.0 - p.mprox[E]) * (1.0 - p.mprox[EP]) : 1.0);
  const double expl_gain = v.expl_base + v.expl_need_ep * (1.0 - p.mprox[EP]) * m.ep +
                           v.expl_need_e * (1.0 - p.mprox[E]) * m.e;
  VentralTerms t;
  for (std::size_t i = 0; i < kVentralChannels; ++i) {
    t.term[0][i] = plan_gain * std::sqrt(std::max(0.0, (*in.plan)[i]));
    t.term[1][i] = v.taxon_e * std::sqrt(p.prox[E][i]) * m.e;
    t.term[2][i] = v.taxon_ep * std::sqrt(p.prox[EP][i]) * m.ep;
    t.term[3][i] = v.danger * (1.0 - p.prox[DA][i]) * m.da;
    t.term[4][i] = v.bka * (*in.bka)[i] * m.bka;
    t.term[5][i] = (*in.expl)[i] * expl_gain;
  }
  return t;
}

void add_persistence(const SalienceWeights& w, const Eigen::ArrayXd& dorsal_external,
                     const Eigen::ArrayXd& ventral_external, const Eigen::ArrayXd& dorsal_p,
                     const Eigen::ArrayXd& ventral_p, Eigen::ArrayXd& dorsal, Eigen::ArrayXd& ventral) {
  dorsal = dorsal_external + w.dorsal.persistence * dorsal_p;
  ventral = ventral_external + w.ventral.persistence * ventral_p;
}

}  // namespace animat::control
