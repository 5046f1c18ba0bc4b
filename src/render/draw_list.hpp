// The draw list: step 1 of rendering (STYLE.md, "Rendering in two steps"; MuJoCo
// mjv_updateScene). A pure function turns a FrameState into flat arrays of primitives in pixel
// coordinates (origin top-left, y down); step 2 (gl_renderer.hpp) draws one batch per primitive
// kind. No GL here, so tests can check what a frame contains.
//
// Ordering: every item carries a `z` (its drawing order, the Z enum below). The backend draws
// z levels in increasing order and, within a level, one batch per kind in the order
// rects, sectors, circles, lines; text (through ImGui's font) comes last, above everything.
// The overlay, the legend, the timeline and the caption are items like the rest (no ImGui
// windows), so every text carries the panel it must stay in and a test measures it.
//
// Colours: one per meaning (namespace `palette` below), the same in the world, the panels and the legend.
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
  SonarRay, TrueTrajectory, EstimatedTrajectory, EstimatedPosition, MapNode, MapLink, MapAssociation,
  // The three headings, drawn the same way in the world (index 0) and the ventral panel (index 1).
  PlannedDirection, VentralHeading, MotorHeading,
  DorsalDrive, DorsalPersistence, DorsalEp, DorsalThreshold, DorsalSelected, DorsalZoom, Axis,
  VentralSalience, VentralEp, VentralDisinhibition, VentralThreshold,
  Bar, History, Legend, Caption, TimelineCell, TimelineCursor, Label,
  ScaleBar  // the world panel's scale: its backing, bar, end ticks and length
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

struct Box {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float w() const { return x1 - x0; }
  float h() const { return y1 - y0; }
  bool empty() const { return !(x1 > x0 && y1 > y0); }
  bool contains(P2 p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }  // interiors meet
};

// No text is drawn smaller than this (at 854x480 too): the smallest size a class reads on a
// projector. Nominal sizes are given at 720 px height and scaled, then raised to this floor.
inline constexpr float kMinTextPx = 11;

struct TextItem {
  P2 pos;  // top of the text; x is its left, centre or right according to `align`
  std::string text;
  Color color;
  float size_px = 13;
  Align align = Align::Left;
  Tag tag = Tag::Label;
  int index = -1;
  Box panel;           // the box the text belongs to: it must stay inside (text_overflows)
  float wrap_px = 0;   // > 0: wrap at this width (captions)
};

// Where each part of the frame goes (computed from the size, the layers and what the state
// holds). Boxes never overlap: nothing is drawn over the arena.
struct Layout {
  Box world, legend, overlay, dorsal, ventral, timeline, caption;
};

// The world panel's mapping, screen = (ox + (x - x0) scale, oy - (y - y0) scale); scale 0: no
// world panel. The live window maps clicks back to metres with it.
struct WorldPixels {
  double scale = 0, ox = 0, oy = 0, x0 = 0, y0 = 0;
  Vec2 to_world(P2 p) const { return {x0 + (p.x - ox) / scale, y0 + (oy - p.y) / scale}; }
  P2 operator()(Vec2 p) const {
    return {static_cast<float>(ox + (p.x - x0) * scale), static_cast<float>(oy - (p.y - y0) * scale)};
  }
  float len(double m) const { return static_cast<float>(m * scale); }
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

  size_t size() const { return rects.size() + lines.size() + circles.size() + sectors.size() + texts.size(); }
};

// One colour per meaning, shared by the world, the panels, the legend and the overlay.
namespace palette {
inline constexpr Color kText{225, 228, 235, 255};
inline constexpr Color kDimText{150, 156, 170, 255};
inline constexpr Color kE{250, 200, 40, 255};            // energy E, its resource and memory
inline constexpr Color kEp{70, 200, 95, 255};            // potential energy E_P, its resource and memory
inline constexpr Color kDA{225, 55, 55, 255};            // danger area DA
inline constexpr Color kD{175, 135, 255, 255};           // disorientation D
inline constexpr Color kMotivation{125, 140, 165, 255};  // motivations m(.)
inline constexpr Color kDrive{70, 140, 255, 255};        // salience: the external drive
inline constexpr Color kPersistence{165, 200, 255, 255}; // salience: persistence (thalamo-cortical P)
inline constexpr Color kEpOut{150, 150, 165, 255};       // EP/SNr output (inhibition of the act)
inline constexpr Color kThreshold{255, 255, 255, 255};   // selection threshold
inline constexpr Color kDisinhibited{40, 225, 225, 255}; // EP/SNr below threshold: selected channel
inline constexpr Color kVentralChoice = kDisinhibited;   // heading read out of the ventral loop
inline constexpr Color kPlan{255, 150, 40, 255};         // the map's planned direction
inline constexpr Color kMotor{255, 255, 255, 255};       // motor command (after the reflex)
inline constexpr Color kTruePath{235, 235, 235, 255};
inline constexpr Color kEstimatedPath{255, 120, 190, 255};
inline constexpr Color kReflex{255, 70, 70, 255};
inline constexpr Color kSonar{210, 210, 160, 110};
inline constexpr Color kAnimat{200, 206, 218, 255};
inline constexpr Color kMapLink{110, 120, 140, 150};
inline constexpr Color kAnimatHeading{10, 20, 30, 255};  // the heading stroke on the body
inline constexpr Color kFloor{38, 56, 76, 255};
inline constexpr Color kWallHalo{110, 130, 150, 255};    // behind every wall, whatever its gray
// Surfaces, darkest first: the frame (also under the timeline's raster), plots inside a panel,
// panels, the caption band, a bar's track.
inline constexpr Color kBackground{18, 20, 26, 255};
inline constexpr Color kPlotArea{22, 24, 32, 255};
inline constexpr Color kPanel{28, 31, 40, 255};
inline constexpr Color kCaptionBand{34, 38, 50, 255};
inline constexpr Color kBarTrack{44, 48, 60, 255};
inline constexpr Color kGrid{70, 74, 86, 255};           // grid lines of plots and rings
inline constexpr Color kAxis{120, 124, 136, 255};        // zero lines and the salience ring
inline constexpr Color kUnknown{255, 0, 255, 255};       // magenta: a value no colour was given for
}  // namespace palette

Layout compute_layout(const FrameState& s, const RenderOptions& o);

// Throws std::invalid_argument if the size is not positive (callers validate user input).
DrawList build_draw_list(const FrameState& s, const RenderOptions& o);

// Map-node brightness for a position probability (0..1 -> dark slate .. white).
Color ramp(double v);
Color resource_color(ResourceType t);

}  // namespace animat::render
