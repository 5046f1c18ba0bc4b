// Script parser and its checks (see script.hpp for the format).
#include "sim/script.hpp"

#include <charconv>
#include <cstdio>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "control/saliences.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"

namespace animat::sim {

const char* live_param_name(LiveParam p) {
  switch (p) {
    case LiveParam::WPlan: return "W_plan";
    case LiveParam::WTaxon: return "W_taxon";
    case LiveParam::Fear: return "Fear";
    case LiveParam::E: return "E";
    case LiveParam::Ep: return "Ep";
    case LiveParam::Gain: return "gain";
  }
  return "?";
}

namespace {

constexpr const char* kActions =
    "pause, resume, quit, step, speed, jump, set, screenshot, record, layer, move, remove, restore, add, plot";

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

double parse_value(LineParser& p, LiveParam param) {
  const double v = p.number("a number");
  const bool unit = param == LiveParam::E || param == LiveParam::Ep;
  if (unit && !(v >= 0 && v <= 1)) p.fail(std::string(live_param_name(param)) + " must be in [0, 1], got " + p.tok[p.next - 1]);
  if (!unit && !(v >= 0)) p.fail(std::string(live_param_name(param)) + " must be >= 0, got " + p.tok[p.next - 1]);
  return v;
}

ScriptAction parse_line(LineParser& p, const LayerCheck& check_layer) {
  ScriptAction a;
  if (p.tok[0] != "at") p.fail("expected 'at TIME ACTION ...', got '" + p.tok[0] + "'");
  p.next = 1;
  a.at_s = parse_duration_s(p.word("a time"), p.where);
  const std::string& name = p.word("an action");
  if (name == "pause") a.kind = ActionKind::Pause;
  else if (name == "resume") a.kind = ActionKind::Resume;
  else if (name == "quit") a.kind = ActionKind::Quit;
  else if (name == "step") {
    a.kind = ActionKind::Step;
    if (p.more() && p.tok[p.next] != "tick" && p.tok[p.next] != "bg") {
      const double n = p.number("a step count");
      if (!(n >= 1 && n <= 1e7 && n == std::floor(n))) p.fail("expected a whole step count in [1, 10000000], got " + p.tok[p.next - 1]);
      a.count = static_cast<long>(n);
    }
    if (p.more()) {
      const std::string& u = p.word("tick or bg");
      if (u == "tick") a.unit = StepUnit::Tick;
      else if (u == "bg") a.unit = StepUnit::Bg;
      else p.fail("expected tick or bg, got '" + u + "'");
    }
  } else if (name == "speed") {
    a.kind = ActionKind::Speed;
    if (p.more() && p.tok[p.next] == "max") {
      ++p.next;
      a.value = std::numeric_limits<double>::infinity();
    } else {
      a.value = p.number("a speed factor or max");
      if (!(a.value >= kMinSpeed && a.value <= kMaxSpeed)) p.fail("expected a speed in [0.1, 1000] or max, got " + p.tok[p.next - 1]);
    }
  } else if (name == "jump") {
    a.kind = ActionKind::Jump;
    a.value = parse_duration_s(p.word("a time"), p.where);
    if (a.value < a.at_s) p.fail("jump goes forward only: " + p.tok[p.next - 1] + " is before the action's time");
  } else if (name == "set") {
    a.kind = ActionKind::Set;
    const std::string& what = p.word("a parameter");
    if (what == "W_plan") a.param = LiveParam::WPlan;
    else if (what == "W_taxon") a.param = LiveParam::WTaxon;
    else if (what == "Fear") a.param = LiveParam::Fear;
    else if (what == "E") a.param = LiveParam::E;
    else if (what == "Ep" || what == "E_P") a.param = LiveParam::Ep;
    else if (what == "gain") a.param = LiveParam::Gain;
    else p.fail("unknown parameter '" + what + "' (expected W_plan, W_taxon, Fear, E, Ep or gain)");
    a.value = parse_value(p, a.param);
  } else if (name == "screenshot") {
    a.kind = ActionKind::Screenshot;
    a.text = p.word("a PNG file name");
  } else if (name == "record") {
    const std::string& what = p.word("start or stop");
    if (what == "start") {
      a.kind = ActionKind::RecordStart;
      a.text = p.word("a video file name");
    } else if (what == "stop") {
      a.kind = ActionKind::RecordStop;
    } else {
      p.fail("expected 'record start FILE' or 'record stop', got '" + what + "'");
    }
  } else if (name == "layer") {
    a.kind = ActionKind::Layer;
    a.text = p.word("a layer name");
    if (check_layer) check_layer(a.text, p.where);
    const std::string& v = p.word("on or off");
    if (v != "on" && v != "off") p.fail("expected on or off, got '" + v + "'");
    a.on = v == "on";
  } else if (name == "move" || name == "remove" || name == "restore") {
    a.kind = name == "move" ? ActionKind::Move : name == "remove" ? ActionKind::Remove : ActionKind::Restore;
    a.text = p.word("a resource label");
    if (a.kind == ActionKind::Move) {
      a.x_m = p.number("x in metres");
      a.y_m = p.number("y in metres");
    }
  } else if (name == "add") {
    a.kind = ActionKind::Add;
    const std::string& t = p.word("a resource type");
    if (t == "E") a.type = ResourceType::E;
    else if (t == "Ep") a.type = ResourceType::Ep;
    else if (t == "DA") a.type = ResourceType::DA;
    else p.fail("unknown resource type '" + t + "' (expected E, Ep or DA)");
    a.text = p.word("a resource label");
    a.x_m = p.number("x in metres");
    a.y_m = p.number("y in metres");
  } else if (name == "plot") {
    a.kind = ActionKind::Plot;
    a.text = p.word("dorsal or ventral");
    if (a.text != "dorsal" && a.text != "ventral") p.fail("expected dorsal or ventral, got '" + a.text + "'");
    const int n = a.text == "dorsal" ? control::kDorsalChannels : control::kVentralChannels;
    const double k = p.number("a channel number");
    if (!(k >= 0 && k < n && k == std::floor(k)))
      p.fail("expected a " + a.text + " channel in 0.." + std::to_string(n - 1) + ", got " + p.tok[p.next - 1]);
    a.channel = static_cast<int>(k);
  } else {
    p.fail("unknown action '" + name + "' (expected " + kActions + ")");
  }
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
      return line + "add " + (a.type == ResourceType::E ? "E" : a.type == ResourceType::Ep ? "Ep" : "DA") + " " + a.text + " " + num(a.x_m) +
             " " + num(a.y_m);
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
    if (a.kind == ActionKind::Screenshot || a.kind == ActionKind::RecordStart) check_output_file(a.text, where);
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
