// The draw list: step 1 of rendering (STYLE.md, "Rendering in two steps"; MuJoCo
// mjv_updateScene). A pure function turns a FrameState into flat arrays of primitives in pixel
// coordinates (origin top-left, y down); step 2 (gl_renderer.hpp) draws one batch per primitive
// kind. No GL here, so tests can check what a frame contains.
//
// Ordering: every item carries a `z` (its drawing order, the Z enum below). The backend draws
// z levels in increasing order and, within a level, one batch per kind in the order
// rects, sectors, circles, lines; text (through ImGui) comes last, above everything.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "render/frame_state.hpp"

namespace animat::render {

struct P2 {
  float x = 0, y = 0;
};

struct Color {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Color&) const = default;
};

enum Z : std::uint8_t {
  kZBackground = 0,
  kZPanel,       // panel boxes
  kZFloor,       // arena floor
  kZMapLinks,
  kZTrajectory,
  kZMapNodes,
  kZWorld,       // walls and resources
  kZSonar,
  kZCamera,
  kZAnimat,
  kZPlan,        // planned direction arrow
  kZData,        // BG bars and rings
  kZDataTop,     // thresholds, highlights, heading arrow
  kZCount
};

// What an item is, for tests and debugging (not used by the backend).
enum class Tag : std::uint8_t {
  Panel, Floor, Wall, WallHalo, Resource, ResourceOutline, AnimatBody, AnimatHeading, Reflex, CameraCell,
  SonarRay, TrueTrajectory, EstimatedTrajectory, MapNode, MapLink, MapAssociation, PlannedDirection,
  DorsalSalience, DorsalEp, DorsalThreshold, DorsalSelected, VentralSalience, VentralEp,
  VentralDisinhibition, VentralThreshold, VentralHeading, Label
};

struct RectItem {  // filled, axis-aligned
  P2 min, max;
  Color color;
  std::uint8_t z = 0;
  Tag tag = Tag::Panel;
  int index = -1;  // channel, resource, ... the item stands for
};

struct LineItem {  // a segment with round caps, antialiased
  P2 a, b;
  float width_px = 1;
  Color color;
  std::uint8_t z = 0;
  Tag tag = Tag::Wall;
  int index = -1;
};

struct CircleItem {  // disc (r_inner = 0) or ring
  P2 centre;
  float r_outer_px = 1, r_inner_px = 0;
  Color color;
  std::uint8_t z = 0;
  Tag tag = Tag::AnimatBody;
  int index = -1;
};

struct SectorItem {  // annular sector; angles in screen radians (y down: clockwise on screen)
  P2 centre;
  float r_inner_px = 0, r_outer_px = 1;
  float a0_rad = 0, a1_rad = 0;  // a0 < a1, a1 - a0 <= 2 pi
  Color color;
  std::uint8_t z = 0;
  Tag tag = Tag::CameraCell;
  int index = -1;
};

enum class Align : std::uint8_t { Left, Centre, Right };

struct TextItem {
  P2 pos;  // top of the text; x is its left, centre or right according to `align`
  std::string text;
  Color color;
  float size_px = 13;
  Align align = Align::Left;
  Tag tag = Tag::Label;
  int index = -1;
};

struct Box {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float w() const { return x1 - x0; }
  float h() const { return y1 - y0; }
  bool empty() const { return !(x1 > x0 && y1 > y0); }
  bool contains(P2 p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

// Where each part of the frame goes (computed from the size and what the state holds).
struct Layout {
  Box world, overlay, dorsal, ventral, caption;
};

// The world panel's mapping, screen = (ox + (x - x0) scale, oy - (y - y0) scale); scale 0: no
// world panel. The live window maps clicks back to metres with it.
struct WorldPixels {
  double scale = 0, ox = 0, oy = 0, x0 = 0, y0 = 0;
  Vec2 to_world(P2 p) const { return {x0 + (p.x - ox) / scale, y0 + (oy - p.y) / scale}; }
};

struct DrawList {
  int width_px = 0, height_px = 0;
  WorldPixels world_px;
  Color background;
  Layout layout;
  std::vector<RectItem> rects;
  std::vector<LineItem> lines;
  std::vector<CircleItem> circles;
  std::vector<SectorItem> sectors;
  std::vector<TextItem> texts;
  bool overlay = false;  // draw the ImGui overlay in layout.overlay
  std::string caption;   // draw this caption in layout.caption ("" : none)

  size_t size() const { return rects.size() + lines.size() + circles.size() + sectors.size() + texts.size(); }
};

Layout compute_layout(const FrameState& s, const RenderOptions& o);

// Throws std::invalid_argument if the size is not positive (callers validate user input).
DrawList build_draw_list(const FrameState& s, const RenderOptions& o);

// Colour map for probabilities and strengths (0..1 -> dark blue .. yellow).
Color ramp(double v);
Color resource_color(ResourceType t);

}  // namespace animat::render
