// Script parser and its checks (see script.hpp for the format).
#include "sim/script.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "control/saliences.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"
#include "world/scene.hpp"

namespace animat::sim {

namespace {

// The live parameters' script words, named once: the parser reads them, format_action and the
// error message list them (E_P is also read as Ep).
constexpr std::pair<LiveParam, const char*> kLiveParams[] = {
    {LiveParam::WPlan, "W_plan"}, {LiveParam::WTaxon, "W_taxon"}, {LiveParam::Fear, "Fear"},
    {LiveParam::E, "E"},          {LiveParam::Ep, "Ep"},          {LiveParam::Gain, "gain"},
};

// "a, b or c" (or "a, b, c" with `last` ", ") of the names in a table.
template <typename Table, typename Name>
std::string listed(const Table& table, Name name, const char* last) {
  std::string s;
  const std::size_t n = std::size(table);
  for (std::size_t i = 0; i < n; ++i) s += (i == 0 ? "" : i + 1 == n ? last : ", ") + std::string(name(table[i]));
  return s;
}

}  // namespace

const char* live_param_name(LiveParam p) {
  for (const auto& [param, name] : kLiveParams)
    if (param == p) return name;
  return "?";
}

namespace {

struct LineParser {
  std::string where;
  std::vector<std::string> tok;
  std::size_t next = 0;

