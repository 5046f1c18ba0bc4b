// Strict scene loader. Sections: 1. JSON reading with key paths; 2. value readers;
// 3. the scene's objects (and the captions); 4. geometric checks.
#include "world/scene.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "bg/presets.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/json_error.hpp"

namespace animat::world {

using json = nlohmann::json;

const char* resource_type_name(ResourceType t) {
  return t == ResourceType::E ? "E" : t == ResourceType::Ep ? "Ep" : "DA";
}

const OverrideField& override_field(const char* key) {
  for (const OverrideField& f : kOverrideFields)
    if (std::string_view(f.key) == key) return f;
  throw std::logic_error(std::string("override_field: no field ") + key);
}

std::string override_range(const OverrideField& f) {
  std::string r = "expected a number in ";
  r += f.lo_open ? "(" : "[";
  append_double(r, f.lo);
  r += ", ";
  append_double(r, f.hi);
  return r + "]";
}

bool override_allows(const OverrideField& f, double v) {
  return std::isfinite(v) && (f.lo_open ? v > f.lo : v >= f.lo) && v <= f.hi;
}

std::optional<OverrideError> override_error(const StateOverrides& o) {
  for (const OverrideField& f : kOverrideFields)
    if (const std::optional<double>& v = o.*f.value; v && !override_allows(f, *v)) {
      std::string got = override_range(f) + ", got ";
      append_double(got, *v);
      return OverrideError{&f, got};
    }
  return std::nullopt;
}

int Scene::resource_index(const std::string& label) const {
  for (std::size_t i = 0; i < resources.size(); ++i)
    if (resources[i].label == label) return static_cast<int>(i);
  return -1;
}

const Region* Scene::region(const std::string& n) const {
  for (const auto& r : regions)
    if (r.name == n) return &r;
  return nullptr;
}

std::string caption_at(const std::vector<Caption>& captions, double t_s) {
  const Caption* best = nullptr;
  for (const Caption& c : captions)
    if (c.on.empty() && c.t_s <= t_s && t_s < c.t_s + c.duration_s && (!best || c.t_s >= best->t_s)) best = &c;
  return best ? best->text : std::string();
}

namespace {

// ---- 1. JSON reading with key paths ----

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

const char* type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

std::string shown(const json& j) {
  if (j.is_object()) return "an object";
  if (j.is_array()) return "an array";
  std::string s = j.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

struct Ctx {
  std::string file;
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(path.empty() ? file : file + ": " + path, what);
  }
};

// An object whose keys are consumed one by one; done() rejects the keys nobody asked for.
// "_comment" (a string or an array of strings) is accepted in every object.
class Obj {
 public:
  Obj(const Ctx& c, const json& j, std::string path) : c_(c), j_(j), path_(std::move(path)) {
    if (!j.is_object()) c_.fail(path_, std::string("expected an object, got ") + type_name(j));
    if (j.contains("_comment")) {
      const json& cm = j["_comment"];
      bool ok = cm.is_string() || cm.is_array();
      if (cm.is_array())
        for (const auto& e : cm) ok = ok && e.is_string();
      if (!ok) c_.fail(join(path_, "_comment"), "expected a string or an array of strings");
    }
    allowed_.insert("_comment");
  }
  const json* opt(const std::string& key) {
    allowed_.insert(key);
    auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  const json& req(const std::string& key) {
    const json* v = opt(key);
    if (!v) c_.fail(join(path_, key), "missing required key");
    return *v;
  }
  std::string at(const std::string& key) const { return join(path_, key); }
  const std::string& path() const { return path_; }
  const json& raw() const { return j_; }
  void done() const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (allowed_.count(it.key())) continue;
      std::string list;
      for (const auto& k : order_of(allowed_)) list += (list.empty() ? "" : ", ") + k;
      c_.fail(join(path_, it.key()), "unknown key (allowed here: " + list + ")");
    }
  }

