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
  // Not imgl3wInit2(): Debian's 1.86 loader declares `ptr[53]` for its 54 functions, and its
  // load_procs() writes ptr[53] (inside the union, but out of the array's bounds: UBSan stops
  // there). We fill the same 54 slots through the struct view of the union instead.
  static_assert(sizeof(imgl3wProcs.gl) == ARRAY_SIZE(proc_names) * sizeof(GL3WglProc));
  auto* slots = reinterpret_cast<GL3WglProc*>(&imgl3wProcs.gl);
  for (size_t i = 0; i < ARRAY_SIZE(proc_names); ++i) slots[i] = proc_thunk(proc_names[i]);
  if (parse_version() != GL3W_OK) return false;
  return ImGui_ImplOpenGL3_Init("#version 330 core");
}

void imgui_gl_shutdown() { ImGui_ImplOpenGL3_Shutdown(); }
void imgui_gl_new_frame() { ImGui_ImplOpenGL3_NewFrame(); }
void imgui_gl_render(ImDrawData* data) { ImGui_ImplOpenGL3_RenderDrawData(data); }

}  // namespace animat::render
