#include "control/saliences.hpp"

#include <algorithm>
#include <array>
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

namespace {

// Calls f(i, t0, ..., t5) for every ventral channel i with its six terms in VentralTerms' order:
// the one computation of them, which ventral_terms stores and external_saliences adds up.
template <class F>
void for_each_ventral_channel(const SalienceWeights& w, const SalienceInputs& in, F&& f) {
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
  for (std::size_t i = 0; i < kVentralChannels; ++i) {
    f(i, plan_gain * std::sqrt(std::max(0.0, (*in.plan)[i])), v.taxon_e * std::sqrt(p.prox[E][i]) * m.e,
      v.taxon_ep * std::sqrt(p.prox[EP][i]) * m.ep, v.danger * (1.0 - p.prox[DA][i]) * m.da,
      v.bka * (*in.bka)[i] * m.bka, (*in.expl)[i] * expl_gain);
  }
}

}  // namespace

void external_saliences(const SalienceWeights& w, const SalienceInputs& in, Eigen::ArrayXd& dorsal,
                        Eigen::ArrayXd& ventral) {
  assert(in.perception);
  const Perception& p = *in.perception;
  const Motivations& m = in.m;
  constexpr int E = static_cast<int>(ResourceType::E), EP = static_cast<int>(ResourceType::Ep);
  const double a_e = p.usable[E] ? 1.0 : 0.0, a_ep = p.usable[EP] ? 1.0 : 0.0;

  dorsal.resize(kDorsalChannels);
  dorsal[kReloadE] = w.dorsal.usable_e * a_e * m.e + w.dorsal.prox_e * p.mprox[E] * m.e;
  dorsal[kReloadEp] = w.dorsal.usable_ep * a_ep * m.ep + w.dorsal.prox_ep * p.mprox[EP] * m.ep;

  Vec36 sum;  // (a local: its stores cannot alias the inputs, so GCC runs two channels at a time)
  for_each_ventral_channel(w, in, [&sum](std::size_t i, double t0, double t1, double t2, double t3, double t4,
                                          double t5) {
    sum[i] = t0 + t1 + t2 + t3 + t4 + t5;  // in the terms' order, as ventral_terms' add up
  });
  ventral = Eigen::Map<const Eigen::ArrayXd>(sum.data(), kVentralChannels);
}

VentralTerms ventral_terms(const SalienceWeights& w, const SalienceInputs& in) {
  VentralTerms vt;
  for_each_ventral_channel(w, in, [&vt](std::size_t i, double t0, double t1, double t2, double t3, double t4,
                                         double t5) {
    vt.term[0][i] = t0, vt.term[1][i] = t1, vt.term[2][i] = t2;
    vt.term[3][i] = t3, vt.term[4][i] = t4, vt.term[5][i] = t5;
  });
  return vt;
}

void add_persistence(const SalienceWeights& w, const Eigen::ArrayXd& dorsal_external,
                     const Eigen::ArrayXd& ventral_external, const Eigen::ArrayXd& dorsal_p,
                     const Eigen::ArrayXd& ventral_p, Eigen::ArrayXd& dorsal, Eigen::ArrayXd& ventral) {
  dorsal = dorsal_external + w.dorsal.persistence * dorsal_p;
  ventral = ventral_external + w.ventral.persistence * ventral_p;
}

}  // namespace animat::control
