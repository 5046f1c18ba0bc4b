// Named parameter presets for the BG. `paper` is the appendix of Girard et al. 2005 with
// tau = 25 ms; `gpr40` is the same with the original GPR code's tau = 40 ms
// (ModelDB 83560; Girard 2008). Thresholds are ours (see readout.hpp).
#pragma once
#include <string>
#include <vector>

#include "bg/gpr.hpp"
#include "bg/readout.hpp"

namespace animat::bg {

struct BgPreset {
  std::string name;
  GprParams gpr;
  ReadoutParams readout;
  // Thalamo-cortical persistence weights of the salience equations (appendix, "Salience
  // computations": S_E = 0.4 P_E + ..., S_i = 0.2 P_i + ...). Used by `animat bg --persistence`
  // and by the control layer.
  double dorsal_persistence = 0.4;
  double ventral_persistence = 0.2;
};

// Throws InputError naming the preset and the known ones if `name` is unknown.
BgPreset preset(const std::string& name);
std::vector<std::string> preset_names();

}  // namespace animat::bg