 private:
  static std::vector<std::string> order_of(const std::set<std::string>& s) {
    std::vector<std::string> v;
    for (const auto& k : s)
      if (k != "_comment") v.push_back(k);
    v.push_back("_comment");
    return v;
  }
  const Ctx& c_;
  const json& j_;
  std::string path_;
  std::set<std::string> allowed_;
};

// ---- 2. value readers ----

double number(const Ctx& c, const json& j, const std::string& path, double lo, double hi, bool lo_open = false,
              bool hi_open = false) {
  auto range = [&] {
    std::string r = std::string(lo_open ? "(" : "[") + (std::isinf(lo) ? "-inf" : fmt(lo)) + ", " +
                    (std::isinf(hi) ? "inf" : fmt(hi)) + (hi_open ? ")" : "]");
    return r;
  };
  if (!j.is_number()) c.fail(path, "expected a number in " + range() + ", got " + shown(j));
  const double v = j.get<double>();
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  if (!ok) c.fail(path, "expected a number in " + range() + ", got " + shown(j));
  return v;
}

// A reader of a value an override may replace: its range is kOverrideFields' (one range for the
// scene key, the protocol rows and the command line).
auto overridable(const Ctx& c, const OverrideField& f) {
  return [&c, &f](const json& v, const std::string& at) { return number(c, v, at, f.lo, f.hi, f.lo_open); };
}

long integer(const Ctx& c, const json& j, const std::string& path, long lo, long hi) {
  const std::string want = "expected an integer " + std::to_string(lo) + ".." + std::to_string(hi);
  if (!j.is_number_integer()) c.fail(path, want + ", got " + shown(j));
  if (j.is_number_unsigned()) {
    const auto u = j.get<std::uint64_t>();
    // nlohmann stores every non-negative integer as unsigned: the lower bound applies here too.
    if (u > static_cast<std::uint64_t>(hi) || (lo > 0 && u < static_cast<std::uint64_t>(lo))) c.fail(path, want + ", got " + shown(j));
    return static_cast<long>(u);
  }
  const auto v = j.get<std::int64_t>();
  if (v < lo || v > hi) c.fail(path, want + ", got " + shown(j));
  return static_cast<long>(v);
}

// A reader for optional_into: an integer in lo..hi (integer above), as an int.
auto int_in(const Ctx& c, long lo, long hi) {
  return [&c, lo, hi](const json& v, const std::string& at) { return static_cast<int>(integer(c, v, at, lo, hi)); };
}

std::string string(const Ctx& c, const json& j, const std::string& path) {
  if (!j.is_string()) c.fail(path, std::string("expected a string, got ") + shown(j));
  return j.get<std::string>();
}

// A name that other inputs and outputs use as a word: the scene's (in map file names and the
// experiments' tables), a resource's label (a script's `move Ep2`, runs.csv's choice) and a
// region's. "../x", "" or "a b" would make a path outside the maps folder, a hidden file, or a
// label no script can name.
std::string word(const Ctx& c, const json& j, const std::string& path) {
  const std::string w = string(c, j, path);
  if (!is_name_word(w)) c.fail(path, std::string("expected ") + kNameWordRule + ", got " + shown(j));
  return w;
}

std::string one_of(const Ctx& c, const json& j, const std::string& path, const std::vector<std::string>& allowed) {
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  if (!j.is_string()) c.fail(path, "expected one of " + list + ", got " + shown(j));
  const auto s = j.get<std::string>();
  if (std::find(allowed.begin(), allowed.end(), s) == allowed.end())
    c.fail(path, "expected one of " + list + ", got " + shown(j));
  return s;
}

bool boolean(const Ctx& c, const json& j, const std::string& path) {
  if (!j.is_boolean()) c.fail(path, std::string("expected true or false, got ") + shown(j));
  return j.get<bool>();
}

const json& array(const Ctx& c, const json& j, const std::string& path, std::size_t min_size = 0) {
  if (!j.is_array()) c.fail(path, std::string("expected an array, got ") + type_name(j));
  if (j.size() < min_size) c.fail(path, "expected at least " + std::to_string(min_size) + " elements, got " + std::to_string(j.size()));
  return j;
}

Vec2 point(const Ctx& c, const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    c.fail(path, "expected a point [x_m, y_m], got " + shown(j));
  return {number(c, j[0], index(path, 0), -1e6, 1e6), number(c, j[1], index(path, 1), -1e6, 1e6)};
}

template <class T, class F>
void optional_into(Obj& o, const std::string& key, T& out, F read) {
  if (const json* v = o.opt(key)) out = read(*v, o.at(key));
}

// ---- 3. the scene's objects ----

struct WallSource {  // for messages: which entry and point a segment came from
  int entry, point;
};

void read_walls(const Ctx& c, const json& arr, Scene& s, std::vector<WallSource>& src) {
  array(c, arr, "walls", 1);
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const std::string p = index("walls", i);
    Obj o(c, arr[i], p);
    const int gray = static_cast<int>(integer(c, o.req("gray"), o.at("gray"), 0, 255));
    if (gray == kGrayE || gray == kGrayEp || gray == kGrayDA)
      c.fail(o.at("gray"), "expected a wall gray other than 255 (E), 127 (E_P) and 31 (DA), got " + std::to_string(gray) +
                               ": the camera tells resources from walls by their gray");
    std::string label;
    optional_into(o, "label", label, [&](const json& v, const std::string& at) { return string(c, v, at); });
    const json& pts = array(c, o.req("points"), o.at("points"), 2);
    std::vector<Vec2> v;
    for (std::size_t k = 0; k < pts.size(); ++k) v.push_back(point(c, pts[k], index(o.at("points"), k)));
    o.done();
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (v[k].x < -1e-9 || v[k].x > s.width_m + 1e-9 || v[k].y < -1e-9 || v[k].y > s.height_m + 1e-9)
        c.fail(index(o.at("points"), k), "point (" + fmt(v[k].x) + ", " + fmt(v[k].y) + ") is outside the arena [0, " +
                                             fmt(s.width_m) + "] x [0, " + fmt(s.height_m) + "] m");
      if (k == 0) continue;
      if (norm(v[k] - v[k - 1]) < 1e-6)
        c.fail(index(o.at("points"), k), "zero-length wall segment (same point as points[" + std::to_string(k - 1) + "])");
      s.walls.push_back(Wall{v[k - 1], v[k], gray, label, static_cast<int>(i)});
      src.push_back({static_cast<int>(i), static_cast<int>(k)});
    }
  }
}

