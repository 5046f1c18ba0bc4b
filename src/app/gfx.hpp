// The render stack behind a module: everything that draws (render/: OpenGL through OSMesa or
// EGL, FFmpeg, GLFW, Dear ImGui, PNG) and the report's figures (report/: Cairo) is built into
// animat_gfx.so beside the `animat` executable, and loaded with dlopen by the commands that
// draw, on their first need of it. `animat` itself links the model alone: its start-up was
// mostly the loading of those ~150 shared libraries (0.1 s of CPU and 80 MB of RSS, README
// "Speed"), more than 300 s of `animat bg` take to compute. The module finds the model's
// functions in the executable (linked whole and with its symbols exported), so the two share
// one copy of every function and every global (the stop flag of core/stop.hpp included).
//
// Which commands load it: `render` and `view` always; `run` and `bg` with --video or --frames;
// `run --script` (its screenshots and frames); `reproduce` (its figures). Everything else runs
// without it. A module missing or unloadable is one line on stderr and exit 1.
#pragma once
#include <memory>
#include <string>

#include "app/capture_cli.hpp"
#include "app/run_options.hpp"
#include "bg/readout.hpp"
#include "bg/trace.hpp"

namespace animat::report {
struct ReportInput;
}

namespace animat::app::gfx {

// `animat render`'s options (app/cmd_render.cpp parses them; the module checks and draws).
struct RenderArgs {
  std::string scene, out, at = "0", size = "1280x720", gl = "osmesa", layers = "all", phase = "test", condition = "A", map_in;
  std::string seed;  // parse_seed (app/run_options.hpp)
  bool protocol_map = false;
};

// `animat view`'s options beside the run's.
struct ViewArgs {
  RunArgs run;
  CaptureCli cap;
  std::string script, window_png, log_actions;
  bool print_fps = false;
};

// The --video/--frames capture of `animat run`: made (its options checked, the pacing's first
// pass run) before anything is written; start() opens the outputs, on_tick() after every tick.
class RunCapture {
 public:
  virtual ~RunCapture() = default;
  virtual void start() = 0;
  virtual void on_tick(const sim::Simulation& sim) = 0;
  virtual void finish() = 0;
};

// The --video/--frames capture of `animat bg`: observe() sees every step (bg::TraceStep).
class BgCapture {
 public:
  virtual ~BgCapture() = default;
  virtual void observe(const bg::TraceStep& ts) = 0;
  virtual void finish() = 0;
  virtual long video_frames() const = 0;
  virtual long png_frames() const = 0;
  virtual std::string codec_name() const = 0;
};

// The module's entry points (the table animat_gfx.so exports as `animat_gfx_module`).
struct Module {
  int (*render)(const RenderArgs& a);
  int (*view)(const ViewArgs& a);
  int (*run_scripted)(const RunArgs& a, const CaptureCli& cap, const std::string& script_path);
  std::unique_ptr<RunCapture> (*run_capture)(const CaptureCli& cap, const RunSetup& setup);
  std::unique_ptr<BgCapture> (*bg_capture)(const CaptureCli& cap, double duration_s, const bg::ReadoutParams& readout);
  void (*write_report)(const std::string& out_dir, const report::ReportInput& in);
};

// Loads animat_gfx.so (beside /proc/self/exe) on the first call; std::runtime_error with
// dlerror()'s line (which names the file) if it cannot.
const Module& module();

}  // namespace animat::app::gfx
