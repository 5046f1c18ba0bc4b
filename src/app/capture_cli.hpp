// The capture options shared by every subcommand that simulates (issue 6):
//   --video FILE.mp4 [--fps 30] [--speed S] [--size 1280x720] [--codec auto|libx264|mpeg4]
//   --frames DIR [--from T --to T] [--every-step | <every-option> K]
//   [--gl osmesa|egl] [--layers LIST]
//   [--slowmo SPEED [--slowmo-on KINDS] [--slowmo-window S]] [--caption-s-per-word S]
// (--from/--to bound the video too.)
// `animat bg` already has --every (CSV rows), so the frame-step option's name is a parameter.
#pragma once
#include <CLI/CLI.hpp>
#include <limits>
#include <optional>
#include <string>

#include "render/capture.hpp"
#include "sim/simulation.hpp"
#include "world/scene.hpp"

namespace animat::app {

struct CaptureCli {
  std::string video, frames, size = "1280x720", gl = "osmesa", layers = "all", codec = "auto";
  double fps = 30, speed = 10, from = 0, to = std::numeric_limits<double>::infinity();
  std::optional<long> every;
  bool every_step = false;
  std::string every_name;
  // Pacing (render/pacing.hpp): slow motion around events, reading time for captions.
  double slowmo = 0, slowmo_window = 5, caption_s_per_word = 0.3;
  std::string slowmo_on = "select,reload";

  bool enabled() const { return !video.empty() || !frames.empty(); }
  // Validated options (InputError naming the option otherwise). In the render module
  // (app/gfx/capture_setup.cpp, app/gfx.hpp), as add_pacing is.
  render::CaptureOptions options() const;
};

void add_capture_options(CLI::App* sub, CaptureCli& c, const std::string& every_name, double default_speed);
// --slowmo, --slowmo-on, --slowmo-window, --caption-s-per-word (commands that simulate a scene).
void add_pacing_options(CLI::App* sub, CaptureCli& c);

// With a video of a scene: sets o.pacing from a first pass over the same run (its events and
// caption times, to the end of the video window or max_duration_s), when --slowmo is given or
// the scene has captions. Options are checked first (InputError naming the option).
void add_pacing(render::CaptureOptions& o, const CaptureCli& c, const world::Scene& scene, const sim::SimParams& params,
                double max_duration_s);

}  // namespace animat::app