ResourceType parse_type(const Ctx& c, const json& j, const std::string& path) {
  const auto t = one_of(c, j, path, {"E", "Ep", "DA"});
  return t == "E" ? ResourceType::E : t == "Ep" ? ResourceType::Ep : ResourceType::DA;
}

void read_resources(const Ctx& c, const json& arr, Scene& s) {
  array(c, arr, "resources");
  if (arr.size() > kMaxResources)
    c.fail("resources", std::to_string(arr.size()) + " resources; at most " + std::to_string(kMaxResources) + " are accepted");
  int count[kResourceTypes] = {0, 0, 0};
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const std::string p = index("resources", i);
    Obj o(c, arr[i], p);
    ResourceSpec r;
    r.type = parse_type(c, o.req("type"), o.at("type"));
    r.label = std::string(resource_type_name(r.type)) + std::to_string(++count[static_cast<int>(r.type)]);
    optional_into(o, "label", r.label, [&](const json& v, const std::string& at) { return word(c, v, at); });
    r.centre = point(c, o.req("centre_m"), o.at("centre_m"));
    optional_into(o, "size_m", r.size_m, [&](const json& v, const std::string& at) { return number(c, v, at, 0, 5, true); });
    optional_into(o, "capacity", r.capacity, [&](const json& v, const std::string& at) {
      return number(c, v, at, 0, 1e12, true);
    });
    if (const json* pr = o.opt("present_in")) {
      Obj q(c, *pr, o.at("present_in"));
      optional_into(q, "mapping", r.present_mapping, [&](const json& v, const std::string& at) { return boolean(c, v, at); });
      optional_into(q, "test", r.present_test, [&](const json& v, const std::string& at) { return boolean(c, v, at); });
      q.done();
    }
    optional_into(o, "appear_s", r.appear_s, [&](const json& v, const std::string& at) { return number(c, v, at, 0, 1e9); });
    optional_into(o, "disappear_s", r.disappear_s, [&](const json& v, const std::string& at) {
      return number(c, v, at, r.appear_s, 1e9, true);
    });
    o.done();
    if (!resource_inside_arena(s, r.centre, r.size_m))
      c.fail(o.at("centre_m"), "the " + fmt(r.size_m) + " m square at (" + fmt(r.centre.x) + ", " + fmt(r.centre.y) +
                                   ") is not inside the arena [0, " + fmt(s.width_m) + "] x [0, " + fmt(s.height_m) + "] m");
    for (const auto& q : s.resources)
      if (q.label == r.label) c.fail(o.at("label"), "duplicate resource label \"" + r.label + "\"");
    s.resources.push_back(r);
  }
}

