// The capture options shared by every subcommand that simulates (issue 6):
//   --video FILE.mp4 [--fps 30] [--speed S] [--size 1280x720] [--codec auto|libx264|mpeg4]
//   --frames DIR [--from T --to T] [--every-step | <every-option> K]
//   [--gl osmesa|egl] [--layers LIST]
// `animat bg` already has --every (CSV rows), so the frame-step option's name is a parameter.
#pragma once
#include <CLI/CLI.hpp>
#include <limits>
#include <optional>
#include <string>

#include "render/capture.hpp"

namespace animat::app {

struct CaptureCli {
  std::string video, frames, size = "1280x720", gl = "osmesa", layers = "all", codec = "auto";
  double fps = 30, speed = 10, from = 0, to = std::numeric_limits<double>::infinity();
  std::optional<long> every;
  bool every_step = false;
  std::string every_name;

  bool enabled() const { return !video.empty() || !frames.empty(); }
  // Validated options (InputError naming the option otherwise).
  render::CaptureOptions options() const;
};

void add_capture_options(CLI::App* sub, CaptureCli& c, const std::string& every_name, double default_speed);

}  // namespace animat::app
