// A scene: everything an experiment's world is made of, read from a strict JSON file
// (scenes/README.md documents every key with its unit and default).
//
// Strictness (STYLE.md "Strict input"): an unknown key, a duplicate key, a missing required
// key, a wrong type or a value out of range is an InputError whose `where` is
// "file: key.path[i].key" and whose `what` says what was allowed and what was found, e.g.
//   scenes/x.json: walls[3].gray: expected an integer 0..255, got 300
// Geometric checks run after the types: the arena boundary must be closed by walls lying on it,
// no wall of zero length, every resource square inside the arena and clear of every wall, the
// start disc inside the arena and clear of every wall, wall grays distinct from the resource
// grays (the camera tells resources from walls by their gray only).
// Captions (optional, for teaching videos): each is checked alone (t_s >= 0, a non-empty text
// of at most kCaptionMaxChars characters on one line, duration_s > 0); they may come in any
// order and may overlap (see caption_at for which one is shown).
// The Scene is built whole and returned only when all of it is valid.
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/event_kind.hpp"
#include "core/resource_type.hpp"
#include "world/geometry.hpp"
#include "world/metabolism.hpp"

namespace animat::world {

// Resource grays fixed by the paper ("Environment and survival task").
inline constexpr int kGrayE = 255, kGrayEp = 127, kGrayDA = 31;
inline int resource_gray(ResourceType t) {
  return t == ResourceType::E ? kGrayE : t == ResourceType::Ep ? kGrayEp : kGrayDA;
}
const char* resource_type_name(ResourceType t);  // "E", "Ep", "DA"

// One straight wall segment with its gray level. `source` is the index of the entry in the
// scene's `walls` array it came from (a polyline entry gives several segments).
struct Wall {
  Vec2 a, b;
  int gray = 0;
  std::string label;
  int source = 0;
};

// Phases of an experiment protocol: the map-building run and the tests (experiments 2 and 3
// start their tests from a map built beforehand; see protocol.mapping_duration_s).
enum class Phase { Mapping, Test };

struct ResourceSpec {
  ResourceType type = ResourceType::E;
  std::string label;      // unique in the scene, e.g. "Ep1"
  Vec2 centre;            // m
  double size_m = 0.5;    // side of the square (paper: 50 cm)
  double capacity = std::numeric_limits<double>::infinity();  // E_P units it can give
  bool present_mapping = true, present_test = true;
  double appear_s = 0.0;  // simulated time (s, from the start of the phase) it appears
  double disappear_s = std::numeric_limits<double>::infinity();  // ... and is removed
};

struct Pose {
  double x_m = 0.0, y_m = 0.0, heading_rad = 0.0;
};

struct Region {  // an axis-aligned named rectangle, for metrics and protocols
  std::string name;
  Vec2 min, max;
  bool contains(Vec2 p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
};

struct InternalInit {  // initial internal variables (paper, "The animat")
  double E = 1.0, Ep = 1.0, fear = 0.0;
};

// Overrides of the scene's initial state and salience weights: a protocol row's (below), the
// command line's (app/run_options.cpp); a run's settings (sim::RunSettings) carry one. Every field
// obeys the range of the scene key it overrides (kOverrideFields), wherever the value comes from.
struct StateOverrides {
  std::optional<double> E, Ep, fear, w_plan, w_taxon_ep;
};

// One overridable value: its scene key (internal.*, saliences.*, protocol.rows[i].*), its
// command-line option and its range, [lo, hi] or (lo, hi] when lo_open.
struct OverrideField {
  std::optional<double> StateOverrides::*value;
  const char* key;
  const char* option;
  double lo, hi;
  bool lo_open;
};
inline constexpr OverrideField kOverrideFields[] = {
    {&StateOverrides::E, "E", "--E", 0, 1, true},  // E = 0 is death
    {&StateOverrides::Ep, "Ep", "--Ep", 0, 1, false},
    {&StateOverrides::fear, "fear", "--fear", 0, 1, false},
    {&StateOverrides::w_plan, "w_plan", "--w-plan", 0, 10, false},
    {&StateOverrides::w_taxon_ep, "w_taxon_ep", "--w-taxon-ep", 0, 10, false},
};
// The field of kOverrideFields with this key (a programming error if none).
const OverrideField& override_field(const char* key);
// "expected a number in (0, 1]" for f: the one wording of every range error of an override.
std::string override_range(const OverrideField& f);
bool override_allows(const OverrideField& f, double v);
// The first field of `o` outside its range, with the one wording of the error ("expected a
// number in [0, 1], got 1.5"), or nullopt: the one check of a set of overrides, which the
// command line (naming f.option) and sim::Simulation's constructor (naming f.key) share; the
// scene loader reads each key against the same ranges.
struct OverrideError {
  const OverrideField* field;
  std::string message;
};
std::optional<OverrideError> override_error(const StateOverrides& o);

struct SalienceSpec {  // which appendix equations the control layer uses, and their weights
  std::string preset = "exp1_2";         // exp1_2 | exp3_1 | exp3_2
  std::optional<double> w_plan;          // default of the preset when absent
  std::optional<double> w_taxon_ep;
};

struct NoiseParams {  // paper, "The animat": uniform errors within +-bound
  bool enabled = true;
  // Random error of a sonar's axis, uniform in +-bound: the paper's "directional incertitude of
  // +-5 deg" is read as both this and the sonar's cone (SensorParams::sonar_cone_half_angle_rad);
  // 0 until session 15 (src/sim/README.md, "The sonars' direction error").
  double sonar_direction_rad = deg_to_rad(5.0);
  double sonar_distance_m = 0.10;
  double odometry_fraction = 0.05;
  double compass_rad = deg_to_rad(10.0);
};

struct BodyParams {  // paper, "The animat"
  double radius_m = 0.15;              // 30 cm diameter
  double speed_mps = 0.40;             // 40 cm/s
  double turn_rate_rad_s = deg_to_rad(10.0);  // 10 deg/s
};

struct SensorParams {
  int camera_rays_per_sector = 8;  // the map's image (Perception::camera_gray): see animat/senses.hpp for why 8
  int prox_rays_per_sector = 1;    // the image Prox is read from: one ray at each sector's centre (senses.hpp)
  int prox_full_sectors = 4;       // Prox = min(1, longest run of the 7-window / this) (senses.hpp)
  double sonar_range_m = 5.0;      // paper
  double sonar_cone_half_angle_rad = deg_to_rad(5.0);  // paper: "directional incertitude of +-5 deg"
  double usable_distance_m = 0.70; // paper: A(res) below 70 cm centre to centre
};

struct ProtocolRow {  // one condition of an experiment (a row of the paper's tables)
  std::string label;
  std::optional<int> runs;
  StateOverrides overrides;
  std::vector<std::string> absent;  // resource labels removed in this row (control runs)
};

// What ends a protocol's test: death (or the cap) only, or also the first ReloadE_P.
enum class StopOn { Death, ReloadEp };
inline constexpr const char* kStopOnNames[] = {"death", "reload_Ep"};  // the scene file's words
inline const char* stop_on_name(StopOn s) { return kStopOnNames[static_cast<int>(s)]; }

struct Protocol {
  std::string experiment;       // exp1 | exp2_new | exp2_exhausted | exp3_danger | exp3_tmaze | none
  int runs = 1;
  StopOn stop_on = StopOn::Death;
  double max_duration_s = 14400;  // paper: four hours
  double mapping_duration_s = 0;  // 0: no mapping phase before the tests
  std::vector<ProtocolRow> rows;
};

// A teaching caption drawn into captured frames (issue 6), on simulated time (the run's t_s,
// as the overlay shows it, counted from the start of the phase): shown on [t_s, t_s + duration_s).
// With `on` (an event, "reload_start" or "reload_start:ReloadEp", an EventKind's name and
// sim::SimEvent's detail) it is shown instead from the first such event at or after t_s and after the previous
// event caption of the list started (render::CaptionTrack), so that a caption narrates what
// this run does whatever its timing.
struct Caption {
  double t_s = 0;
  std::string text;
  double duration_s = 0;
  std::string on;  // "": fixed time
};
// Events a caption's `on` accepts: every EventKind but death (the run ends there).
inline constexpr EventKind kCaptionEvents[] = {EventKind::ReloadStart,      EventKind::ReloadStop,      EventKind::ResourceReached,
                                               EventKind::ResourceAppeared, EventKind::ResourceRemoved, EventKind::ResourceExhausted,
                                               EventKind::NodeCreated};
inline constexpr std::size_t kCaptionMaxChars = 160;  // about two lines of the caption box

// The caption in effect at simulated time t: among the captions with t_s <= t < t_s + duration_s,
// the one that started last (on equal starts, the one later in the list); "" when none is.
// Event captions (`on`) are skipped: their times are the run's (render::CaptionTrack).
std::string caption_at(const std::vector<Caption>& captions, double t_s);

struct Scene {
  std::string file;   // where it was read from (for messages)
  std::string name;
  std::vector<std::string> comment;
  double width_m = 0, height_m = 0;  // arena [0, width] x [0, height]
  std::vector<Wall> walls;
  std::vector<ResourceSpec> resources;
  Pose start;
  InternalInit initial;
  SalienceSpec saliences;
  std::string bg_preset = "paper";
  std::uint64_t seed = 1;
  NoiseParams noise;
  MetabolismParams metabolism;
  BodyParams body;
  SensorParams sensors;
  std::vector<Region> regions;
  Protocol protocol;
  std::vector<Caption> captions;  // in file order

