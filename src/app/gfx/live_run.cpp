#include "app/gfx/live_run.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

#include "core/errors.hpp"
#include "core/stop.hpp"
#include "core/units.hpp"
#include "render/live.hpp"
#include "sim/session.hpp"

namespace animat::app {

LiveRenderSetup make_live_render_setup(const CaptureCli& c) {
  LiveRenderSetup s;
  render::parse_size(c.size, "--size", s.render.width_px, s.render.height_px);
  s.render.layers = render::parse_layers(c.layers, "--layers");
  s.record.fps = c.fps;
  s.record.speed = c.speed;
  s.record.codec = c.codec;
  if (c.codec != "auto" && c.codec != "libx264" && c.codec != "mpeg4")
    throw InputError("--codec", "unknown codec '" + c.codec + "' (expected auto, libx264 or mpeg4)");
  s.record.width_px = s.render.width_px;
  s.record.height_px = s.render.height_px;
  s.record.gl = render::parse_gl_backend(c.gl, "--gl");
  s.record.video_path = "check.mp4";  // validate() wants an output; the real one comes later
  render::validate(s.record);
  s.record.video_path.clear();
  return s;
}

void check_layer_name(const std::string& name, const std::string& where) { render::parse_layers(name, where); }

int run_scripted(const RunArgs& a, const CaptureCli& cap, const std::string& script_path) {
  // Everything is checked before anything is written.
  RunSetup setup = make_run_setup(a);
  const double sample_s = parse_duration_s(a.sample, "--sample");
  if (!(sample_s > 0)) throw InputError("--sample", "expected a positive duration");
  const LiveRenderSetup live_setup = make_live_render_setup(cap);
  render::CaptureOptions co;
  if (cap.enabled()) {
    co = cap.options();
    co.progress_end_s = setup.rule.max_duration_s;
  }
  sim::Script script = sim::load_script(script_path, check_layer_name);
  const int substeps = static_cast<int>(std::lround(setup.params.run.tick_s / setup.params.run.bg_dt_s));
  sim::check_script(script, setup.scene, setup.params.run.tick_s, substeps, /*headless=*/true);

  sim::Recorder rec(a.out, sample_s, a.channels);
  sim::Simulation simulation(setup.scene, setup.params);
  const std::atomic<bool>& interrupt = stop::flag();  // cmd_run holds the stop scope
  std::unique_ptr<render::Capture> capture;
  if (cap.enabled()) capture = std::make_unique<render::Capture>(co);
  render::SimFrameBuilder video_frames;  // the --video/--frames capture's own, as without a script
  render::LiveFrames live(simulation, live_setup.render, live_setup.record);
  std::unique_ptr<render::StillRenderer> stills;
  sim::SessionHooks hooks;
  live.install(hooks);
  std::unique_ptr<sim::Session> session;
  long screenshots = 0;
  hooks.on_tick = [&] {
    rec.record(simulation);
    live.on_tick();
    if (capture) {
      video_frames.observe(simulation);
      const double t = simulation.state().t_s;
      const long step = simulation.state().tick;
      if (capture->wants(t, step)) capture->add(video_frames.frame(simulation, co.speed), t, step);
    }
  };
  hooks.screenshot = [&](const std::string& path) {
    if (!stills)
      stills = std::make_unique<render::StillRenderer>(live_setup.record.gl, live.options().width_px, live.options().height_px,
                                                       live.options().font_path);
    stills->write(live.frame(session->speed()), live.options(), path);
    ++screenshots;
    std::printf("animat run: screenshot %s at t = %g s\n", path.c_str(), simulation.state().t_s);
  };
  session = std::make_unique<sim::Session>(simulation, std::move(script), hooks, setup.rule);

  const auto t0 = std::chrono::steady_clock::now();
  while (!session->ended()) {
    if (interrupt.load(std::memory_order_relaxed)) {
      session->end(sim::EndCause::Interrupted);
      break;
    }
    session->fire_due();
    if (session->ended()) break;
    if (session->running()) {
      session->advance();
    } else if (!session->action_due()) {
      // Paused with the script finished: nothing can resume a headless run (check_script
      // rules out a later action while paused).
      if (!session->script_done()) throw std::logic_error("scripted run stuck while paused");
      session->end(sim::EndCause::Quit);
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  live.record_stop();
  if (capture) capture->finish();
  capture.reset();
  stills.reset();
  const sim::RunSummary s = session->summary(wall);
  rec.finish(s);
  if (!cap.video.empty()) std::printf("animat run: wrote video %s\n", cap.video.c_str());
  if (!cap.frames.empty()) std::printf("animat run: wrote PNG frames and frames.csv in %s\n", cap.frames.c_str());
  if (!a.map_out.empty()) simulation.save_map(a.map_out);
  std::printf("animat run: %s seed %llu condition %s (script %s, %ld screenshots): %s at t = %.1f s; output in %s/\n",
              s.scene.c_str(), static_cast<unsigned long long>(s.seed), s.condition.c_str(), script_path.c_str(), screenshots,
              sim::end_cause_name(s.cause), s.survival_s, a.out.c_str());
  return s.cause == sim::EndCause::NonFinite ? 1 : 0;
}

}  // namespace animat::app
