/* Force-included (-include) into Debian's imgui_impl_opengl3.cpp, compiled with
 * IMGUI_IMPL_OPENGL_LOADER_CUSTOM: gives it the declarations and gl* macros of its own imgl3w
 * loader, whose single implementation is in imgui_gl.cpp (see imgui_gl.hpp). */
#pragma once
#include <imgui_impl_opengl3_loader.h>
