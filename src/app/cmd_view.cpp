// `animat view SCENE [--condition A|B] [--seed N] [--script FILE]`: the live window (issue 7).
// The simulation, the script and the frames are those of `animat run --script`; the window
// adds the controls (render/live_view.hpp). Without a display: one line, exit 2.
#include <cstdio>
#include <memory>
#include <string>

#include "app/capture_cli.hpp"
#include "app/commands.hpp"
#include "app/live_run.hpp"
#include "app/run_options.hpp"
#include "core/errors.hpp"
#include "render/live_view.hpp"
#include "sim/script.hpp"

namespace animat::app {
namespace {

void add_view_command(CLI::App& app, Action& run) {
  auto a = std::make_shared<RunArgs>();
  auto script = std::make_shared<std::string>();
  auto print_fps = std::make_shared<bool>(false);
  auto window_png = std::make_shared<std::string>();
  auto log_actions = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("view", "Open the live window on a scene (run, pause, step, parameters, recording)");
  add_run_options(sub, *a);
  sub->add_option("--script", *script, "replay a script of actions (README, 'animat view')");
  auto cap = std::make_shared<CaptureCli>();
  sub->add_option("--size", cap->size, "frame size WIDTHxHEIGHT (the window opens at this size)")->capture_default_str();
  sub->add_option("--layers", cap->layers, "layers drawn at the start: all, none, or a list like -sonar,-map")->capture_default_str();
  sub->add_option("--fps", cap->fps, "frame rate of recordings")->capture_default_str();
  sub->add_option("--speed", cap->speed, "simulated seconds per video second of recordings")->capture_default_str();
  sub->add_option("--codec", cap->codec, "codec of recordings: auto | libx264 | mpeg4")->capture_default_str();
  sub->add_flag("--print-fps", *print_fps, "print the window's frame rate at the end");
  sub->add_option("--log-actions", *log_actions, "at the end, write every action of the session (script and user) as a script to FILE");
  sub->add_option("--window-png", *window_png, "at the end, save the whole window (frame and controls) to this PNG");
  cap->speed = 10;
  sub->callback([a, cap, script, print_fps, window_png, log_actions, &run] { run = [a, cap, script, print_fps, window_png, log_actions]() {
    // Everything is checked before the window opens.
    RunSetup setup = make_run_setup(*a);
    const LiveRenderSetup live = make_live_render_setup(*cap);
    sim::Script s;
    if (!script->empty()) {
      s = sim::load_script(*script, check_layer_name);
      const int substeps = static_cast<int>(std::lround(setup.params.run.tick_s / setup.params.run.bg_dt_s));
      sim::check_script(s, setup.scene, setup.params.run.tick_s, substeps, /*headless=*/false);
    }
    render::ViewOptions vo;
    vo.render = live.render;
    vo.record = live.record;
    vo.print_fps = *print_fps;
    vo.window_png = *window_png;
    vo.log_actions = *log_actions;
    vo.title = "animat view - " + setup.scene.name;
    sim::Simulation simulation(setup.scene, setup.params);
    const sim::RunSummary r = render::run_view(simulation, std::move(s), setup.rule, vo);
    std::printf("animat view: %s seed %llu condition %s: %s at t = %.1f s\n", r.scene.c_str(), static_cast<unsigned long long>(r.seed),
                r.condition.c_str(), sim::end_cause_name(r.cause), r.survival_s);
    return r.cause == sim::EndCause::NonFinite ? 1 : 0;
  }; });
}

const Registrar registrar{"view", add_view_command};

}  // namespace
}  // namespace animat::app