Pose read_pose(const Ctx& c, const json& j, const std::string& path) {
  Obj o(c, j, path);
  Pose p;
  p.x_m = number(c, o.req("x_m"), o.at("x_m"), -1e6, 1e6);
  p.y_m = number(c, o.req("y_m"), o.at("y_m"), -1e6, 1e6);
  p.heading_rad = deg_to_rad(number(c, o.req("heading_deg"), o.at("heading_deg"), -360, 360));
  o.done();
  return p;
}

void read_protocol(const Ctx& c, const json& j, Scene& s) {
  Obj o(c, j, "protocol");
  Protocol& p = s.protocol;
  p.experiment = one_of(c, o.req("experiment"), o.at("experiment"),
                        {"exp1", "exp2_new", "exp2_exhausted", "exp3_danger", "exp3_tmaze", "none"});
  optional_into(o, "runs", p.runs, int_in(c, 1, 100000));
  optional_into(o, "stop_on", p.stop_on, [&](const json& v, const std::string& at) {
    return one_of(c, v, at, {kStopOnNames[0], kStopOnNames[1]}) == kStopOnNames[0] ? StopOn::Death : StopOn::ReloadEp;
  });
  optional_into(o, "max_duration_s", p.max_duration_s, [&](const json& v, const std::string& at) { return number(c, v, at, 0, 1e9, true); });
  optional_into(o, "mapping_duration_s", p.mapping_duration_s, [&](const json& v, const std::string& at) { return number(c, v, at, 0, 1e9); });
  if (const json* rows = o.opt("rows")) {
    array(c, *rows, o.at("rows"));
    for (std::size_t i = 0; i < rows->size(); ++i) {
      Obj r(c, (*rows)[i], index(o.at("rows"), i));
      ProtocolRow row;
      row.label = string(c, r.req("label"), r.at("label"));
      optional_into(r, "runs", row.runs, int_in(c, 1, 100000));
      for (const OverrideField& f : kOverrideFields) optional_into(r, f.key, row.overrides.*f.value, overridable(c, f));
      if (const json* ab = r.opt("absent")) {
        array(c, *ab, r.at("absent"));
        for (std::size_t k = 0; k < ab->size(); ++k) {
          auto l = string(c, (*ab)[k], index(r.at("absent"), k));
          if (s.resource_index(l) < 0) c.fail(index(r.at("absent"), k), "no resource labelled \"" + l + "\" in this scene");
          row.absent.push_back(l);
        }
      }
      r.done();
      p.rows.push_back(row);
    }
  }
  o.done();
}

