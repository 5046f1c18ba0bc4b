// Draw-list builder (see draw_list.hpp): the colour helpers, the layout, the entry point and
// layer parsing, in that order. The sections live in draw_world.cpp (the arena), draw_panels.cpp (the BG
// panels and the timeline) and draw_overlay.cpp (overlay, legend, caption).
#include "render/draw_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"
#include "render/draw_builder.hpp"

namespace animat::render {

using detail::Builder;
using detail::inset;
using detail::u8;

Color ramp(double v) {
  // Slate to white: brightness is the meaning (a probability), no hue competes with the palette.
  const double f = detail::clamp01(v);
  return {u8(60 + f * 195), u8(68 + f * 187), u8(88 + f * 167), 255};
}

Color resource_color(ResourceType t) {
  switch (t) {
    case ResourceType::E: return palette::kE;
    case ResourceType::Ep: return palette::kEp;
    case ResourceType::DA: return palette::kDA;
  }
  return palette::kUnknown;
}

namespace {

bool shows_world(const FrameState& st, std::uint32_t layers) {
  return st.has_world() && (layers & (kLayerWorld | kLayerAnimat | kLayerTrajectories | kLayerMap | kLayerCamera | kLayerSonar));
}

// Height of the overlay: title, time, one bar row per quantity.
float overlay_height(const Builder& b, const OverlayValues& v) {
  const int bars = (v.E ? 1 : 0) + (v.Ep ? 1 : 0) + (v.D ? 1 : 0) + static_cast<int>(v.motivations.size());
  return 5 * b.s + b.row(15) + b.row(12) * (1 + std::max(bars, 3)) + 8 * b.s;
}

}  // namespace

Layout compute_layout(const FrameState& st, const RenderOptions& o) {
  const float W = static_cast<float>(o.width_px), H = static_cast<float>(o.height_px);
  DrawList scratch;
  const Builder b{scratch, H / 720.0f, {}};
  const float s = b.s;
  Layout l;
  // Bottom: the caption band, the full width (reserved whenever the scene has captions).
  const bool caption = (o.layers & kLayerCaption) && (st.caption_band || !st.caption.empty());
  const float cap_h = caption ? 2 * b.row(16) + 12 * s : 0;
  const float Hc = H - cap_h;
  if (caption) l.caption = {3 * s, Hc + 2 * s, W - 3 * s, H - 3 * s};
  // Left: the world at the arena's aspect (at most half the width), or without a world the
  // ventral polar plot in a square; then the legend column; the panels take the rest.
  float x = 0;
  const bool world = shows_world(st, o.layers);
  if (world) {
    const double aspect = (st.arena_max_m.x - st.arena_min_m.x) / (st.arena_max_m.y - st.arena_min_m.y);
    const float m = 20 * s;
    x = std::clamp(static_cast<float>(aspect * (Hc - m) + m), 0.25f * W, 0.5f * W);
    l.world = {0, 0, x, Hc};
  } else if (o.layers & kLayerVentral) {
    x = std::min(Hc, 0.45f * W);
    l.ventral = {0, 0, x, Hc};
  }
  if (o.layers & kLayerLegend) {
    const float lw = std::max(140 * s, 134.0f);
    l.legend = {x, 0, x + lw, Hc};
    x += lw;
  }
  float y = 0;
  if (o.layers & kLayerOverlay) {
    l.overlay = {x, 0, W, overlay_height(b, st.overlay)};
    y = l.overlay.y1;
  }
  float y_end = Hc;
  if ((o.layers & kLayerTimeline) && !st.timeline.empty()) {
    l.timeline = {x, Hc - std::max(0.24f * Hc, 4 * b.row(11)), W, Hc};
    y_end = l.timeline.y0;
  }
  const bool dorsal = o.layers & kLayerDorsal, ventral = (o.layers & kLayerVentral) && world;
  const float split = x + (W - x) * 0.45f;
  if (dorsal) l.dorsal = {x, y, ventral ? split : W, y_end};
  if (ventral) l.ventral = {dorsal ? split : x, y, W, y_end};
  return l;
}

DrawList build_draw_list(const FrameState& st, const RenderOptions& o) {
  if (o.width_px <= 0 || o.height_px <= 0) throw std::invalid_argument("build_draw_list: size must be positive");
  DrawList d;
  d.width_px = o.width_px;
  d.height_px = o.height_px;
  d.background = palette::kBackground;
  d.layout = compute_layout(st, o);
  Builder b{d, static_cast<float>(o.height_px) / 720.0f, {}};
  const Layout& l = d.layout;
  // Gaps between panels: each box is drawn inset by 3 px (scaled).
  const float gap = 3 * b.s;
  if (!l.world.empty()) {
    b.panel = l.world;
    const Box area = inset(l.world, 10 * b.s);
    const double aw = st.arena_max_m.x - st.arena_min_m.x, ah = st.arena_max_m.y - st.arena_min_m.y;
    WorldPixels& wm = d.world_px;
    wm.scale = std::min(area.w() / aw, area.h() / ah);
    wm.x0 = st.arena_min_m.x;
    wm.y0 = st.arena_min_m.y;
    wm.ox = area.x0 + (area.w() - aw * wm.scale) / 2;
    wm.oy = area.y1 - (area.h() - ah * wm.scale) / 2;
    detail::build_world(b, st, o, wm);
  }
  if (!l.legend.empty()) detail::build_legend(b, st, o.layers, inset(l.legend, gap));
  if (!l.overlay.empty()) detail::build_overlay(b, st.overlay, st.animat.present, inset(l.overlay, gap));
  if (!l.dorsal.empty()) detail::build_dorsal(b, st.dorsal, inset(l.dorsal, gap));
  if (!l.ventral.empty()) detail::build_ventral(b, st, inset(l.ventral, gap));
  if (!l.timeline.empty()) detail::build_timeline(b, st.timeline, inset(l.timeline, gap));
  if (!l.caption.empty() && !st.caption.empty()) detail::build_caption(b, st.caption, l.caption);
  return d;
}

std::uint32_t parse_layers(const std::string& text, const std::string& where) {
  static const std::pair<const char*, Layer> names[] = {
      {"world", kLayerWorld},   {"animat", kLayerAnimat},   {"camera", kLayerCamera},   {"sonar", kLayerSonar},
      {"trajectories", kLayerTrajectories}, {"map", kLayerMap}, {"dorsal", kLayerDorsal}, {"ventral", kLayerVentral},
      {"overlay", kLayerOverlay}, {"caption", kLayerCaption}, {"legend", kLayerLegend}, {"timeline", kLayerTimeline}};
  if (text == "all") return kLayerAll;
  if (text == "none") return 0;
  std::uint32_t mask = 0;
  bool first = true;
  size_t pos = 0;
  while (pos <= text.size()) {
    const size_t comma = text.find(',', pos);
    std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    const bool remove = !item.empty() && item[0] == '-';
    if (remove) item.erase(0, 1);
    if (first && remove) mask = kLayerAll;
    first = false;
    bool found = false;
    for (auto& [name, bit] : names)
      if (item == name) {
        mask = remove ? (mask & ~bit) : (mask | bit);
        found = true;
      }
    if (!found) {
      std::string known = "all, none";
      for (auto& [name, bit] : names) known += std::string(", ") + name;
      throw InputError(where, "unknown layer '" + item + "' (expected a comma list of: " + known + "; '-name' removes)");
    }
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return mask;
}

}  // namespace animat::render
