// OSMesa and EGL surfaceless contexts (see gl_context.hpp). This file includes the platform
// headers and must not call gl* symbols directly: every GL call goes through the pointer table
// loaded from the context's own GetProcAddress (gl_api.hpp explains why).
#include "render/gl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>

#include <cstdio>
#include <vector>

#include "core/errors.hpp"

#if defined(__SANITIZE_ADDRESS__)
// LeakSanitizer: Mesa (llvmpipe, its LLVM JIT, glapi) keeps process-lifetime allocations that
// it never frees. They are not ours; without this every GL test fails the ASan build. Our own
// code stays fully checked. Linked into every binary that creates a context.
extern "C" __attribute__((visibility("default"), used)) const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\nleak:libEGL_mesa.so\nleak:libgallium\nleak:libglapi.so\nleak:libLLVM\n"
         "leak:swrast_dri.so\nleak:libGLdispatch.so\nleak:libEGL.so\n"
         // The live window (animat view): GLFW, Xlib/XCB and Mesa's GLX keep theirs too.
         "leak:libglfw.so\nleak:libX11.so\nleak:libxcb\nleak:libGLX_mesa.so\nleak:libGLX.so\nleak:libGL.so\n";
}
// And keep stderr to our one line on errors (no "Suppressions used" table at exit).
extern "C" __attribute__((visibility("default"), used)) const char* __lsan_default_options() { return "print_suppressions=0"; }
#endif

namespace animat::render {

GlBackend parse_gl_backend(const std::string& name, const std::string& where) {
  if (name == "osmesa") return GlBackend::OSMesa;
  if (name == "egl") return GlBackend::Egl;
  throw InputError(where, "unknown GL backend '" + name + "' (expected osmesa or egl)");
}

const char* gl_backend_name(GlBackend b) { return b == GlBackend::OSMesa ? "osmesa" : "egl"; }

namespace {

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    backend_ = GlBackend::OSMesa;
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw InputError("--gl osmesa", "OSMesaCreateContextAttribs failed: no OpenGL 3.3 core context (try --gl egl)");
    make_current();
    check_version();
  }
  ~OsmesaContext() override {
    if (ctx_) {
      OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);  // releases the framebuffer it made
      OSMesaDestroyContext(ctx_);
    }
  }
  GetProcFn get_proc() const override {
    return [](const char* name) -> void* { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); };
  }
  void make_current() override {
    // The default framebuffer is a token 16x16 buffer: the renderer draws into its own FBO.
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 16, 16))
      throw InputError("--gl osmesa", "OSMesaMakeCurrent failed");
  }

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> buffer_ = std::vector<unsigned char>(16 * 16 * 4);
};

class EglContext final : public GlContext {
 public:
  EglContext() {
    backend_ = GlBackend::Egl;
    const std::string where = "--gl egl";
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_display) throw InputError(where, "EGL has no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)");
    dpy_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint maj = 0, min = 0;
    if (dpy_ == EGL_NO_DISPLAY || !eglInitialize(dpy_, &maj, &min))
      throw InputError(where, "no EGL surfaceless display (EGL_MESA_platform_surfaceless); try --gl osmesa");
    initialised_ = true;
    if (!eglBindAPI(EGL_OPENGL_API)) throw InputError(where, "eglBindAPI(EGL_OPENGL_API) failed");
    const EGLint cfg_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                  EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_NONE};
    EGLConfig cfg = nullptr;
    EGLint n = 0;
    if (!eglChooseConfig(dpy_, cfg_attribs, &cfg, 1, &n) || n < 1)
      throw InputError(where, "no EGL config with desktop OpenGL and 8-bit RGBA");
    const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    ctx_ = eglCreateContext(dpy_, cfg, EGL_NO_CONTEXT, ctx_attribs);
    if (ctx_ == EGL_NO_CONTEXT) throw InputError(where, "eglCreateContext failed: no OpenGL 3.3 core context");
    make_current();
    check_version();
  }
  ~EglContext() override {
    if (initialised_) {
      eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (ctx_ != EGL_NO_CONTEXT) eglDestroyContext(dpy_, ctx_);
#if !defined(__SANITIZE_ADDRESS__)
      // Under ASan the display is left to process exit: eglTerminate unloads Mesa's driver,
      // and LeakSanitizer can then no longer attribute (and suppress) the driver's own
      // process-lifetime allocations, which it reports from an "unknown module".
      eglTerminate(dpy_);
#endif
    }
  }
  GetProcFn get_proc() const override {
    return [](const char* name) -> void* { return reinterpret_cast<void*>(eglGetProcAddress(name)); };
  }
  void make_current() override {
    if (!eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_))
      throw InputError("--gl egl", "eglMakeCurrent without a surface failed (EGL_KHR_surfaceless_context)");
  }

 private:
  EGLDisplay dpy_ = EGL_NO_DISPLAY;
  EGLContext ctx_ = EGL_NO_CONTEXT;
  bool initialised_ = false;
};

}  // namespace

std::unique_ptr<GlContext> GlContext::create(GlBackend backend) {
  if (backend == GlBackend::OSMesa) return std::make_unique<OsmesaContext>();
  return std::make_unique<EglContext>();
}

}  // namespace animat::render