  [[noreturn]] void fail(const std::string& what) const { throw InputError(where, what); }
  bool more() const { return next < tok.size(); }
  const std::string& word(const char* what) {
    if (!more()) fail(std::string("expected ") + what + " after '" + tok[next - 1] + "'");
    return tok[next++];
  }
  double number(const char* what) {
    const std::string& w = word(what);
    double v = 0;
    auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || p != w.data() + w.size() || !std::isfinite(v))
      fail(std::string("expected ") + what + ", got '" + w + "'");
    return v;
  }
  void end() const {
    if (more()) fail("unexpected '" + tok[next] + "' after the action '" + tok[2] + "'");
  }
};

// The scene key whose range a live parameter obeys (world::kOverrideFields: the scene, the
// command line and a run's overrides share it), or nullptr (gain, the Hebbian
// forgetting rate of the resource memory: any value >= 0).
const char* override_key(LiveParam param) {
  switch (param) {
    case LiveParam::WPlan: return "w_plan";
    case LiveParam::WTaxon: return "w_taxon_ep";
    case LiveParam::Fear: return "fear";
    case LiveParam::E: return "E";
    case LiveParam::Ep: return "Ep";
    case LiveParam::Gain: return nullptr;
  }
  return nullptr;
}

double parse_value(LineParser& p, LiveParam param) {
  const double v = p.number("a number");
  const std::string name = live_param_name(param), got = ", got " + p.tok[p.next - 1];
  if (const char* key = override_key(param)) {
    const world::OverrideField& f = world::override_field(key);
    if (!world::override_allows(f, v)) p.fail(name + ": " + world::override_range(f) + got);
  } else if (!(v >= 0)) {
    p.fail(name + ": expected a number >= 0" + got);
  }
  return v;
}

// One reader per action: the arguments after the action's name, into `a` (kind set).
struct ActionContext {
  LineParser& p;
  ScriptAction& a;
  const LayerCheck& check_layer;
};

void read_step(ActionContext& c) {
  LineParser& p = c.p;
  if (p.more() && p.tok[p.next] != "tick" && p.tok[p.next] != "bg") {
    const double n = p.number("a step count");
    if (!(n >= 1 && n <= 1e7 && n == std::floor(n))) p.fail("expected a whole step count in [1, 10000000], got " + p.tok[p.next - 1]);
    c.a.count = static_cast<long>(n);
  }
  if (p.more()) {
    const std::string& u = p.word("tick or bg");
    if (u == "tick") c.a.unit = StepUnit::Tick;
    else if (u == "bg") c.a.unit = StepUnit::Bg;
    else p.fail("expected tick or bg, got '" + u + "'");
  }
}

void read_speed(ActionContext& c) {
  LineParser& p = c.p;
  if (p.more() && p.tok[p.next] == "max") {
    ++p.next;
    c.a.value = std::numeric_limits<double>::infinity();
    return;
  }
  c.a.value = p.number("a speed factor or max");
  if (!(c.a.value >= kMinSpeed && c.a.value <= kMaxSpeed)) p.fail("expected a speed in [0.1, 1000] or max, got " + p.tok[p.next - 1]);
}

void read_jump(ActionContext& c) {
  c.a.value = parse_duration_s(c.p.word("a time"), c.p.where);
  if (c.a.value < c.a.at_s) c.p.fail("jump goes forward only: " + c.p.tok[c.p.next - 1] + " is before the action's time");
}

void read_set(ActionContext& c) {
  const std::string& what = c.p.word("a parameter");
  const auto* found = std::find_if(std::begin(kLiveParams), std::end(kLiveParams), [&](const auto& e) { return what == e.second; });
  if (found != std::end(kLiveParams)) c.a.param = found->first;
  else if (what == "E_P") c.a.param = LiveParam::Ep;
  else c.p.fail("unknown parameter '" + what + "' (expected " + listed(kLiveParams, [](const auto& e) { return e.second; }, " or ") + ")");
  c.a.value = parse_value(c.p, c.a.param);
}

void read_screenshot(ActionContext& c) { c.a.text = c.p.word("a PNG file name"); }

void read_record(ActionContext& c) {
  const std::string& what = c.p.word("start or stop");
  if (what == "start") {
    c.a.kind = ActionKind::RecordStart;
    c.a.text = c.p.word("a video file name");
  } else if (what == "stop") {
    c.a.kind = ActionKind::RecordStop;
  } else {
    c.p.fail("expected 'record start FILE' or 'record stop', got '" + what + "'");
  }
}

void read_layer(ActionContext& c) {
  c.a.text = c.p.word("a layer name");
  if (c.check_layer) c.check_layer(c.a.text, c.p.where);
  const std::string& v = c.p.word("on or off");
  if (v != "on" && v != "off") c.p.fail("expected on or off, got '" + v + "'");
  c.a.on = v == "on";
}

void read_position(ActionContext& c) {
  c.a.x_m = c.p.number("x in metres");
  c.a.y_m = c.p.number("y in metres");
}

void read_label(ActionContext& c) { c.a.text = c.p.word("a resource label"); }

void read_move(ActionContext& c) {
  read_label(c);
  read_position(c);
}

void read_add(ActionContext& c) {
  const std::string& t = c.p.word("a resource type");
  int k = 0;
  while (k < kResourceTypes && t != world::resource_type_name(static_cast<ResourceType>(k))) ++k;
  if (k == kResourceTypes) c.p.fail("unknown resource type '" + t + "' (expected E, Ep or DA)");
  c.a.type = static_cast<ResourceType>(k);
  read_label(c);
  if (!world::is_name_word(c.a.text))
    c.p.fail(std::string("expected ") + world::kNameWordRule + " as the new label, got " + in_quotes(c.a.text));
  read_position(c);
}

void read_plot(ActionContext& c) {
  ScriptAction& a = c.a;
  a.text = c.p.word("dorsal or ventral");
  if (a.text != "dorsal" && a.text != "ventral") c.p.fail("expected dorsal or ventral, got '" + a.text + "'");
  const int n = a.text == "dorsal" ? control::kDorsalChannels : control::kVentralChannels;
  const double k = c.p.number("a channel number");
  if (!(k >= 0 && k < n && k == std::floor(k)))
    c.p.fail("expected a " + a.text + " channel in 0.." + std::to_string(n - 1) + ", got " + c.p.tok[c.p.next - 1]);
  a.channel = static_cast<int>(k);
}

void read_nothing(ActionContext&) {}

// The actions, named once (the parser and its error message): the kind a name gives and the
// reader of its arguments (`record` picks its kind from its first argument).
struct ActionSyntax {
  const char* name;
  ActionKind kind;
  void (*read)(ActionContext&);
};
constexpr ActionSyntax kActions[] = {
    {"pause", ActionKind::Pause, read_nothing},
    {"resume", ActionKind::Resume, read_nothing},
    {"quit", ActionKind::Quit, read_nothing},
    {"step", ActionKind::Step, read_step},
    {"speed", ActionKind::Speed, read_speed},
    {"jump", ActionKind::Jump, read_jump},
    {"set", ActionKind::Set, read_set},
    {"screenshot", ActionKind::Screenshot, read_screenshot},
    {"record", ActionKind::RecordStart, read_record},
    {"layer", ActionKind::Layer, read_layer},
    {"move", ActionKind::Move, read_move},
    {"remove", ActionKind::Remove, read_label},
    {"restore", ActionKind::Restore, read_label},
    {"add", ActionKind::Add, read_add},
    {"plot", ActionKind::Plot, read_plot},
};

ScriptAction parse_line(LineParser& p, const LayerCheck& check_layer) {
  ScriptAction a;
  if (p.tok[0] != "at") p.fail("expected 'at TIME ACTION ...', got '" + p.tok[0] + "'");
  p.next = 1;
  a.at_s = parse_duration_s(p.word("a time"), p.where);
  const std::string& name = p.word("an action");
  const auto* syntax = std::find_if(std::begin(kActions), std::end(kActions), [&](const ActionSyntax& s) { return name == s.name; });
  if (syntax == std::end(kActions))
    p.fail("unknown action '" + name + "' (expected " + listed(kActions, [](const ActionSyntax& s) { return s.name; }, ", ") + ")");
  a.kind = syntax->kind;
  ActionContext c{p, a, check_layer};
  syntax->read(c);
  p.end();
  return a;
}

}  // namespace

static std::string seconds(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", t);
  return b;
}

long ticks_at_or_after(double t_s, double tick_s) { return static_cast<long>(std::ceil(t_s / tick_s - 1e-9)); }

