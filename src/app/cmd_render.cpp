// `animat render SCENE --out FILE.png [--at T] [--seed N] [--condition A|B] [--map-in MAP]`:
// one still frame of a scene, for docs and tests (issue 6). The frame is the simulation's at T
// (the scene's seed and condition A unless given), drawn exactly as `animat run --video` draws
// it: world, animat, trajectories, map, both loops, overlay, legend, timeline and the scene's
// caption in effect at T (render::CaptionTrack: event captions at this run's events too).
// Experiments 2 and 3 test on a pre-built map: --map-in loads one (from `animat experiment`'s
// maps/), or --protocol-map builds it first with the experiment's own mapping run, so the still
// shows the test as the experiment runs it.
#include <memory>

#include "app/commands.hpp"
#include "app/gfx.hpp"

namespace animat::app {

namespace {

void add_render_command(CLI::App& app, Action& run) {
  auto a = std::make_shared<gfx::RenderArgs>();
  CLI::App* sub = app.add_subcommand("render", "Render one still frame of a scene to a PNG");
  sub->add_option("scene", a->scene, "scene JSON file (see scenes/README.md)")->required();
  sub->add_option("--out", a->out, "output PNG")->required();
  sub->add_option("--at", a->at, "simulated time of the frame (90s, 2min, ...)")->capture_default_str();
  sub->add_option("--phase", a->phase, "protocol phase: mapping | test")->capture_default_str();
  sub->add_option("--seed", a->seed, "random seed (default: the scene's)");
  sub->add_option("--condition", a->condition, "A (taxon + planning) or B (taxon only)")->capture_default_str();
  auto* map_in = sub->add_option("--map-in", a->map_in, "load this map before the first tick (experiments 2 and 3)");
  sub->add_flag("--protocol-map", a->protocol_map, "build the map first as the experiment does (its mapping run), then test on it")
      ->excludes(map_in);
  sub->add_option("--size", a->size, "frame size WIDTHxHEIGHT (even)")->capture_default_str();
  sub->add_option("--gl", a->gl, "offscreen OpenGL: osmesa | egl")->capture_default_str();
  sub->add_option("--layers", a->layers, "layers drawn: all, none, or a list like world,animat or -sonar")->capture_default_str();
  // The body draws: in the render module (app/gfx/module.cpp).
  sub->callback([a, &run] { run = [a]() { return gfx::module().render(*a); }; });
}

const Registrar registrar{"render", add_render_command};

}  // namespace
}  // namespace animat::app
