// `animat run SCENE`: one headless simulation, as fast as the machine allows, recorded into
// DIR (trace.csv, events.csv, summary.json; see sim/runner.hpp). SIGINT or SIGTERM stops it
// cleanly with complete files up to that moment (exit 130 / 143, core/stop.hpp).
#include <functional>
#include <cstdio>
#include <memory>
#include <string>

#include "app/capture_cli.hpp"
#include "app/commands.hpp"
#include "app/gfx.hpp"
#include "app/run_options.hpp"
#include "core/errors.hpp"
#include "core/stop.hpp"
#include "core/units.hpp"
#include "sim/runner.hpp"
#include "world/scene.hpp"

namespace animat::app {
namespace {


void add_run_command(CLI::App& app, Action& run) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run", "Run one headless simulation of a scene");
  add_run_options(sub, *a);
  sub->add_option("--out", a->out, "output directory")->capture_default_str();
  sub->add_option("--sample", a->sample, "trace sample period (e.g. 0.1s)")->capture_default_str();
  sub->add_flag("--channels", a->channels, "add every dorsal and ventral EP/SNr output and salience (persistence included) to trace.csv");
  sub->add_option("--map-out", a->map_out, "save the topological map here at the end");
  auto cap = std::make_shared<CaptureCli>();
  add_capture_options(sub, *cap, "--every", 10.0);
  add_pacing_options(sub, *cap);
  auto script = std::make_shared<std::string>();
  sub->add_option("--script", *script, "replay a script of live-window actions (README, 'animat view'); screenshots render offscreen");
  sub->callback([a, cap, script, &run] { run = [a, cap, script]() {
    const stop::StopScope stop_scope;  // the finalisation below is not cut by a signal either
    // The script's screenshots and the capture draw: the render module (app/gfx.hpp) does.
    if (!script->empty()) return gfx::module().run_scripted(*a, *cap, *script);
    RunSetup setup = make_run_setup(*a);
    const double sample_s = parse_duration_s(a->sample, "--sample");
    if (!(sample_s > 0)) throw InputError("--sample", "expected a positive duration");
    std::unique_ptr<gfx::RunCapture> capture;
    if (cap->enabled()) capture = gfx::module().run_capture(*cap, setup);  // validated before anything is written
    sim::Recorder rec(a->out, sample_s, a->channels);
    sim::Simulation simulation(setup.scene, setup.params);
    std::function<void(const sim::Simulation&)> on_tick;
    if (capture) {
      capture->start();
      on_tick = [&](const sim::Simulation& sm) { capture->on_tick(sm); };
    }
    const sim::RunSummary s = sim::run_to_end(simulation, setup.rule, &rec, &stop::flag(), on_tick);
    if (capture) capture->finish();
    capture.reset();
    rec.finish(s);
    if (!cap->video.empty()) std::printf("animat run: wrote video %s\n", cap->video.c_str());
    if (!cap->frames.empty()) std::printf("animat run: wrote PNG frames and frames.csv in %s\n", cap->frames.c_str());
    if (!a->map_out.empty()) simulation.save_map(a->map_out);
    std::printf("animat run: %s seed %llu condition %s: %s at t = %.1f s (%.0fx real time); output in %s/%s\n",
                s.scene.c_str(), static_cast<unsigned long long>(s.seed), s.condition.c_str(),
                sim::end_cause_name(s.cause), s.survival_s, s.sim_to_wall, a->out.c_str(),
                unmapped_test_note(setup.scene, setup.params.run, "--map-in, from `animat experiment`'s maps/").c_str());
    return s.cause == sim::EndCause::NonFinite ? 1 : 0;
  }; });
}

const Registrar registrar{"run", add_run_command};

}  // namespace
}  // namespace animat::app
