// `animat render SCENE --out FILE.png [--at T] [--seed N] [--condition A|B] [--map-in MAP]`:
// one still frame of a scene, for docs and tests (issue 6). The frame is the simulation's at T
// (the scene's seed and condition A unless given), drawn exactly as `animat run --video` draws
// it: world, animat, trajectories, map, both loops, overlay, legend, timeline and the scene's
// caption in effect at T (world::caption_at). Experiments 2 and 3 test on a pre-built map:
// --map-in loads one (from `animat experiment`'s maps/), or --protocol-map builds it first with
// the experiment's own mapping run, so the still shows the test as the experiment runs it.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "app/run_options.hpp"
#include "control/motivations.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"
#include "render/capture.hpp"
#include "render/sim_frame.hpp"
#include "render/world_frame.hpp"
#include "sim/experiment.hpp"
#include "sim/simulation.hpp"
#include "world/scene.hpp"
#include "world/world.hpp"

namespace animat::app {

namespace {

void add_render_command(CLI::App& app, Action& run) {
  struct Args {
    std::string scene, out, at = "0", size = "1280x720", gl = "osmesa", layers = "all", phase = "test", condition = "A", map_in;
    std::string seed;  // parse_seed (app/run_options.hpp)
    bool protocol_map = false;
  };
  auto a = std::make_shared<Args>();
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
  sub->callback([a, &run] { run = [a]() {
    // Every option is checked before anything is built or written.
    render::RenderOptions o;
    render::parse_size(a->size, "--size", o.width_px, o.height_px);
    o.layers = render::parse_layers(a->layers, "--layers");
    const render::GlBackend gl = render::parse_gl_backend(a->gl, "--gl");
    const double at_s = parse_duration_s(a->at, "--at");
    const world::Phase phase = parse_phase(a->phase);
    const sim::Condition condition = parse_condition(a->condition);
    if (!a->map_in.empty() && !std::filesystem::is_regular_file(a->map_in))
      throw InputError(a->map_in, "--map-in: no such map file");
    const world::Scene scene = world::load_scene(a->scene);
    if (a->protocol_map && !(scene.protocol.mapping_duration_s > 0))
      throw InputError("--protocol-map", "scene " + scene.name + " has no mapping phase (protocol.mapping_duration_s)");
    // The frame of the simulation at T: the animat has moved, explored and mapped until then,
    // exactly as `animat run` would with the same seed, condition and map.
    sim::SimParams sp;
    sp.run.phase = phase;
    sp.run.condition = condition;
    sp.run.seed = scene.seed;
    if (!a->seed.empty()) sp.run.seed = parse_seed(a->seed);
    sp.run.map_in = a->map_in;
    // The experiment's own mapping run (sim::run_mapping), into a temporary map file.
    struct TempMap {
      std::string path;
      ~TempMap() {
        std::error_code ec;
        if (!path.empty()) std::filesystem::remove(path, ec);
      }
    } temp_map;
    if (a->protocol_map) {
      temp_map.path = (std::filesystem::temp_directory_path() / ("animat_render_" + std::to_string(::getpid()) + ".map.json")).string();
      sim::run_mapping(scene, sim::mapping_seed(scene), scene.protocol.mapping_duration_s, temp_map.path);
      sp.run.map_in = temp_map.path;
    }
    sim::Simulation simulation(scene, sp);
    render::SimFrameBuilder frames;
    while (simulation.state().t_s < at_s - 1e-9 && !simulation.state().dead) {
      simulation.tick();
      frames.observe(simulation);
    }
    // Speed 0: a still (the overlay says so instead of a speed factor).
    const render::FrameState s = frames.frame(simulation, 0.0);
    render::write_still(s, o, gl, a->out);
    std::printf("animat render: wrote %s (%s at t = %g s, %dx%d)\n", a->out.c_str(), scene.name.c_str(), simulation.state().t_s, o.width_px,
                o.height_px);
    return 0;
  }; });
}

const Registrar registrar{"render", add_render_command};

}  // namespace
}  // namespace animat::app
