// GL backend (see gl_renderer.hpp). Sections: programs, vertex generation, renderer.
#include "render/gl_renderer.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "render/gl_api.hpp"
#include "render/imgui_gl.hpp"
#include "render/shaders.hpp"

namespace animat::render {

namespace {

constexpr const char* kProgramNames[4] = {"rect", "sector", "circle", "line"};  // draw order within a z level

struct Vertex {
  float x, y;        // pixels
  float lx, ly;      // primitive-local coordinates
  float p[4];        // primitive parameters
  std::uint8_t c[4]; // colour
};
static_assert(sizeof(Vertex) == 36);

// ---- programs -------------------------------------------------------------------------------
unsigned compile(GLenum type, const std::string& name, std::string& log, bool& ok) {
  const std::string& src = shader_source(name);
  const GLuint s = gl.CreateShader(type);
  const char* text = src.c_str();
  gl.ShaderSource(s, 1, &text, nullptr);
  gl.CompileShader(s);
  GLint status = 0, len = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &status);
  gl.GetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
  if (len > 1) {
    std::string l(static_cast<size_t>(len), '\0');
    gl.GetShaderInfoLog(s, len, nullptr, l.data());
    l.resize(std::strlen(l.c_str()));
    log += name + ": " + l;
  }
  ok = ok && status == GL_TRUE;
  return s;
}

ShaderLog build_program(const std::string& kind, unsigned& id) {
  ShaderLog r{kind, true, {}};
  const GLuint vs = compile(GL_VERTEX_SHADER, "shape.vert", r.log, r.ok);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, kind + ".frag", r.log, r.ok);
  id = gl.CreateProgram();
  gl.AttachShader(id, vs);
  gl.AttachShader(id, fs);
  gl.LinkProgram(id);
  GLint status = 0, len = 0;
  gl.GetProgramiv(id, GL_LINK_STATUS, &status);
  gl.GetProgramiv(id, GL_INFO_LOG_LENGTH, &len);
  if (len > 1) {
    std::string l(static_cast<size_t>(len), '\0');
    gl.GetProgramInfoLog(id, len, nullptr, l.data());
    l.resize(std::strlen(l.c_str()));
    r.log += "link: " + l;
  }
  r.ok = r.ok && status == GL_TRUE;
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  return r;
}

// ---- vertex generation: 6 vertices (two triangles) per primitive ---------------------------
void quad(std::vector<Vertex>& out, const P2 corner[4], const P2 local[4], const float p[4], Color c) {
  static constexpr int order[6] = {0, 1, 2, 0, 2, 3};
  for (int i : order) out.push_back({corner[i].x, corner[i].y, local[i].x, local[i].y, {p[0], p[1], p[2], p[3]}, {c.r, c.g, c.b, c.a}});
}

void emit(std::vector<Vertex>& out, const RectItem& r) {
  const P2 corner[4] = {{r.min.x, r.min.y}, {r.max.x, r.min.y}, {r.max.x, r.max.y}, {r.min.x, r.max.y}};
  const P2 local[4] = {};
  const float p[4] = {};
  quad(out, corner, local, p, r.color);
}

void emit(std::vector<Vertex>& out, const LineItem& l) {
  float dx = l.b.x - l.a.x, dy = l.b.y - l.a.y;
  const float len = std::hypot(dx, dy);
  if (len > 1e-6f) {
    dx /= len;
    dy /= len;
  } else {
    dx = 1;
    dy = 0;
  }
  const float nx = -dy, ny = dx;
  const float hl = len / 2, hw = l.width_px / 2, ext = hw + 1.0f;
  const P2 m{(l.a.x + l.b.x) / 2, (l.a.y + l.b.y) / 2};
  const float u = hl + ext;
  const float su[4] = {-u, u, u, -u}, sv[4] = {-ext, -ext, ext, ext};
  P2 corner[4], local[4];
  for (int i = 0; i < 4; ++i) {
    corner[i] = {m.x + dx * su[i] + nx * sv[i], m.y + dy * su[i] + ny * sv[i]};
    local[i] = {su[i], sv[i]};
  }
  const float p[4] = {hl, hw, 0, 0};
  quad(out, corner, local, p, l.color);
}