void read_captions(const Ctx& c, const json& j, Scene& s) {
  array(c, j, "captions");
  for (std::size_t i = 0; i < j.size(); ++i) {
    Obj o(c, j[i], index("captions", i));
    Caption cap;
    const json& t = o.req("t_s");
    if (!t.is_number() || !std::isfinite(t.get<double>()) || t.get<double>() < 0 || t.get<double>() > 1e9)
      c.fail(o.at("t_s"), "expected a number >= 0 (simulated seconds), got " + shown(t));
    cap.t_s = t.get<double>();
    const json& text = o.req("text");
    const std::string want = "expected a non-empty string of at most " + std::to_string(kCaptionMaxChars) + " characters on one line";
    if (!text.is_string()) c.fail(o.at("text"), want + ", got " + shown(text));
    cap.text = text.get<std::string>();
    if (cap.text.find_first_not_of(" \t") == std::string::npos) c.fail(o.at("text"), want + ", got an empty text");
    if (cap.text.size() > kCaptionMaxChars) c.fail(o.at("text"), want + ", got " + std::to_string(cap.text.size()) + " characters");
    if (cap.text.find_first_of("\n\r") != std::string::npos) c.fail(o.at("text"), want + ", got a line break");
    const json& d = o.req("duration_s");
    if (!d.is_number() || !std::isfinite(d.get<double>()) || !(d.get<double>() > 0) || d.get<double>() > 1e9)
      c.fail(o.at("duration_s"), "expected a number > 0 (simulated seconds), got " + shown(d));
    cap.duration_s = d.get<double>();
    if (const json* on = o.opt("on")) {
      std::string known;
      for (EventKind e : kCaptionEvents) known += std::string(known.empty() ? "" : ", ") + std::string(event_name(e));
      const std::string want = "expected an event name (" + known + "), optionally ':DETAIL', got ";
      if (!on->is_string()) c.fail(o.at("on"), want + shown(*on));
      cap.on = on->get<std::string>();
      const std::optional<EventKind> kind = event_kind(std::string_view(cap.on).substr(0, cap.on.find(':')));
      if (!kind || std::find(std::begin(kCaptionEvents), std::end(kCaptionEvents), *kind) == std::end(kCaptionEvents))
        c.fail(o.at("on"), want + shown(*on));
    }
    o.done();
    s.captions.push_back(std::move(cap));
  }
}

// ---- 4. geometric checks ----

void check_boundary_closed(const Ctx& c, const Scene& s) {
  struct Side {
    const char* name;
    bool vertical;
    double coord, length;
  };
  const Side sides[4] = {{"south", false, 0, s.width_m}, {"north", false, s.height_m, s.width_m},
                         {"west", true, 0, s.height_m}, {"east", true, s.width_m, s.height_m}};
  const double eps = 1e-9;
  for (const auto& side : sides) {
    std::vector<std::pair<double, double>> iv;
    for (const auto& w : s.walls) {
      const double a0 = side.vertical ? w.a.x : w.a.y, b0 = side.vertical ? w.b.x : w.b.y;
      if (std::abs(a0 - side.coord) > eps || std::abs(b0 - side.coord) > eps) continue;
      const double a1 = side.vertical ? w.a.y : w.a.x, b1 = side.vertical ? w.b.y : w.b.x;
      iv.push_back({std::min(a1, b1), std::max(a1, b1)});
    }
    std::sort(iv.begin(), iv.end());
    double covered = 0;
    for (const auto& [lo, hi] : iv) {
      if (lo > covered + eps) break;
      covered = std::max(covered, hi);
    }
    if (covered < side.length - eps) {
      double gap_end = side.length;
      for (const auto& [lo, hi] : iv)
        if (lo > covered + eps) {
          gap_end = lo;
          break;
        }
      const char* axis = side.vertical ? "y" : "x";
      c.fail("walls", std::string("the arena boundary is not closed: the ") + side.name + " side (" + (side.vertical ? "x" : "y") +
                          " = " + fmt(side.coord) + ") has no wall from " + axis + " = " + fmt(covered) + " to " + axis + " = " +
                          fmt(gap_end) + " m");
    }
  }
}

void check_resources_clear(const Ctx& c, const Scene& s) {
  for (std::size_t i = 0; i < s.resources.size(); ++i)
    check_resource_place(s, s.resources[i].centre, s.resources[i].size_m, c.file + ": " + index("resources", i));
}

void check_start(const Ctx& c, const Scene& s) {
  try {
    check_pose(s, s.start, "start");
  } catch (const InputError& e) {
    c.fail("start", std::string(e.what()).substr(std::string("start: ").size()));
  }
}

// Duplicate keys: nlohmann keeps the last one silently, so the parse callback rejects them.
struct DupFrame {
  bool is_array = false;
  long idx = -1;
  std::string key;
  std::set<std::string> keys;
};

std::string dup_path(const std::vector<DupFrame>& st) {
  std::string p;
  for (std::size_t i = 0; i + 1 < st.size(); ++i) {
    if (st[i].is_array)
      p = index(p, static_cast<std::size_t>(st[i].idx));
    else
      p = join(p, st[i].key);
  }
  return p;
}

