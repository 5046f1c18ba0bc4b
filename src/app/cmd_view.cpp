// `animat view SCENE [--condition A|B] [--seed N] [--script FILE]`: the live window (issue 7).
// The simulation, the script and the frames are those of `animat run --script`; the window
// adds the controls (render/live_view.hpp). Without a display: one line, exit 2.
#include <memory>

#include "app/commands.hpp"
#include "app/gfx.hpp"

namespace animat::app {
namespace {

void add_view_command(CLI::App& app, Action& run) {
  auto v = std::make_shared<gfx::ViewArgs>();
  RunArgs* a = &v->run;
  CaptureCli* cap = &v->cap;
  CLI::App* sub = app.add_subcommand("view", "Open the live window on a scene (run, pause, step, parameters, recording)");
  add_run_options(sub, *a);
  sub->add_option("--script", v->script, "replay a script of actions (README, 'animat view')");
  sub->add_option("--size", cap->size, "frame size WIDTHxHEIGHT (the window opens at this size)")->capture_default_str();
  sub->add_option("--layers", cap->layers, "layers drawn at the start: all, none, or a list like -sonar,-map")->capture_default_str();
  sub->add_option("--fps", cap->fps, "frame rate of recordings")->capture_default_str();
  sub->add_option("--speed", cap->speed, "simulated seconds per video second of recordings")->capture_default_str();
  sub->add_option("--codec", cap->codec, "codec of recordings: auto | libx264 | mpeg4")->capture_default_str();
  sub->add_flag("--print-fps", v->print_fps, "print the window's frame rate at the end");
  sub->add_option("--log-actions", v->log_actions, "write every action of the session (script and user) as a script to FILE, line by line as it is applied");
  sub->add_option("--window-png", v->window_png, "at the end, save the whole window (frame and controls) to this PNG");
  cap->speed = 10;
  // The body opens the window: in the render module (app/gfx/module.cpp).
  sub->callback([v, &run] { run = [v]() { return gfx::module().view(*v); }; });
}

const Registrar registrar{"view", add_view_command};

}  // namespace
}  // namespace animat::app
