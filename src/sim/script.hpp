// Scripts of live-window actions (issue 7): a timed list that `animat view --script` and
// `animat run --script` replay identically, so that a demo or a test is exact.
//
// Format: one action per line, `at TIME ACTION ARGS...`; '#' starts a comment; blank lines are
// skipped. TIME is a simulated time (12.5, 12.5s, 250ms, 2min); times never decrease down the
// file. Actions:
//   pause | resume | quit
//   step [N] [tick|bg]          N world steps (ticks, default) or BG steps (1 ms each)
//   speed X | speed max         real-time factor of the window, 0.1 <= X <= 1000
//   jump T                      run at full speed until simulated time T (keeps pause/run)
//   set W_plan|W_taxon|Fear|E|Ep|gain VALUE
//   screenshot FILE.png         the frame as drawn (without the window's controls)
//   record start FILE.mp4 | record stop
//   layer NAME on|off           a renderer layer (world, animat, camera, sonar, ...)
//   move LABEL X Y | remove LABEL | restore LABEL | add E|Ep|DA LABEL X Y
//   plot dorsal|ventral K       the window's nucleus plot (no effect headless)
//
// When an action fires: at the first completed tick whose time t satisfies t >= TIME (the
// initial state counts as t = 0), before the next tick starts, in file order. While the run
// is paused, simulated time stands still: actions with TIME <= t fire at once, later ones wait
// for a resume (the user, in the window) or a step. A headless run has no user, so a script
// that would wait while paused is rejected before anything runs (check_script).
//
// Errors: InputError("FILE:LINE", what) for the first bad line, e.g.
//   script.txt:7: unknown action 'jmp' (expected pause, resume, ...)
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "world/scene.hpp"

namespace animat::sim {

enum class ActionKind { Pause, Resume, Quit, Step, Speed, Jump, Set, Screenshot, RecordStart, RecordStop, Layer, Move, Remove, Restore, Add, Plot };
enum class StepUnit { Tick, Bg };
enum class LiveParam { WPlan, WTaxon, Fear, E, Ep, Gain };
const char* live_param_name(LiveParam p);

struct ScriptAction {
  double at_s = 0;
  int line = 0;  // 1-based line in the script file (0: from the window)
  ActionKind kind = ActionKind::Pause;
  StepUnit unit = StepUnit::Tick;
  long count = 1;                  // step
  double value = 0;                // speed (infinity: max), jump time, set value
  LiveParam param = LiveParam::WPlan;
  std::string text;                // file, layer, resource label, plotted loop
  bool on = true;                  // layer
  double x_m = 0, y_m = 0;         // move, add
  ResourceType type = ResourceType::E;  // add
  int channel = 0;                 // plot
};

struct Script {
  std::string path;
  std::vector<ScriptAction> actions;
};

// The first tick number whose time is >= t_s (with a nanosecond of slack): an action at t_s
// fires once that tick is complete.
long ticks_at_or_after(double t_s, double tick_s);

inline constexpr double kMinSpeed = 0.1, kMaxSpeed = 1000;

// `check_layer(name, where)` throws InputError(where, ...) for an unknown layer (the renderer's
// parse_layers; the parser itself knows no GL).
using LayerCheck = std::function<void(const std::string& name, const std::string& where)>;

Script parse_script(const std::string& text, const std::string& path, const LayerCheck& check_layer);
// Reads and parses FILE (InputError(FILE, ...) if unreadable).
Script load_script(const std::string& path, const LayerCheck& check_layer);

// The script line of an action at `at_s` (parse_script reads it back as the same action): the
// window writes the user's actions with it (`animat view --log-actions FILE`).
std::string format_action(const ScriptAction& a, double at_s);

// Checks the script against the scene before anything runs: moved/removed labels exist (in
// the scene or added earlier), added labels are new, and, for a headless run, that no action
// waits while the run is paused (the clock is followed exactly: ticks of tick_s, bg_substeps
// BG steps per tick). InputError("FILE:LINE", ...).
void check_script(const Script& s, const world::Scene& scene, double tick_s, int bg_substeps, bool headless);

}  // namespace animat::sim