json parse_json(const Ctx& c, const std::string& text) {
  std::vector<DupFrame> st;
  auto enter_value = [&] {
    if (!st.empty() && st.back().is_array) ++st.back().idx;
  };
  json::parser_callback_t cb = [&](int, json::parse_event_t ev, json& parsed) -> bool {
    switch (ev) {
      case json::parse_event_t::object_start:
        enter_value();
        st.push_back({});
        break;
      case json::parse_event_t::array_start:
        enter_value();
        st.push_back({true, -1, "", {}});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!st.empty()) st.pop_back();
        break;
      case json::parse_event_t::key: {
        auto k = parsed.get<std::string>();
        if (!st.back().keys.insert(k).second) {
          st.back().key = k;
          c.fail(join(dup_path(st), k), "duplicate key");
        }
        st.back().key = k;
        break;
      }
      case json::parse_event_t::value:
        enter_value();
        break;
    }
    return true;
  };
  try {
    return json::parse(text, cb);
  } catch (const json::exception& e) {
    throw_json_error(text, c.file, e);  // syntax errors and numbers beyond a double (1e400)
  }
}

}  // namespace

namespace {

// The optional keys of the scene's parameter blocks, read the same way: a number in a range,
// maybe converted to the unit the code uses (degrees to radians, a diameter to a radius).
struct Range {
  double lo, hi;
  bool lo_open = false;
};
double identity(double v) { return v; }
double half(double v) { return v / 2; }
double inverse(double v) { return 1.0 / v; }

void opt_number(const Ctx& c, Obj& q, const char* key, double& out, Range r, double (*convert)(double) = identity) {
  optional_into(q, key, out, [&](const json& v, const std::string& at) { return convert(number(c, v, at, r.lo, r.hi, r.lo_open)); });
}

void read_arena(const Ctx& c, Obj& o, Scene& s) {
  Obj a(c, o.req("arena"), "arena");
  s.width_m = number(c, a.req("width_m"), a.at("width_m"), 0, 1000, true);
  s.height_m = number(c, a.req("height_m"), a.at("height_m"), 0, 1000, true);
  a.done();
}

void read_body(const Ctx& c, const json& j, Scene& s) {
  Obj q(c, j, "body");
  opt_number(c, q, "diameter_m", s.body.radius_m, {0, 5, true}, half);
  opt_number(c, q, "speed_mps", s.body.speed_mps, {0, 10, true});
  opt_number(c, q, "turn_rate_deg_s", s.body.turn_rate_rad_s, {0, 3600, true}, deg_to_rad);
  q.done();
}

void read_internal(const Ctx& c, const json& j, Scene& s) {
  Obj q(c, j, "internal");
  optional_into(q, "E", s.initial.E, overridable(c, override_field("E")));
  optional_into(q, "Ep", s.initial.Ep, overridable(c, override_field("Ep")));
  optional_into(q, "fear", s.initial.fear, overridable(c, override_field("fear")));
  q.done();
}

void read_saliences(const Ctx& c, const json& j, Scene& s) {
  Obj q(c, j, "saliences");
  s.saliences.preset = one_of(c, q.req("preset"), q.at("preset"), {"exp1_2", "exp3_1", "exp3_2"});
  optional_into(q, "w_plan", s.saliences.w_plan, overridable(c, override_field("w_plan")));
  optional_into(q, "w_taxon_ep", s.saliences.w_taxon_ep, overridable(c, override_field("w_taxon_ep")));
  q.done();
}

void read_noise(const Ctx& c, const json& j, Scene& s) {
  Obj q(c, j, "noise");
  optional_into(q, "enabled", s.noise.enabled, [&](const json& v, const std::string& at) { return boolean(c, v, at); });
  opt_number(c, q, "sonar_direction_deg", s.noise.sonar_direction_rad, {0, 90}, deg_to_rad);
  opt_number(c, q, "sonar_distance_m", s.noise.sonar_distance_m, {0, 5});
  opt_number(c, q, "odometry_fraction", s.noise.odometry_fraction, {0, 1});
  opt_number(c, q, "compass_deg", s.noise.compass_rad, {0, 180}, deg_to_rad);
  q.done();
}

void read_metabolism(const Ctx& c, const json& j, Scene& s) {
  Obj q(c, j, "metabolism");
  opt_number(c, q, "e_full_duration_s", s.metabolism.e_decay_per_s, {0, 1e9, true}, inverse);
  opt_number(c, q, "ep_reload_per_s", s.metabolism.ep_reload_per_s, {0, 1000});
  opt_number(c, q, "e_reload_per_s", s.metabolism.e_reload_per_s, {0, 1000});
  opt_number(c, q, "ep_decay_per_s", s.metabolism.ep_decay_per_s, {0, 1000});
  q.done();
}

void read_sensors(const Ctx& c, const json& j, Scene& s) {
  Obj q(c, j, "sensors");
  optional_into(q, "camera_rays_per_sector", s.sensors.camera_rays_per_sector, int_in(c, 1, 64));
  optional_into(q, "prox_rays_per_sector", s.sensors.prox_rays_per_sector, int_in(c, 1, 64));
  optional_into(q, "prox_full_sectors", s.sensors.prox_full_sectors, int_in(c, 1, 7));
  opt_number(c, q, "sonar_cone_half_angle_deg", s.sensors.sonar_cone_half_angle_rad, {0, 45}, deg_to_rad);
  opt_number(c, q, "sonar_range_m", s.sensors.sonar_range_m, {0, 100, true});
  opt_number(c, q, "usable_distance_m", s.sensors.usable_distance_m, {0, 10, true});
  q.done();
}

void read_regions(const Ctx& c, const json& rg, Scene& s) {
  array(c, rg, "regions");
  for (std::size_t i = 0; i < rg.size(); ++i) {
    Obj q(c, rg[i], index("regions", i));
    Region r;
    r.name = word(c, q.req("name"), q.at("name"));
    r.min = point(c, q.req("min_m"), q.at("min_m"));
    r.max = point(c, q.req("max_m"), q.at("max_m"));
    q.done();
    if (!(r.min.x < r.max.x && r.min.y < r.max.y)) c.fail(q.at("max_m"), "expected max_m above and to the right of min_m");
    if (r.min.x < 0 || r.min.y < 0 || r.max.x > s.width_m || r.max.y > s.height_m) c.fail(q.path(), "region not inside the arena");
    if (s.region(r.name)) c.fail(q.at("name"), "duplicate region name \"" + r.name + "\"");
    s.regions.push_back(r);
  }
}

std::vector<std::string> read_comment(const json& root) {
  std::vector<std::string> out;
  if (const json* cm = root.is_object() && root.contains("_comment") ? &root["_comment"] : nullptr) {
    if (cm->is_string()) out.push_back(cm->get<std::string>());
    else
      for (const auto& l : *cm) out.push_back(l.get<std::string>());
  }
  return out;
}

}  // namespace

