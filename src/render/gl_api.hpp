// The OpenGL 3.3 core functions the renderer calls, as a table of pointers loaded through the
// context's own GetProcAddress (OSMesaGetProcAddress, eglGetProcAddress, glfwGetProcAddress).
//
// Why not call gl* symbols directly: an OSMesa binary that also links glvnd (libGL/libOpenGL,
// pulled in by EGL or GLFW) can resolve gl* to glvnd's dispatch stubs, which are no-ops without
// a glvnd context, and frames come out blank. Pointers from the context's loader always reach
// the right driver. Include this header instead of any other GL header in renderer code.
#pragma once
#include <GL/glcorearb.h>

#include <string>

#include "render/gl_context.hpp"

namespace animat::render {

#define ANIMAT_GL_FUNCTIONS(X)                                                    \
  X(PFNGLGETSTRINGPROC, GetString)                                                \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                            \
  X(PFNGLGETERRORPROC, GetError)                                                  \
  X(PFNGLVIEWPORTPROC, Viewport)                                                  \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                              \
  X(PFNGLCLEARPROC, Clear)                                                        \
  X(PFNGLENABLEPROC, Enable)                                                      \
  X(PFNGLDISABLEPROC, Disable)                                                    \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                                \
  X(PFNGLBLENDEQUATIONPROC, BlendEquation)                                        \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                            \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                              \
  X(PFNGLFINISHPROC, Finish)                                                      \
  X(PFNGLCREATESHADERPROC, CreateShader)                                          \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                          \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                        \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                            \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                  \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                          \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                        \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                          \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                              \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                            \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                          \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                                \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                        \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                              \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                              \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                                \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                    \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                              \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                    \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                              \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                        \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                              \
  X(PFNGLBUFFERDATAPROC, BufferData)                                              \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                            \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                    \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                              \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                    \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                              \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                    \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                    \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                      \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                                  \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                            \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                                  \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                            \
  X(PFNGLMAPBUFFERRANGEPROC, MapBufferRange)                                      \
  X(PFNGLUNMAPBUFFERPROC, UnmapBuffer)                                            \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)

struct GlApi {
#define ANIMAT_GL_MEMBER(type, name) type name = nullptr;
  ANIMAT_GL_FUNCTIONS(ANIMAT_GL_MEMBER)
#undef ANIMAT_GL_MEMBER
};

// The table of the current context (one GL context per process at a time).
extern GlApi gl;

// Loads every function of the table through `get`; throws std::runtime_error naming the first
// missing function.
void load_gl(GetProcFn get);

}  // namespace animat::render
