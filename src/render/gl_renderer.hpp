// Step 2 of rendering: the GL 3.3 core backend (MuJoCo mjr_render; Box2D samples draw.c).
//
// A DrawList is drawn into an offscreen framebuffer object: all primitives go into one vertex
// buffer, grouped by kind (rects, sectors, circles, lines) and sorted by z inside each kind;
// each kind has its own program (shaders/shape.vert + shaders/<kind>.frag) and is drawn as one
// contiguous range per z level, so z decides the order across kinds. Text items (labels, the
// overlay, the legend, the caption) are drawn last with Dear ImGui's font atlas, one font per
// size (the OpenGL3 backend Debian ships, compiled into this library with our loader).
// read_rgba() returns the picture top row first.
//
// Requires a current context (GlContext or a window) whose functions are loaded (load_gl).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "render/draw_list.hpp"
#include "render/gl_context.hpp"

struct ImGuiContext;
struct ImFont;

namespace animat::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // top row first, 4 bytes per pixel
  const std::uint8_t* pixel(int x, int y) const { return rgba.data() + (static_cast<size_t>(y) * width + x) * 4; }
};

struct ShaderLog {
  std::string program;     // "rect", "line", "circle", "sector"
  bool ok = false;         // compiled and linked
  std::string log;         // compiler and linker info logs (empty when the driver says nothing)
};

// Compiles and links every program of the renderer on the current context and returns the
// logs (does not throw on failure: tests inspect the logs).
std::vector<ShaderLog> compile_all_programs();

class GlRenderer {
 public:
  // `get_proc` of the current context is used to load ImGui's OpenGL3 backend. Throws
  // std::runtime_error with the shader log if a program does not compile or link.
  GlRenderer(int width_px, int height_px, GetProcFn get_proc, const std::string& font_path);
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  unsigned framebuffer() const { return fbo_; }  // the offscreen FBO the frame is drawn into

  // Draws the list into the framebuffer (`state` is kept for callers; the list holds everything).
  void draw(const DrawList& d, const FrameState& state);
  // Copies the framebuffer into `dst` (width*height*4 bytes, top row first).
  void read_rgba(std::uint8_t* dst);
  // build_draw_list + draw + read_rgba.
  Image render(const FrameState& state, const RenderOptions& o);
  // Where a text item lands, measured with the font it is drawn with.
  Box text_box(const TextItem& t) const;
  // Every text that leaves its panel (TextItem::panel; the frame when empty), described.
  std::vector<std::string> text_overflows(const DrawList& d) const;

 private:
  struct Program {
    unsigned id = 0;
    int viewport_loc = -1;
  };
  int width_, height_;
  unsigned fbo_ = 0, color_rb_ = 0, vao_ = 0, vbo_ = 0;
  Program programs_[4];
  ImGuiContext* imgui_ = nullptr;
  std::vector<std::pair<float, ImFont*>> fonts_;  // pixel size, atlas font
  ImFont* font_for(float px) const;
  std::vector<float> vertices_;
  std::vector<std::uint8_t> row_;  // flip workspace
  void draw_text(const DrawList& d);
};

}  // namespace animat::render
