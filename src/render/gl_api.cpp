#include "render/gl_api.hpp"

#include <stdexcept>

#include "core/errors.hpp"

namespace animat::render {

GlApi gl;

void load_gl(GetProcFn get) {
  GlApi t;
#define ANIMAT_GL_LOAD(type, name)                                                      \
  t.name = reinterpret_cast<type>(get("gl" #name));                                     \
  if (!t.name) throw std::runtime_error("OpenGL function gl" #name " is not available");
  ANIMAT_GL_FUNCTIONS(ANIMAT_GL_LOAD)
#undef ANIMAT_GL_LOAD
  gl = t;
}

// In this file rather than gl_context.cpp: the platform headers there bring GL/gl.h, which
// clashes with GL/glcorearb.h.
void GlContext::check_version() {
  const std::string where = std::string("--gl ") + gl_backend_name(backend_);
  try {
    load_gl(get_proc());
  } catch (const std::exception& e) {
    throw InputError(where, e.what());
  }
  const auto* v = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
  const auto* r = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
  version_ = v ? v : "";
  renderer_ = r ? r : "";
  GLint major = 0, minor = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33)
    throw InputError(where, "OpenGL 3.3 core is required, the context gives '" + version_ + "' (" + renderer_ + ")");
}

}  // namespace animat::render