// The keys in the order they are checked (the first bad one is the error); the geometric checks
// after all of them.
Scene parse_scene(const std::string& text, const std::string& name) {
  const Ctx c{name};
  const json root = parse_json(c, text);
  Obj o(c, root, "");
  Scene s;
  s.file = name;
  s.comment = read_comment(root);
  s.name = word(c, o.req("name"), "name");
  read_arena(c, o, s);
  // Optional parameter blocks first: the body radius is needed by the start check.
  if (const json* b = o.opt("body")) read_body(c, *b, s);
  std::vector<WallSource> src;
  read_walls(c, o.req("walls"), s, src);
  if (s.walls.size() > kMaxWallSegments)
    c.fail("walls", std::to_string(s.walls.size()) + " wall segments; at most " + std::to_string(kMaxWallSegments) + " are accepted");
  read_resources(c, o.req("resources"), s);
  s.start = read_pose(c, o.req("start"), "start");
  if (const json* in = o.opt("internal")) read_internal(c, *in, s);
  read_saliences(c, o.req("saliences"), s);
  optional_into(o, "bg_preset", s.bg_preset, [&](const json& v, const std::string& at) {
    return one_of(c, v, at, bg::preset_names());  // not left to the run's "--preset" message
  });
  s.seed = static_cast<std::uint64_t>(integer(c, o.req("seed"), "seed", 0, std::numeric_limits<long>::max()));
  if (const json* n = o.opt("noise")) read_noise(c, *n, s);
  if (const json* m = o.opt("metabolism")) read_metabolism(c, *m, s);
  if (const json* se = o.opt("sensors")) read_sensors(c, *se, s);
  if (const json* rg = o.opt("regions")) read_regions(c, *rg, s);
  if (const json* p = o.opt("protocol")) read_protocol(c, *p, s);
  if (const json* cp = o.opt("captions")) read_captions(c, *cp, s);
  o.done();
  check_boundary_closed(c, s);
  check_resources_clear(c, s);
  check_start(c, s);
  return s;
}

