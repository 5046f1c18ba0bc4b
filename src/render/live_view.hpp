// The live window of `animat view` (issue 7): a GLFW window with an OpenGL 3.3 core context
// that draws exactly what capture draws, with Dear ImGui controls docked in a column left of
// the frame (never over it).
//
// One frame of the window:
//   session actions due  ->  ticks paced by the speed (real time x speed; "max" and jumps:
//   as many as fit in 1/30 s of wall time)  ->  FrameState (LiveFrames)  ->  GlRenderer into
//   its offscreen FBO (the very code of `animat run --video`)  ->  blit to the window  ->
//   the controls (a second ImGui context, GLFW input, the same OpenGL3 backend)  ->  swap.
// Screenshots and recordings read the FBO, so they never contain the controls, and they equal
// the headless frames of the same session (same renderer, same llvmpipe under Xvfb).
//
// GL: the renderer's functions are loaded through glfwGetProcAddress (gl_api.hpp), so the
// window never goes through glvnd's dispatch stubs by accident; GLFW itself dlopens libGL.
#pragma once
#include <string>

#include "render/capture.hpp"
#include "sim/runner.hpp"
#include "sim/script.hpp"
#include "sim/simulation.hpp"

namespace animat::render {

struct ViewOptions {
  RenderOptions render;     // frame size (the window opens this wide plus the controls column), layers, font
  CaptureOptions record;    // recordings: fps, speed, codec (the context is the window's)
  bool print_fps = false;   // print frames, wall time and frames per second at the end
  std::string title;
  std::string window_png;   // non-empty: the last window frame, controls included, to this PNG
  std::string log_actions;  // non-empty: every action applied (script and user) as a script
};

// Opens the window and runs the session until the script or the user quits, the window is
// closed or the stop rule ends the run. Without a display (no DISPLAY, or glfwInit fails) it
// throws InputError("animat view", one line pointing at `animat run --video`).
sim::RunSummary run_view(sim::Simulation& sim, sim::Script script, const sim::StopRule& rule, const ViewOptions& o);

}  // namespace animat::render