  int resource_index(const std::string& label) const;  // -1 if none
  const Region* region(const std::string& name) const;  // nullptr if none
};

// The layout a topological map belongs to: the arena, the walls (ends and gray) and the start
// pose, hashed (FNV-1a over their bits) into 16 hex digits. A map's nodes hold the grays and
// sonar ranges seen among these walls, in a frame whose origin is the start: a map saved in
// one layout is wrong in another (nav::TopoMap's "scene" key, Simulation's check). The name,
// the seed, the resources and every other key do not enter it.
std::string layout_fingerprint(const Scene& scene);

// Whether `w` is a name other inputs and outputs can use as a word: 1 to 64 letters, digits,
// '_', '.' or '-', beginning with a letter, digit or '_' (a scene's name, a resource's label, a
// region's name; a script's `add` label). kNameWordRule says it in an error message.
bool is_name_word(const std::string& w);
inline constexpr const char* kNameWordRule =
    "a name of 1 to 64 letters, digits, '_', '.' or '-', beginning with a letter, digit or '_'";

// Throws InputError(where, ...) unless the animat's disc at `pose` is inside the arena and
// clear of every wall (the check the loader applies to `start`).
void check_pose(const Scene& scene, const Pose& pose, const std::string& where);
// Whether a resource square of side size_m centred at `centre` lies inside the arena, and the
// loader's full check (inside, clear of every wall) as an InputError(where, ...); scripts'
// `move` and `add` apply it too. Overlapping resources are accepted on purpose (README).
bool resource_inside_arena(const Scene& scene, Vec2 centre, double size_m);
void check_resource_place(const Scene& scene, Vec2 centre, double size_m, const std::string& where);

// Limits that keep `check` and the start of a run under about a second (the wall checks cost
// ~0.1 ms per segment): a larger scene is refused with a clear error rather than loaded slowly.
inline constexpr std::size_t kMaxSceneBytes = 4u << 20;
inline constexpr std::size_t kMaxWallSegments = 5000;
inline constexpr std::size_t kMaxResources = 500;

// Reads and validates a scene file. Throws InputError (file unreadable, bad JSON with
// line:col, or any violation above).
Scene load_scene(const std::string& path);
// Same from text; `name` is used in messages as the file name.
Scene parse_scene(const std::string& json_text, const std::string& name);

}  // namespace animat::world
