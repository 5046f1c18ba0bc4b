// Salience computations (paper appendix "Salience computations"), as data.
//
// Dorsal (channel 0 = ReloadE, channel 1 = ReloadE_P):
//   S_E  = pers P_E  + uE  A(E)  m(E)  + xE  mProx(E)  m(E)
//   S_EP = pers P_EP + uEp A(EP) m(EP) + xEp mProx(EP) m(EP)
// Ventral, direction i:
//   S_i = pers P_i + w_plan sqrt(Plan_i) [x (1 - mProx(E)) (1 - mProx(EP)) if plan_gated]
//       + taxon_E sqrt(Prox(E)_i) m(E) + taxon_Ep sqrt(Prox(EP)_i) m(EP)
//       + danger (1 - Prox(DA)_i) m(DA) + bka BKA_i m(BKA)
//       + Expl_i (expl_base + expl_need_Ep (1 - mProx(EP)) m(EP) + expl_need_E (1 - mProx(E)) m(E))
//
// Presets (weights of the paper's equations):
//   exp1_2: eqs salE1, salEp1, SalComputVentral1 (W_plan 0.65, W_taxon^Ep 0.55; Table 2 rows
//           override both in experiment 2.1)
//   exp3_1: dorsal as exp1_2; ventral SalComputVentral2 (0.45 plan, 0.35/0.35 taxon, 0.19 danger,
//           Expl base 0.05)
//   exp3_2: dorsal salE2, salEp2 (0.9 A, 0.1 mProx); ventral as exp1_2 with the plan term
//           0.55 sqrt(Plan) (1 - mProx(E)) (1 - mProx(EP)) (appendix, last paragraph)
#pragma once
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "animat/perception.hpp"
#include "control/motivations.hpp"

namespace animat::control {

inline constexpr int kReloadE = 0;   // dorsal channel of ReloadE
inline constexpr int kReloadEp = 1;  // dorsal channel of ReloadE_P
inline constexpr int kDorsalChannels = 2;
inline constexpr int kVentralChannels = kCameraSectors;

struct DorsalSalienceWeights {
  double persistence = 0.4;  // salE1/salEp1: 0.4 P
  double usable_e = 1.2;     // salE1: 1.2 A(E) m(E)
  double prox_e = 0.6;       // salE1: 0.6 mProx(E) m(E)
  double usable_ep = 1.0;    // salEp1: A(E_P) m(E_P)
  double prox_ep = 0.2;      // salEp1: 0.2 mProx(E_P) m(E_P)
};

struct VentralSalienceWeights {
  double persistence = 0.2;   // 0.2 P_i
  double plan = 0.65;         // W_plan
  bool plan_gated = false;    // exp 3.2: plan term x (1 - mProx(E)) (1 - mProx(E_P))
  double taxon_e = 0.55;      // 0.55 sqrt(Prox(E)_i) m(E)
  double taxon_ep = 0.55;     // W_taxon^Ep
  double danger = 0.0;        // exp 3.1: 0.19 (1 - Prox(DA)_i) m(DA)
  double bka = 0.4;           // 0.4 BKA_i m(BKA)
  double expl_base = 0.25;    // Expl_i x (0.25 + ...)
  double expl_need_ep = 0.05; // ... + 0.05 (1 - mProx(E_P)) m(E_P)
  double expl_need_e = 0.05;  // ... + 0.05 (1 - mProx(E)) m(E)
};

struct SalienceWeights {
  std::string preset;
  DorsalSalienceWeights dorsal;
  VentralSalienceWeights ventral;
};

// Throws InputError("saliences.preset", ...) for an unknown name.
SalienceWeights salience_preset(const std::string& name);
std::vector<std::string> salience_preset_names();

using Vec36 = std::array<double, kVentralChannels>;

struct SalienceInputs {
  const Perception* perception = nullptr;
  const Vec36* plan = nullptr;  // Plan (MODEL.md §3), zero when there is no map
  const Vec36* expl = nullptr;  // Expl
  const Vec36* bka = nullptr;   // BKA
  Motivations m;
};

// The ventral external salience split into the appendix's terms, per direction (their sum, in
// this order, is the ventral part of external_saliences, bit for bit): what a frame shows of
// why a direction is driven.
struct VentralTerms {
  static constexpr int kCount = 6;
  static constexpr std::array<const char*, kCount> kNames{"plan", "taxon_E", "taxon_Ep", "danger", "bka", "expl"};
  std::array<Vec36, kCount> term{};
};
VentralTerms ventral_terms(const SalienceWeights& w, const SalienceInputs& in);

// Everything except the persistence terms, which change every BG step while the rest change
// once per sensor read: S = external + persistence * y_P (see add_persistence).
void external_saliences(const SalienceWeights& w, const SalienceInputs& in, Eigen::ArrayXd& dorsal,
                        Eigen::ArrayXd& ventral);

// S = external + w * y_P for both loops.
void add_persistence(const SalienceWeights& w, const Eigen::ArrayXd& dorsal_external,
                     const Eigen::ArrayXd& ventral_external, const Eigen::ArrayXd& dorsal_p,
                     const Eigen::ArrayXd& ventral_p, Eigen::ArrayXd& dorsal, Eigen::ArrayXd& ventral);

}  // namespace animat::control