void emit(std::vector<Vertex>& out, const CircleItem& c) {
  const float e = c.r_outer_px + 1.0f;
  const float sx[4] = {-e, e, e, -e}, sy[4] = {-e, -e, e, e};
  P2 corner[4], local[4];
  for (int i = 0; i < 4; ++i) {
    corner[i] = {c.centre.x + sx[i], c.centre.y + sy[i]};
    local[i] = {sx[i], sy[i]};
  }
  const float p[4] = {c.r_outer_px, c.r_inner_px, 0, 0};
  quad(out, corner, local, p, c.color);
}

void emit(std::vector<Vertex>& out, const SectorItem& s) {
  // Tight bounding box: the four corner points plus the outer radius at every axis direction
  // inside [a0, a1]; a full-ring box would shade ~36 times the needed area in a polar panel.
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  auto add = [&](double a, float r) {
    const float x = static_cast<float>(r * std::cos(a)), y = static_cast<float>(r * std::sin(a));
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  };
  for (float r : {s.r_inner_px, s.r_outer_px}) {
    add(s.a0_rad, r);
    add(s.a1_rad, r);
  }
  const double q = std::numbers::pi / 2;
  for (double a = std::ceil(s.a0_rad / q) * q; a <= s.a1_rad; a += q) add(a, s.r_outer_px);
  x0 -= 1, y0 -= 1, x1 += 1, y1 += 1;
  const P2 local[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  P2 corner[4];
  for (int i = 0; i < 4; ++i) corner[i] = {s.centre.x + local[i].x, s.centre.y + local[i].y};
  const float p[4] = {s.r_inner_px, s.r_outer_px, s.a0_rad, s.a1_rad};
  quad(out, corner, local, p, s.color);
}

// Appends the items of one kind sorted by z (stable) and records each z level's range.
template <class Item>
void emit_kind(std::vector<Vertex>& out, const std::vector<Item>& items, int first_of_level[kZCount + 1]) {
  std::vector<const Item*> sorted;
  sorted.reserve(items.size());
  for (const Item& it : items) sorted.push_back(&it);
  std::stable_sort(sorted.begin(), sorted.end(), [](const Item* a, const Item* b) { return a->z < b->z; });
  size_t k = 0;
  for (int z = 0; z < kZCount; ++z) {
    first_of_level[z] = static_cast<int>(out.size());
    while (k < sorted.size() && sorted[k]->z <= z) emit(out, *sorted[k++]);
  }
  // Items with z >= kZCount (a programming error) go into the last level.
  while (k < sorted.size()) emit(out, *sorted[k++]);
  first_of_level[kZCount] = static_cast<int>(out.size());
}

}  // namespace

std::vector<ShaderLog> compile_all_programs() {
  std::vector<ShaderLog> logs;
  for (const char* kind : kProgramNames) {
    unsigned id = 0;
    logs.push_back(build_program(kind, id));
    gl.DeleteProgram(id);
  }
  return logs;
}

