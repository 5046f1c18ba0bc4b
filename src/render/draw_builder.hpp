// Internal to the draw-list builder (draw_list.cpp, draw_world.cpp, draw_panels.cpp,
// draw_overlay.cpp): the Builder that appends items, text sizes with the kMinTextPx floor, and
// the small geometry helpers every section uses.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <array>
#include <optional>
#include <string>

#include "core/angles.hpp"
#include "render/draw_list.hpp"

namespace animat::render::detail {

inline std::uint8_t u8(double v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L)); }
inline Color gray(double g) { return {u8(g), u8(g), u8(g), 255}; }
inline Color with_alpha(Color c, double a) {
  c.a = u8(a * 255.0);
  return c;
}
inline double clamp01(double v) { return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0; }
inline Box inset(Box b, float m) { return {b.x0 + m, b.y0 + m, b.x1 - m, b.y1 - m}; }

// World angle (ccw, y up) to screen angle (y down).
inline float screen_angle(double world_rad) { return static_cast<float>(-world_rad); }
inline P2 polar(P2 c, double world_rad, double r) {
  return {static_cast<float>(c.x + r * std::cos(world_rad)), static_cast<float>(c.y - r * std::sin(world_rad))};
}
inline double deg360(double rad) {
  const double d = std::fmod(rad * 180.0 / kPi, 360.0);
  return d < 0 ? d + 360.0 : d;
}
// printf into a std::string (short labels only).
template <class... A>
std::string fmt(const char* f, A... a) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

struct Builder {
  DrawList& d;
  float s;    // size scale: 1 at 720 px height
  Box panel;  // the box texts appended now belong to

  // A text size: nominal at 720 px, scaled, never below kMinTextPx.
  float px(float nominal) const { return std::max(kMinTextPx, std::round(nominal * s)); }
  // Row height for text of nominal size.
  float row(float nominal) const { return std::round(px(nominal) * 1.3f); }
  // The width of `chars` characters of text of nominal size (the fonts' advance is about 0.62 em).
  float text_w(float nominal, std::size_t chars) const { return px(nominal) * 0.62f * static_cast<float>(chars); }

  void rect(Box b, Color c, std::uint8_t z, Tag t, int i = -1) { d.rects.push_back({{b.x0, b.y0}, {b.x1, b.y1}, c, z, t, i}); }
  void line(P2 a, P2 b, float w, Color c, std::uint8_t z, Tag t, int i = -1) { d.lines.push_back({a, b, w, c, z, t, i}); }
  void circle(P2 c, float ro, float ri, Color col, std::uint8_t z, Tag t, int i = -1) {
    d.circles.push_back({c, ro, ri, col, z, t, i});
  }
  void sector(P2 c, float ri, float ro, float a0, float a1, Color col, std::uint8_t z, Tag t, int i = -1) {
    if (a1 < a0) std::swap(a0, a1);
    d.sectors.push_back({c, ri, ro, a0, a1, col, z, t, i});
  }
  // `nominal` is the size at 720 px (px() applies the floor).
  void text(P2 p, std::string str, float nominal, Align al = Align::Left, Color c = palette::kText, Tag t = Tag::Label,
            int i = -1) {
    d.texts.push_back({p, std::move(str), c, px(nominal), al, t, i, panel, 0});
  }
  void outline(Box b, float w, Color c, std::uint8_t z, Tag t, int i = -1) {
    line({b.x0, b.y0}, {b.x1, b.y0}, w, c, z, t, i);
    line({b.x1, b.y0}, {b.x1, b.y1}, w, c, z, t, i);
    line({b.x1, b.y1}, {b.x0, b.y1}, w, c, z, t, i);
    line({b.x0, b.y1}, {b.x0, b.y0}, w, c, z, t, i);
  }
  void arrow(P2 from, double world_rad, float length, float w, Color c, std::uint8_t z, Tag t, int i = -1) {
    const P2 tip = polar(from, world_rad, length);
    line(from, tip, w, c, z, t, i);
    const float head = std::max(6.0f * s, 3 * w);
    line(tip, polar(tip, world_rad + kPi * 0.82, head), w, c, z, t, i);
    line(tip, polar(tip, world_rad - kPi * 0.82, head), w, c, z, t, i);
  }
  // A panel box with its title; later texts belong to it. Returns the y below the title.
  float begin_panel(Box b, const std::string& title);
};

// Sections of the frame (each appends to the builder; boxes come from the layout).
void build_world(Builder& b, const FrameState& st, const RenderOptions& o, const WorldPixels& wm);
void build_dorsal(Builder& b, const DorsalView& v, Box box);
void build_ventral(Builder& b, const FrameState& st, Box box);
void build_overlay(Builder& b, const OverlayValues& v, bool animat, Box box);
void build_legend(Builder& b, const FrameState& st, std::uint32_t layers, Box box);
void build_timeline(Builder& b, const Timeline& t, Box box);
void build_caption(Builder& b, const std::string& text, Box box);

// The three headings of a frame with their names, colours and tags, in drawing order.
struct Heading {
  const char* name;
  std::optional<double> rad;
  Color color;
  Tag tag;
};
std::array<Heading, 3> headings(const FrameState& st);

}  // namespace animat::render::detail
