// The entry points of animat_gfx.so (app/gfx.hpp): the commands' bodies that draw.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/gfx.hpp"
#include "app/gfx/live_run.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/stop.hpp"
#include "core/units.hpp"
#include "render/bg_frame.hpp"
#include "render/capture.hpp"
#include "render/live_view.hpp"
#include "render/sim_frame.hpp"
#include "render/world_frame.hpp"
#include "report/report.hpp"
#include "sim/experiment.hpp"
#include "sim/script.hpp"
#include "sim/simulation.hpp"
#include "world/scene.hpp"
#include "world/world.hpp"

namespace animat::app::gfx {

namespace {

// `animat render` (app/cmd_render.cpp): one still frame of the simulation at --at.
int render_command(const RenderArgs& a) {
  // Every option is checked before anything is built or written.
  check_png_file(a.out, "--out");
  render::RenderOptions o;
  render::parse_size(a.size, "--size", o.width_px, o.height_px);
  o.layers = render::parse_layers(a.layers, "--layers");
  const render::GlBackend gl = render::parse_gl_backend(a.gl, "--gl");
  const double at_s = parse_duration_s(a.at, "--at");
  const world::Phase phase = parse_phase(a.phase);
  const sim::Condition condition = parse_condition(a.condition);
  if (!a.map_in.empty() && !std::filesystem::is_regular_file(a.map_in))
    throw InputError(a.map_in, "--map-in: no such map file");
  const world::Scene scene = world::load_scene(a.scene);
  if (a.protocol_map && !(scene.protocol.mapping_duration_s > 0))
    throw InputError("--protocol-map", "scene " + scene.name + " has no mapping phase (protocol.mapping_duration_s)");
  // The frame of the simulation at T: the animat has moved, explored and mapped until then,
  // exactly as `animat run` would with the same seed, condition and map.
  sim::SimParams sp;
  sp.run.phase = phase;
  sp.run.condition = condition;
  sp.run.seed = scene.seed;
  if (!a.seed.empty()) sp.run.seed = parse_seed(a.seed);
  sp.run.map_in = a.map_in;
  // The experiment's own mapping run (sim::run_mapping), into a temporary map file.
  struct TempMap {
    std::string path;
    ~TempMap() {
      std::error_code ec;
      if (!path.empty()) std::filesystem::remove(path, ec);
    }
  } temp_map;
  if (a.protocol_map) {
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
  render::write_still(s, o, gl, a.out);
  std::printf("animat render: wrote %s (%s at t = %g s, %dx%d)%s\n", a.out.c_str(), scene.name.c_str(), simulation.state().t_s,
              o.width_px, o.height_px, unmapped_test_note(scene, sp.run, "--protocol-map or --map-in").c_str());
  return 0;
}

// `animat view` (app/cmd_view.cpp): the live window.
int view_command(const ViewArgs& a) {
  // Everything is checked before the window opens.
  if (!a.window_png.empty()) check_png_file(a.window_png, "--window-png");
  if (!a.log_actions.empty()) check_output_file(a.log_actions, "--log-actions");
  RunSetup setup = make_run_setup(a.run);
  const LiveRenderSetup live = make_live_render_setup(a.cap);
  sim::Script s;
  if (!a.script.empty()) {
    s = sim::load_script(a.script, check_layer_name);
    const int substeps = static_cast<int>(std::lround(setup.params.run.tick_s / setup.params.run.bg_dt_s));
    sim::check_script(s, setup.scene, setup.params.run.tick_s, substeps, /*headless=*/false);
  }
  render::ViewOptions vo;
  vo.render = live.render;
  vo.record = live.record;
  vo.print_fps = a.print_fps;
  vo.window_png = a.window_png;
  vo.log_actions = a.log_actions;
  vo.title = "animat view - " + setup.scene.name;
  sim::Simulation simulation(setup.scene, setup.params);
  const sim::RunSummary r = render::run_view(simulation, std::move(s), setup.rule, vo);
  std::printf("animat view: %s seed %llu condition %s: %s at t = %.1f s\n", r.scene.c_str(), static_cast<unsigned long long>(r.seed),
              r.condition.c_str(), sim::end_cause_name(r.cause), r.survival_s);
  return r.cause == sim::EndCause::NonFinite ? 1 : 0;
}

// `animat run --video/--frames`: every tick's frame state, the frames the capture wants.
class RunCaptureImpl final : public RunCapture {
 public:
  RunCaptureImpl(const CaptureCli& cap, const RunSetup& setup) : co_(cap.options()) {  // checked before anything is written
    co_.progress_end_s = setup.rule.max_duration_s;
    add_pacing(co_, cap, setup.scene, setup.params, setup.rule.max_duration_s);
  }
  void start() override { capture_ = std::make_unique<render::Capture>(co_); }
  void on_tick(const sim::Simulation& sm) override {
    frames_.observe(sm);
    const double t = sm.state().t_s;
    const long step = sm.state().tick;
    if (capture_->wants(t, step)) capture_->add(frames_.frame(sm, co_.speed), t, step);
  }
  void finish() override {
    if (capture_) capture_->finish();
    capture_.reset();
  }

 private:
  render::CaptureOptions co_;
  render::SimFrameBuilder frames_;
  std::unique_ptr<render::Capture> capture_;
};

// `animat bg --video/--frames`: the dorsal bars and the ventral polar panel of the steps wanted.
class BgCaptureImpl final : public BgCapture {
 public:
  BgCaptureImpl(const CaptureCli& cap, double duration_s, const bg::ReadoutParams& readout) : readout_(readout) {
    render::CaptureOptions co = cap.options();
    co.progress_end_s = duration_s;
    speed_ = co.speed;
    capture_ = std::make_unique<render::Capture>(co);
  }
  void observe(const bg::TraceStep& ts) override {
    if (!capture_->wants(ts.t_s, ts.step)) return;
    render::FrameState fs;
    if (ts.dorsal) fs.dorsal = render::dorsal_view(*ts.dorsal, *ts.dorsal_salience, readout_.dorsal_threshold);
    if (ts.ventral) fs.ventral = render::ventral_view(*ts.ventral, *ts.ventral_salience, readout_.ventral_threshold);
    fs.overlay.t_s = ts.t_s;
    fs.overlay.speed_factor = speed_;
    if (ts.dorsal && fs.dorsal.selected >= 0) fs.overlay.selected_act = "channel " + std::to_string(fs.dorsal.selected);
    fs.overlay.heading_rad = fs.ventral.heading_rad;
    capture_->add(fs, ts.t_s, ts.step);
  }
  void finish() override { capture_->finish(); }
  long video_frames() const override { return capture_->video_frames(); }
  long png_frames() const override { return capture_->png_frames(); }
  std::string codec_name() const override { return capture_->codec_name(); }

 private:
  bg::ReadoutParams readout_;
  double speed_ = 0;
  std::unique_ptr<render::Capture> capture_;
};

std::unique_ptr<RunCapture> make_run_capture(const CaptureCli& cap, const RunSetup& setup) {
  return std::make_unique<RunCaptureImpl>(cap, setup);
}

std::unique_ptr<BgCapture> make_bg_capture(const CaptureCli& cap, double duration_s, const bg::ReadoutParams& readout) {
  return std::make_unique<BgCaptureImpl>(cap, duration_s, readout);
}

}  // namespace

}  // namespace animat::app::gfx

// What app/gfx.cpp looks up with dlsym.
extern "C" __attribute__((visibility("default"))) const animat::app::gfx::Module animat_gfx_module = {
    animat::app::gfx::render_command, animat::app::gfx::view_command, animat::app::run_scripted,
    animat::app::gfx::make_run_capture, animat::app::gfx::make_bg_capture, animat::report::write_report,
};