// ---- renderer -------------------------------------------------------------------------------
GlRenderer::GlRenderer(int width_px, int height_px, GetProcFn get_proc, const std::string& font_path)
    : width_(width_px), height_(height_px) {
  if (width_ <= 0 || height_ <= 0) throw std::invalid_argument("GlRenderer: size must be positive");
  for (int i = 0; i < 4; ++i) {
    const ShaderLog log = build_program(kProgramNames[i], programs_[i].id);
    if (!log.ok) throw std::runtime_error("shader program '" + log.program + "' failed: " + log.log);
    programs_[i].viewport_loc = gl.GetUniformLocation(programs_[i].id, "u_viewport");
  }
  gl.GenFramebuffers(1, &fbo_);
  gl.GenRenderbuffers(1, &color_rb_);
  gl.BindRenderbuffer(GL_RENDERBUFFER, color_rb_);
  gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_);
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("offscreen framebuffer " + std::to_string(width_) + "x" + std::to_string(height_) + " is incomplete");
  gl.GenVertexArrays(1, &vao_);
  gl.GenBuffers(1, &vbo_);
  gl.BindVertexArray(vao_);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl.EnableVertexAttribArray(0);
  gl.EnableVertexAttribArray(1);
  gl.EnableVertexAttribArray(2);
  gl.EnableVertexAttribArray(3);
  gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, x)));
  gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, lx)));
  gl.VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, p)));
  gl.VertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, c)));
  gl.BindVertexArray(0);

  // Dear ImGui: its own context per renderer, no ini file, fixed display size.
  IMGUI_CHECKVERSION();
  ImGuiContext* previous = ImGui::GetCurrentContext();
  imgui_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
  const float scale = static_cast<float>(height_) / 720.0f;
  // One atlas font per text size the draw list uses (nominal 11..16 at 720 px, scaled, never
  // below kMinTextPx), so that no text is a scaled bitmap of another size.
  std::error_code ec;
  const bool ttf = !font_path.empty() && std::filesystem::is_regular_file(font_path, ec);
  for (float nominal : {11.0f, 12.0f, 13.0f, 14.0f, 15.0f, 16.0f}) {
    const float px = std::max(kMinTextPx, std::round(nominal * scale));
    if (std::any_of(fonts_.begin(), fonts_.end(), [&](const auto& f) { return f.first == px; })) continue;
    ImFont* f = nullptr;
    if (ttf) f = io.Fonts->AddFontFromFileTTF(font_path.c_str(), px);
    if (!f) {
      ImFontConfig cfg;
      cfg.SizePixels = px;
      f = io.Fonts->AddFontDefault(&cfg);
    }
    fonts_.emplace_back(px, f);
  }
  io.Fonts->Build();  // glyph metrics now: text_box() may measure before the first frame
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 0;
  ImGui::GetStyle().ScaleAllSizes(std::max(0.5f, scale));
  if (!imgui_gl_init(get_proc)) {
    ImGui::DestroyContext(imgui_);
    ImGui::SetCurrentContext(previous);
    throw std::runtime_error("Dear ImGui OpenGL3 backend failed to initialise");
  }
  ImGui::SetCurrentContext(previous);
}

GlRenderer::~GlRenderer() {
  if (imgui_) {
    ImGuiContext* previous = ImGui::GetCurrentContext();
    ImGui::SetCurrentContext(imgui_);
    imgui_gl_shutdown();
    ImGui::DestroyContext(imgui_);
    ImGui::SetCurrentContext(previous == imgui_ ? nullptr : previous);
  }
  for (auto& p : programs_)
    if (p.id) gl.DeleteProgram(p.id);
  if (vbo_) gl.DeleteBuffers(1, &vbo_);
  if (vao_) gl.DeleteVertexArrays(1, &vao_);
  if (color_rb_) gl.DeleteRenderbuffers(1, &color_rb_);
  if (fbo_) gl.DeleteFramebuffers(1, &fbo_);
}

void GlRenderer::draw(const DrawList& d, const FrameState&) {
  if (d.width_px != width_ || d.height_px != height_) throw std::invalid_argument("GlRenderer::draw: draw list size differs from the renderer's");
  std::vector<Vertex> v;
  v.reserve((d.rects.size() + d.lines.size() + d.circles.size() + d.sectors.size()) * 6);
  int first[4][kZCount + 1];
  emit_kind(v, d.rects, first[0]);
  emit_kind(v, d.sectors, first[1]);
  emit_kind(v, d.circles, first[2]);
  emit_kind(v, d.lines, first[3]);

  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl.Viewport(0, 0, width_, height_);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_SCISSOR_TEST);
  gl.Disable(GL_CULL_FACE);
  gl.ClearColor(d.background.r / 255.0f, d.background.g / 255.0f, d.background.b / 255.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Enable(GL_BLEND);
  gl.BlendEquation(GL_FUNC_ADD);
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (!v.empty()) {
    gl.BindVertexArray(vao_);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo_);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(), GL_STREAM_DRAW);
    int current = -1;
    for (int z = 0; z < kZCount; ++z)
      for (int k = 0; k < 4; ++k) {
        const int a = first[k][z], b = (z == kZCount - 1) ? first[k][kZCount] : first[k][z + 1];
        if (b <= a) continue;
        if (current != k) {
          gl.UseProgram(programs_[k].id);
          gl.Uniform2f(programs_[k].viewport_loc, static_cast<float>(width_), static_cast<float>(height_));
          current = k;
        }
        gl.DrawArrays(GL_TRIANGLES, a, b - a);
      }
    gl.BindVertexArray(0);
    gl.UseProgram(0);
  }
  draw_text(d);
}

