#include "app/run_options.hpp"

#include <charconv>

#include <cmath>
#include <filesystem>
#include <limits>

#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"

namespace animat::app {

std::uint64_t parse_seed(const std::string& text, const std::string& option) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || ec != std::errc() || p != end)
    throw InputError(option, "expected an integer in 0 .. 18446744073709551615, got '" + text + "'");
  return v;
}

sim::Condition parse_condition(const std::string& text) {
  if (text == "A") return sim::Condition::A;
  if (text == "B") return sim::Condition::B;
  throw InputError("--condition", "expected A or B, got '" + text + "'");
}

world::Phase parse_phase(const std::string& text) {
  if (text == "mapping") return world::Phase::Mapping;
  if (text == "test") return world::Phase::Test;
  throw InputError("--phase", "expected mapping or test, got '" + text + "'");
}

void add_run_options(CLI::App* sub, RunArgs& a) {
  sub->add_option("SCENE", a.scene, "scene file (scenes/*.json)")->required();
  sub->add_option("--condition", a.condition, "A: taxon + planning (map); B: taxon only (no map)")->capture_default_str();
  sub->add_option("--seed", a.seed, "random seed (default: the scene's)");
  sub->add_option("--duration", a.duration, "maximum simulated time, e.g. 4h, 30min, 90s (default: the scene protocol's)");
  sub->add_option("--tick", a.tick, "world/senses/navigation step")->capture_default_str();
  sub->add_option("--phase", a.phase, "mapping | test: which resource presence of the scene applies")->capture_default_str();
  sub->add_option("--map-in", a.map_in, "start from this saved topological map");
  sub->add_option("--E", a.overrides.E, "initial Energy in (0, 1] (default: the scene's)");
  sub->add_option("--Ep", a.overrides.Ep, "initial Potential Energy in [0, 1] (default: the scene's)");
  sub->add_option("--fear", a.overrides.fear, "Fear in [0, 1] (default: the scene's)");
  sub->add_option("--w-plan", a.overrides.w_plan, "W_plan of the ventral saliences, in [0, 10] (default: the scene's)");
  sub->add_option("--w-taxon-ep", a.overrides.w_taxon_ep, "W_taxon^Ep of the ventral saliences, in [0, 10] (default: the scene's)");
  sub->add_option("--stand", a.stand, "when an executed dorsal act stops translation: never (the paper: the shunt alone), selected (always), usable (its resource in reach)")->capture_default_str();
  sub->add_option("--ventral-readout", a.ventral_readout, "ventral threshold: fixed (--ventral-threshold) or relative (the loop's highest output minus --ventral-margin)")->capture_default_str();
  sub->add_option("--ventral-threshold", a.ventral_threshold, "fixed ventral threshold on EP/SNr (default 0.30)");
  sub->add_option("--ventral-margin", a.ventral_margin, "relative readout: margin below the loop's highest EP/SNr (default 0.05)");
  sub->add_option("--dorsal-threshold", a.dorsal_threshold, "dorsal act executed below this EP/SNr (default 0.005)");
  sub->add_flag("--stop-on-reload-ep", a.stop_on_reload_ep, "end the run when ReloadE_P is activated (experiments 2, 3)");
}

namespace {
bool map_goes_into_out(const std::string& map_out, const std::string& out) {
  namespace fs = std::filesystem;
  auto dir = [](const fs::path& p) { return (p / "").lexically_normal(); };
  const fs::path parent = fs::path(map_out).parent_path();
  return !parent.empty() && !out.empty() && dir(parent) == dir(fs::path(out));
}
}  // namespace

RunSetup make_run_setup(const RunArgs& a) {
  RunSetup r;
  r.params.run.condition = parse_condition(a.condition);
  r.params.run.phase = parse_phase(a.phase);
  // The scene's own ranges (world::kOverrideFields), with the value as it was typed.
  if (const auto e = world::override_error(a.overrides)) throw InputError(e->field->option, e->message);
  r.params.run.tick_s = parse_duration_s(a.tick, "--tick");
  if (const std::string e = sim::step_error(r.params.run.tick_s, r.params.run.bg_dt_s); !e.empty()) throw InputError("--tick", e);
  // Before the run, not after it; a map inside --out is fine, since the run creates --out first.
  if (!a.map_out.empty() && !map_goes_into_out(a.map_out, a.out)) check_output_file(a.map_out, "--map-out");
  r.scene = world::load_scene(a.scene);
  r.params.run.seed = a.seed.empty() ? r.scene.seed : parse_seed(a.seed);
  r.params.run.map_in = a.map_in;
  r.params.run.overrides = a.overrides;
  r.rule.max_duration_s = a.duration.empty() ? r.scene.protocol.max_duration_s : parse_duration_s(a.duration, "--duration");
  if (!(r.rule.max_duration_s > 0)) throw InputError("--duration", "expected a positive duration");
  r.rule.stop_on_reload_ep = a.stop_on_reload_ep;
  if (a.stand == "never") r.params.model.stand = sim::ModelParams::StandRule::Never;
  else if (a.stand == "selected") r.params.model.stand = sim::ModelParams::StandRule::Selected;
  else if (a.stand == "usable") r.params.model.stand = sim::ModelParams::StandRule::Usable;
  else throw InputError("--stand", "expected never, selected or usable, got '" + a.stand + "'");
  bg::ReadoutParams ro = sim::simulation_readout();
  if (a.ventral_readout == "fixed") ro.ventral_reference = bg::ReadoutParams::VentralReference::Fixed;
  else if (a.ventral_readout != "relative")
    throw InputError("--ventral-readout", "expected fixed or relative, got '" + a.ventral_readout + "'");
  for (auto [v, opt] : {std::pair{a.ventral_threshold, "--ventral-threshold"}, std::pair{a.ventral_margin, "--ventral-margin"},
                        std::pair{a.dorsal_threshold, "--dorsal-threshold"}})
    if (v && !(*v >= 0.0 && *v <= 1.0)) throw InputError(opt, "expected a number in [0, 1], got " + std::to_string(*v));
  if (a.ventral_threshold) ro.ventral_threshold = *a.ventral_threshold;
  if (a.ventral_margin) ro.ventral_margin = *a.ventral_margin;
  if (a.dorsal_threshold) ro.dorsal_threshold = *a.dorsal_threshold;
  r.params.model.readout = ro;
  return r;
}

std::string unmapped_test_note(const world::Scene& scene, const sim::RunSettings& run, const std::string& hint) {
  if (!(scene.protocol.mapping_duration_s > 0) || run.phase != world::Phase::Test || !run.map_in.empty()) return "";
  return "; without a map: this scene's tests start from its mapping run's map (" + hint + ")";
}

}  // namespace animat::app
