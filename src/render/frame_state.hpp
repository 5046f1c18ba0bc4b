// What one frame shows, as plain data (issue 6, "What a frame shows").
//
// The renderer never reads the simulation directly: a producer (the `bg` command, later
// `animat run` / `animat view`, the scene adapter) fills a FrameState after a finished tick and
// hands it over. Everything here is in world units (metres, radians, seconds) and world frame:
// x to the east, y to the north, angles counter-clockwise from +x. Ground truth (pose, true
// trajectory) is allowed here: only the renderer and the metrics see it (MODEL.md §4).
//
// Every part is optional: an empty vector or `present = false` simply draws nothing, so the same
// type serves a bare BG trace (no world) and a full simulation.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace animat::render {

struct Vec2 {
  double x = 0, y = 0;
};

struct Wall {
  Vec2 a_m, b_m;
  double gray = 0;  // 0..255, the level the camera sees (MODEL.md §4)
};

enum class ResourceType { E, Ep, DA };
inline constexpr int kResourceTypes = 3;  // E, Ep, DA: index of ResourceType
enum class ResourceStatus { Present, Absent, Exhausted };

struct Resource {
  ResourceType type = ResourceType::E;
  Vec2 centre_m;
  double size_m = 0.5;  // side of the square (MODEL.md §4: 0.5 m)
  ResourceStatus status = ResourceStatus::Present;
  std::string label;  // drawn beside the square; empty: "E", "E_P" or "DA"
};

struct SonarRay {
  double direction_rad = 0;  // allocentric
  double range_m = 0;        // measured distance (the reading, noise included)
};

struct AnimatPose {
  bool present = false;
  Vec2 position_m;
  double heading_rad = 0;
  double radius_m = 0.15;  // MODEL.md §4: 0.30 m diameter
  // Camera: camera_gray[k] (0..255) is the sector centred on the allocentric direction
  // camera_sector0_rad + k * 2 pi / N (N = camera_gray.size(), 36 in the paper).
  std::vector<double> camera_gray;
  double camera_sector0_rad = 0;
  std::vector<SonarRay> sonar;
  double sonar_range_max_m = 5.0;  // MODEL.md §4
  bool reflex = false;             // the avoidance reflex overrides the BG at this tick
  // The navigation's estimate of the position (world frame); nullopt: none.
  std::optional<Vec2> estimated_position_m;
};

struct TrajectoryPoint {
  double t_s = 0;
  Vec2 p_m;
};

struct MapNode {
  Vec2 p_m;  // where the node sits (estimated frame, drawn as is)
  double probability = 0;  // position estimate, 0..1
  std::array<double, kResourceTypes> association{};  // Hebbian strength per ResourceType, 0..1
};

struct MapLink {
  int a = 0, b = 0;  // node indices
};

struct TopoMap {
  std::vector<MapNode> nodes;
  std::vector<MapLink> links;
  std::optional<double> planned_direction_rad;  // drawn from the animat
};

// One GPR loop as the renderer sees it. `nucleus[n][k]`: output y of nucleus n (bg::Nucleus
// order d1,d2,stn,gp,ep,vl,trn,p) on channel k. Empty vectors: the loop is absent.
inline constexpr int kNuclei = 8;
inline constexpr std::array<const char*, kNuclei> kNucleusNames = {"d1", "d2", "stn", "gp", "ep", "vl", "trn", "p"};
inline constexpr int kEpIndex = 4;

struct LoopView {
  std::vector<double> salience;  // total input: drive + persistence (thalamo-cortical P feedback)
  std::vector<double> drive;     // the external part (motivations, perception); empty: unknown
  std::array<std::vector<double>, kNuclei> nucleus;
  double threshold = 0;
  int channels() const { return static_cast<int>(salience.size()); }
  const std::vector<double>& ep() const { return nucleus[kEpIndex]; }
  bool has_drive() const { return drive.size() == salience.size() && !drive.empty(); }
  // salience - drive (0 when the drive is unknown).
  double persistence(int k) const { return has_drive() ? salience[k] - drive[k] : 0.0; }
};

struct DorsalView : LoopView {
  std::vector<std::string> channel_names;  // e.g. ReloadE, ReloadEp; empty: "0", "1", ...
  int selected = -1;                       // executed channel or -1
};

