// The `animat bg` trace: drives one loop (dorsal, ventral) or the coupled pair with a
// salience schedule and records every nucleus of every channel.
//
// Output columns: t, then for each loop present (dorsal first), for each nucleus in the order
// d1,d2,stn,gp,ep,vl,trn,p, for each channel k: "<loop>.<nucleus>.<k>"; then
// "dorsal.selected" (channel or -1) if the dorsal loop is present and "ventral.heading_deg"
// (empty when nothing is selected) if the ventral loop is present. t is the time at the end
// of the step, printed as the shortest text that reads back to the same double.
#pragma once
#include <atomic>
#include <functional>
#include <string>
#include <string_view>

#include "bg/presets.hpp"
#include "bg/schedule.hpp"

namespace animat::bg {

enum class LoopKind { Dorsal, Ventral, Coupled };

// What an observer (the renderer's capture) sees once before the first step (step 0, t = 0)
// and after every step: the loop states and the saliences that drove the step (persistence
// included). Pointers are null for an absent loop and valid only during the call.
struct TraceStep {
  long step = 0;
  double t_s = 0;
  const LoopState* dorsal = nullptr;
  const LoopState* ventral = nullptr;
  const Eigen::ArrayXd* dorsal_salience = nullptr;
  const Eigen::ArrayXd* ventral_salience = nullptr;
};

struct TraceOptions {
  LoopKind loop = LoopKind::Dorsal;
  double duration_s = 1.0;
  double dt_s = 0.001;
  long every = 1;             // one output row every `every` steps
  bool persistence = false;   // add the preset's persistence terms w * y_P to the saliences
  BgPreset preset;
  // Optional; returning false stops the trace after that step. Called at every step (the
  // capture's), so leave it empty when nothing watches: the trace's own per-step work is the
  // two loops' steps, the schedule's row and the stop flag below; the rest is done only at
  // the rows written.
  std::function<bool(const TraceStep&)> observer;
  // Optional; once true, the trace stops after the current step (e.g. core/stop.hpp's flag).
  const std::atomic<bool>* stop = nullptr;
};

struct TraceResult {
  long steps = 0;        // steps run
  bool stopped = false;  // the observer or the stop flag stopped the trace early
};

// Checks the options against the schedule: InputError naming the option or the file.
void validate(const TraceOptions& opt, const Schedule& sched);

// Validates (as above), then runs and streams the CSV text to `sink` in chunks.
TraceResult run_trace(const TraceOptions& opt, const Schedule& sched,
               const std::function<void(std::string_view)>& sink);

LoopKind parse_loop_kind(const std::string& s);  // InputError for unknown names

}  // namespace animat::bg
