// Offscreen OpenGL 3.3 core contexts: OSMesa (default; Mesa before 25.1) or EGL surfaceless
// (EGL_MESA_platform_surfaceless; the path that lasts, since Mesa 25.1 removed OSMesa).
// Both render into the renderer's own framebuffer object, so the rest of the renderer does not
// care which one made the context. A window context (GLFW, issue 7) plugs in the same way:
// make it current, then call load_gl(glfwGetProcAddress).
#pragma once
#include <memory>
#include <string>

namespace animat::render {

using GetProcFn = void* (*)(const char* name);

enum class GlBackend { OSMesa, Egl };

// "osmesa" | "egl"; InputError(where, ...) otherwise.
GlBackend parse_gl_backend(const std::string& name, const std::string& where);
const char* gl_backend_name(GlBackend b);

class GlContext {
 public:
  // Creates the context, makes it current on the calling thread, loads the GL function table
  // and checks that the context is OpenGL >= 3.3 core. Throws InputError("--gl <name>", ...)
  // with a one-line reason when any of that fails.
  static std::unique_ptr<GlContext> create(GlBackend backend);
  virtual ~GlContext() = default;
  virtual GetProcFn get_proc() const = 0;
  virtual void make_current() = 0;
  GlBackend backend() const { return backend_; }
  const std::string& version() const { return version_; }    // GL_VERSION string
  const std::string& renderer() const { return renderer_; }  // GL_RENDERER string

 protected:
  GlBackend backend_ = GlBackend::OSMesa;
  std::string version_, renderer_;
  void check_version();  // fills version_/renderer_, loads the table, throws if < 3.3
};

}  // namespace animat::render