Script parse_script(const std::string& text, const std::string& path, const LayerCheck& check_layer) {
  Script s;
  s.path = path;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  double last_s = 0;
  while (std::getline(in, line)) {
    ++n;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    LineParser p;
    p.where = location(path, n);
    std::istringstream words(line);
    for (std::string w; words >> w;) p.tok.push_back(w);
    if (p.tok.empty()) continue;
    ScriptAction a = parse_line(p, check_layer);
    a.line = n;
    if (a.at_s < last_s) p.fail("times must not decrease: at " + p.tok[1] + " comes after a later action");
    last_s = a.at_s;
    s.actions.push_back(std::move(a));
  }
  return s;
}

Script load_script(const std::string& path, const LayerCheck& check_layer) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "cannot read the script");
  std::ostringstream ss;
  ss << f.rdbuf();
  return parse_script(ss.str(), path, check_layer);
}

std::string format_action(const ScriptAction& a, double at_s) {
  char t[64];
  std::snprintf(t, sizeof t, "at %.6f ", at_s);
  auto num = [](double v) {  // the shortest text that reads back as the same double
    char b[64];
    const auto r = std::to_chars(b, b + sizeof b, v);
    return std::string(b, r.ptr);
  };
  std::string line = t;
  switch (a.kind) {
    case ActionKind::Pause: return line + "pause";
    case ActionKind::Resume: return line + "resume";
    case ActionKind::Quit: return line + "quit";
    case ActionKind::Step: return line + "step " + std::to_string(a.count) + (a.unit == StepUnit::Tick ? " tick" : " bg");
    case ActionKind::Speed: return line + "speed " + (std::isinf(a.value) ? std::string("max") : num(a.value));
    case ActionKind::Jump: return line + "jump " + num(a.value);
    case ActionKind::Set: return line + "set " + live_param_name(a.param) + " " + num(a.value);
    case ActionKind::Screenshot: return line + "screenshot " + a.text;
    case ActionKind::RecordStart: return line + "record start " + a.text;
    case ActionKind::RecordStop: return line + "record stop";
    case ActionKind::Layer: return line + "layer " + a.text + (a.on ? " on" : " off");
    case ActionKind::Move: return line + "move " + a.text + " " + num(a.x_m) + " " + num(a.y_m);
    case ActionKind::Remove: return line + "remove " + a.text;
    case ActionKind::Restore: return line + "restore " + a.text;
    case ActionKind::Add:
      return line + "add " + world::resource_type_name(a.type) + " " + a.text + " " + num(a.x_m) + " " + num(a.y_m);
    case ActionKind::Plot: return line + "plot " + a.text + " " + std::to_string(a.channel);
  }
  return line;
}

void check_script(const Script& s, const world::Scene& scene, double tick_s, int bg_substeps, bool headless) {
  std::map<std::string, double> labels;  // label -> square size
  for (const auto& r : scene.resources) labels[r.label] = r.size_m;
  // The headless clock: simulated time t (a whole number of ticks), BG steps into the tick.
  long tick = 0;
  int sub = 0;
  bool paused = false;
  const auto ticks_at = [&](double t) { return ticks_at_or_after(t, tick_s); };
  for (const ScriptAction& a : s.actions) {
    const std::string where = location(s.path, a.line);
    if ((a.kind == ActionKind::Move || a.kind == ActionKind::Remove || a.kind == ActionKind::Restore) && !labels.count(a.text))
      throw InputError(where, "no resource labelled " + in_quotes(a.text) + " in the scene or added before this line");
    if (a.kind == ActionKind::Add && !labels.emplace(a.text, world::ResourceSpec{}.size_m).second)
      throw InputError(where, "a resource labelled " + in_quotes(a.text) + " exists already");
    // Where the loader would refuse a resource, a script may not put one either.
    if (a.kind == ActionKind::Move || a.kind == ActionKind::Add) world::check_resource_place(scene, {a.x_m, a.y_m}, labels[a.text], where);
    // Every output is checked before the first tick, not found missing mid-run.
    if (a.kind == ActionKind::Screenshot) check_png_file(a.text, where);
    if (a.kind == ActionKind::RecordStart) check_video_file(a.text, where);
    if (!headless) continue;
    const long due = ticks_at(a.at_s);
    if (paused && due > tick)
      throw InputError(where, "this action waits for t = " + seconds(a.at_s) +
                                  " s while the run is paused, and a headless run has no user to resume it (add 'resume' or 'step' before)");
    if (!paused && due > tick) tick = due, sub = 0;  // a running clock reaches the action's tick
    switch (a.kind) {
      case ActionKind::Pause: paused = true; break;
      case ActionKind::Resume: paused = false; break;
      case ActionKind::Jump:
        if (ticks_at(a.value) > tick) tick = ticks_at(a.value), sub = 0;
        break;
      case ActionKind::Step:
        if (a.unit == StepUnit::Tick) {
          const long n = a.count - (sub > 0 ? 1 : 0);  // the first step finishes a partial tick
          tick += n;
          sub = 0;
        } else {
          for (long k = 0; k < a.count; ++k) {
            if (sub == 0) ++tick;  // the first BG step of a tick moves the world
            sub = (sub + 1) % bg_substeps;
          }
        }
        break;
      default: break;
    }
  }
}

}  // namespace animat::sim
