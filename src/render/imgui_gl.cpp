// See imgui_gl.hpp. This is the one translation unit with the imgl3w implementation.
#include "render/imgui_gl.hpp"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#define IMGL3W_IMPL
#include <imgui_impl_opengl3_loader.h>

namespace animat::render {

namespace {
GetProcFn g_get_proc = nullptr;
GL3WglProc proc_thunk(const char* name) { return reinterpret_cast<GL3WglProc>(g_get_proc(name)); }
}  // namespace

bool imgui_gl_init(GetProcFn get_proc) {
  g_get_proc = get_proc;
  if (imgl3wInit2(proc_thunk) != GL3W_OK) return false;
  return ImGui_ImplOpenGL3_Init("#version 330 core");
}

void imgui_gl_shutdown() { ImGui_ImplOpenGL3_Shutdown(); }
void imgui_gl_new_frame() { ImGui_ImplOpenGL3_NewFrame(); }
void imgui_gl_render(ImDrawData* data) { ImGui_ImplOpenGL3_RenderDrawData(data); }

}  // namespace animat::render
