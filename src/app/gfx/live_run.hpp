// `animat run --script FILE`: the headless side of the live window (issue 7). The script is
// replayed by the same sim::Session and render::LiveFrames as `animat view --script`, and a
// `screenshot` renders the same frame offscreen (OSMesa or EGL, --gl).
#pragma once
#include <string>

#include "app/capture_cli.hpp"
#include "app/run_options.hpp"

namespace animat::app {

// The picture options a scripted session draws with (size from --size, layers from
// --layers, the capture's GL and video settings for recordings). Validated.
struct LiveRenderSetup {
  render::RenderOptions render;
  render::CaptureOptions record;
};
LiveRenderSetup make_live_render_setup(const CaptureCli& c);

// The layer check of script parsing: render::parse_layers.
void check_layer_name(const std::string& name, const std::string& where);

// Runs `animat run` with a script; returns the exit code (as the plain run does).
int run_scripted(const RunArgs& a, const CaptureCli& cap, const std::string& script_path);

}  // namespace animat::app