void GlRenderer::draw_text(const DrawList& d) {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.DeltaTime = 1.0f / 30.0f;
  io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
  imgui_gl_new_frame();
  ImGui::NewFrame();
  ImDrawList* bg = ImGui::GetBackgroundDrawList();
  for (const TextItem& t : d.texts) {
    const Box b = text_box(t);
    bg->AddText(font_for(t.size_px), t.size_px, ImVec2(b.x0, b.y0), IM_COL32(t.color.r, t.color.g, t.color.b, t.color.a), t.text.c_str(),
                nullptr, t.wrap_px);
  }
  ImGui::Render();
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  imgui_gl_render(ImGui::GetDrawData());
  ImGui::SetCurrentContext(previous);
}

ImFont* GlRenderer::font_for(float px) const {
  // The atlas font of this size, or the nearest one.
  const auto best = std::min_element(fonts_.begin(), fonts_.end(),
                                     [&](const auto& a, const auto& b) { return std::fabs(a.first - px) < std::fabs(b.first - px); });
  return best->second;
}

Box GlRenderer::text_box(const TextItem& t) const {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(imgui_);
  const ImVec2 size = font_for(t.size_px)->CalcTextSizeA(t.size_px, 1e9f, t.wrap_px, t.text.c_str());
  ImGui::SetCurrentContext(previous);
  float x = t.pos.x;
  if (t.align == Align::Centre) x -= size.x / 2;
  if (t.align == Align::Right) x -= size.x;
  x = std::round(x);
  const float y = std::round(t.pos.y);
  return {x, y, x + size.x, y + size.y};
}

std::vector<std::string> GlRenderer::text_overflows(const DrawList& d) const {
  std::vector<std::string> out;
  for (const TextItem& t : d.texts) {
    const Box b = text_box(t);
    const Box p = t.panel.empty() ? Box{0, 0, static_cast<float>(width_), static_cast<float>(height_)} : t.panel;
    constexpr float kSlack = 0.5f;  // rounding to whole pixels
    if (b.x0 < p.x0 - kSlack || b.y0 < p.y0 - kSlack || b.x1 > p.x1 + kSlack || b.y1 > p.y1 + kSlack) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "'%.60s' at [%.0f,%.0f]-[%.0f,%.0f] leaves [%.0f,%.0f]-[%.0f,%.0f]", t.text.c_str(), b.x0, b.y0, b.x1,
                    b.y1, p.x0, p.y0, p.x1, p.y1);
      out.push_back(buf);
    }
  }
  return out;
}

void GlRenderer::read_rgba(std::uint8_t* dst) {
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, dst);
  // GL's first row is the bottom one: flip in place.
  const size_t stride = static_cast<size_t>(width_) * 4;
  row_.resize(stride);
  for (int y = 0; y < height_ / 2; ++y) {
    std::uint8_t* a = dst + y * stride;
    std::uint8_t* b = dst + (height_ - 1 - y) * stride;
    std::memcpy(row_.data(), a, stride);
    std::memcpy(a, b, stride);
    std::memcpy(b, row_.data(), stride);
  }
}

Image GlRenderer::render(const FrameState& state, const RenderOptions& o) {
  RenderOptions ro = o;
  ro.width_px = width_;
  ro.height_px = height_;
  const DrawList d = build_draw_list(state, ro);
  draw(d, state);
  Image img;
  img.width = width_;
  img.height = height_;
  img.rgba.resize(static_cast<size_t>(width_) * height_ * 4);
  read_rgba(img.rgba.data());
  return img;
}

}  // namespace animat::render