struct VentralView : LoopView {
  // Channel k is the allocentric direction channel0_rad + k * 2 pi / N.
  double channel0_rad = 0;
  std::optional<double> heading_rad;  // chosen direction; nullopt: the animat does not translate
  // The drive split into the salience equation's terms (name, one value per channel; they sum
  // to `drive`); empty when unknown.
  std::vector<std::pair<std::string, std::vector<double>>> terms;
};

struct OverlayValues {
  std::string title;  // first line of the overlay (scene or run name); "" : none
  double t_s = 0;
  std::optional<double> E, Ep, D;  // metabolism and disorientation, 0..1
  std::vector<std::pair<std::string, double>> motivations;  // name, value 0..1
  std::string selected_act;                                  // executed dorsal act, "" : none
  // The motor command's heading (after the avoidance reflex); nullopt: the animat does not
  // translate, for `stand_reason`. Without a world (a BG trace): the ventral readout.
  std::optional<double> heading_rad;
  std::string stand_reason = "stands still";  // shown when heading_rad is empty
  double speed_factor = 1;  // simulated seconds per video second; 0: a still
  std::vector<float> E_history, Ep_history, D_history;  // oldest first, 0..1, evenly spaced
  double history_span_s = 0;  // simulated time the histories cover (0: unknown)
};

// The channel-disinhibition timeline (the "timeline" layer): the last `span_s` of every
// channel's margin below the threshold, m = (T - y_EP) / T (> 0: disinhibited), sampled every
// `sample_s`, oldest first; rows[i] has the dorsal channels then the ventral ones.
struct Timeline {
  double span_s = 0, sample_s = 0;
  int dorsal_channels = 0, ventral_channels = 0;
  std::vector<std::vector<float>> rows;
  bool empty() const { return rows.empty(); }
};

struct FrameState {
  // Arena: the world rectangle drawn, in metres.
  Vec2 arena_min_m{0, 0}, arena_max_m{0, 0};
  std::vector<Wall> walls;
  std::vector<Resource> resources;
  AnimatPose animat;
  std::vector<TrajectoryPoint> true_trajectory, estimated_trajectory;
  TopoMap map;
  DorsalView dorsal;
  VentralView ventral;
  OverlayValues overlay;
  Timeline timeline;
  std::string caption;  // teaching caption in effect at this frame ("" : none)
  // Reserve the caption band even when no caption is in effect (a scene with captions), so
  // that the layout does not jump when one starts.
  bool caption_band = false;

  bool has_world() const { return arena_max_m.x > arena_min_m.x && arena_max_m.y > arena_min_m.y; }
};

// Layers a frame can show; each one can be switched off.
enum Layer : std::uint32_t {
  kLayerWorld = 1u << 0,         // floor, walls, resources, labels, scale bar
  kLayerAnimat = 1u << 1,        // disc, heading, reflex
  kLayerCamera = 1u << 2,        // 36 gray cells around the animat
  kLayerSonar = 1u << 3,         // sonar rays
  kLayerTrajectories = 1u << 4,  // true and estimated, fading with age
  kLayerMap = 1u << 5,           // topological map and planned direction
  kLayerDorsal = 1u << 6,        // dorsal BG panel
  kLayerVentral = 1u << 7,       // ventral BG polar panel
  kLayerOverlay = 1u << 8,       // ImGui overlay
  kLayerCaption = 1u << 9,       // caption band
  kLayerLegend = 1u << 10,       // legend column: every colour and symbol
  kLayerTimeline = 1u << 11,     // channel-disinhibition timeline
  kLayerAll = (1u << 12) - 1,
};

// Parses "all", "none" or a comma list like "world,animat,-sonar" (a leading '-' removes a
// layer from "all" when the list starts with a removal). Throws InputError(where, ...) naming
// the known layers.
std::uint32_t parse_layers(const std::string& text, const std::string& where);

struct RenderOptions {
  int width_px = 1280, height_px = 720;
  std::uint32_t layers = kLayerAll;
  double trajectory_fade_s = 300;  // a trajectory point older than this is drawn at the floor alpha
  // TrueType font for the overlay and labels; empty or missing file: ImGui's built-in font
  // (golden-image tests use the built-in one so they depend on no installed file).
  std::string font_path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
};

}  // namespace animat::render
