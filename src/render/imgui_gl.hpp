// Dear ImGui's OpenGL3 backend, driven through our GL loader.
//
// Debian's prebuilt backend in libimgui.a loads GL through imgl3wInit(), i.e. dlopen("libGL.so.1")
// + glXGetProcAddress: glvnd stubs that do nothing on an OSMesa context (blank overlay). We compile
// the backend source Debian ships (/usr/share/doc/libimgui-dev/examples/backends/
// imgui_impl_opengl3.cpp) into this library with IMGUI_IMPL_OPENGL_LOADER_CUSTOM, keep its
// imgl3w pointer table (imgui_gl.cpp holds the one implementation) and fill that table from the
// current context's own GetProcAddress.
#pragma once
#include "render/gl_context.hpp"

struct ImDrawData;

namespace animat::render {

// Loads the backend's GL table through `get_proc` and initialises the backend for GLSL 330 on
// the current ImGui context. False if the loader or the backend fails.
bool imgui_gl_init(GetProcFn get_proc);
void imgui_gl_shutdown();
void imgui_gl_new_frame();
void imgui_gl_render(ImDrawData* data);

}  // namespace animat::render