bool is_name_word(const std::string& w) {
  const auto ok = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.' || ch == '-'; };
  return !w.empty() && w.size() <= 64 && (std::isalnum(static_cast<unsigned char>(w[0])) || w[0] == '_') &&
         std::all_of(w.begin(), w.end(), ok);
}

bool resource_inside_arena(const Scene& s, Vec2 centre, double size_m) {
  const double h = size_m / 2;
  return centre.x - h >= 0 && centre.x + h <= s.width_m && centre.y - h >= 0 && centre.y + h <= s.height_m;
}

void check_resource_place(const Scene& s, Vec2 centre, double size_m, const std::string& where) {
  const std::string square = "the " + fmt(size_m) + " m square at (" + fmt(centre.x) + ", " + fmt(centre.y) + ")";
  if (!resource_inside_arena(s, centre, size_m))
    throw InputError(where, square + " is not inside the arena [0, " + fmt(s.width_m) + "] x [0, " + fmt(s.height_m) + "] m");
  const double h = size_m / 2;
  const Vec2 q[4] = {{centre.x - h, centre.y - h}, {centre.x + h, centre.y - h}, {centre.x + h, centre.y + h}, {centre.x - h, centre.y + h}};
  auto inside = [&](Vec2 p) { return p.x > q[0].x && p.x < q[2].x && p.y > q[0].y && p.y < q[2].y; };
  for (const auto& wl : s.walls) {
    bool hit = inside(wl.a) || inside(wl.b);
    for (int e = 0; e < 4 && !hit; ++e) hit = segments_intersect(q[e], q[(e + 1) % 4], wl.a, wl.b);
    if (hit) throw InputError(where, square + " touches walls[" + std::to_string(wl.source) + "]; a resource must be clear of every wall");
  }
}

void check_pose(const Scene& s, const Pose& pose, const std::string& where) {
  const Vec2 p{pose.x_m, pose.y_m};
  const double r = s.body.radius_m;
  if (!(p.x - r >= 0 && p.x + r <= s.width_m && p.y - r >= 0 && p.y + r <= s.height_m))
    throw InputError(where, "the animat's disc at (" + fmt(p.x) + ", " + fmt(p.y) + ") is not inside the arena [0, " +
                                fmt(s.width_m) + "] x [0, " + fmt(s.height_m) + "] m");
  for (const auto& w : s.walls)
    if (point_segment_distance(p, w.a, w.b) < r + 0.01)
      throw InputError(where, "the animat's " + fmt(2 * r) + " m disc at (" + fmt(p.x) + ", " + fmt(p.y) + ") overlaps walls[" +
                                  std::to_string(w.source) + "] (needs " + fmt(r + 0.01) + " m clearance from the centre)");
}

std::string layout_fingerprint(const Scene& s) {
  std::uint64_t h = 14695981039346656037ull;
  auto mix = [&h](auto v) {
    unsigned char b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
  };
  mix(s.width_m), mix(s.height_m);
  for (const Wall& w : s.walls) mix(w.a.x), mix(w.a.y), mix(w.b.x), mix(w.b.y), mix(w.gray);
  mix(s.start.x_m), mix(s.start.y_m), mix(s.start.heading_rad);
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

Scene load_scene(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "cannot open the scene file");
  std::error_code ec;
  if (const auto bytes = std::filesystem::file_size(path, ec); !ec && bytes > kMaxSceneBytes)
    throw InputError(path, "scene file of " + std::to_string(bytes) + " bytes; at most " + std::to_string(kMaxSceneBytes) + " are accepted");
  std::ostringstream ss;
  ss << f.rdbuf();
  return parse_scene(ss.str(), path);
}

}  // namespace animat::world
