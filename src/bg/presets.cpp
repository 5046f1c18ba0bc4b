#include "bg/presets.hpp"

#include "core/errors.hpp"

namespace animat::bg {

std::vector<std::string> preset_names() { return {"paper", "gpr40"}; }

BgPreset preset(const std::string& name) {
  BgPreset p;
  p.name = name;
  if (name == "paper") return p;  // all defaults are the paper's
  if (name == "gpr40") {
    p.gpr.tau_s = 0.040;
    return p;
  }
  std::string known;
  for (const auto& n : preset_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("--preset", "unknown preset '" + name + "' (known: " + known + ")");
}

}  // namespace animat::bg
