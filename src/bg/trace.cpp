#include "bg/trace.hpp"

#include <cmath>
#include <numbers>

#include "core/csv.hpp"
#include "core/errors.hpp"

namespace animat::bg {

LoopKind parse_loop_kind(const std::string& s) {
  if (s == "dorsal") return LoopKind::Dorsal;
  if (s == "ventral") return LoopKind::Ventral;
  if (s == "coupled") return LoopKind::Coupled;
  throw InputError("--loop", "unknown loop '" + s + "' (expected dorsal, ventral or coupled)");
}

namespace {

void header_for(std::string& out, std::string_view loop, int channels) {
  for (int n = 0; n < kNucleusCount; ++n)
    for (int k = 0; k < channels; ++k) {
      out += ',';
      out += loop;
      out += '.';
      out += kNucleusNames[n];
      out += '.';
      out += std::to_string(k);
    }
}

void values_for(std::string& out, const LoopState& s) {
  for (int n = 0; n < kNucleusCount; ++n)
    for (Eigen::Index k = 0; k < s.y[n].size(); ++k) {
      out += ',';
      append_double(out, s.y[n][k]);
    }
}

}  // namespace

void validate(const TraceOptions& opt, const Schedule& sched) {
  const bool has_d = opt.loop != LoopKind::Ventral;
  const bool has_v = opt.loop != LoopKind::Dorsal;
  if (has_d && sched.dorsal_channels == 0)
    throw InputError(location(sched.file, 1), "bad header: this loop needs dorsal columns d0,d1,...");
  if (has_v && sched.ventral_channels == 0)
    throw InputError(location(sched.file, 1), "bad header: this loop needs ventral columns v0,v1,...");
  if (!(opt.dt_s > 0) || opt.dt_s > opt.preset.gpr.tau_s)
    throw InputError("--dt", "expected 0 < dt <= tau (" + std::to_string(opt.preset.gpr.tau_s) +
                                 " s), got " + std::to_string(opt.dt_s));
  if (!(opt.duration_s > 0) || !std::isfinite(opt.duration_s))
    throw InputError("--duration", "expected a positive number of seconds");
  if (opt.every < 1) throw InputError("--every", "expected an integer >= 1");
  const long steps = std::lround(opt.duration_s / opt.dt_s);
  if (steps < 1) throw InputError("--duration", "shorter than one step of dt");
}

TraceResult run_trace(const TraceOptions& opt, const Schedule& sched,
               const std::function<void(std::string_view)>& sink) {
  validate(opt, sched);
  const bool has_d = opt.loop != LoopKind::Ventral;
  const bool has_v = opt.loop != LoopKind::Dorsal;
  const long steps = std::lround(opt.duration_s / opt.dt_s);

  CoupledModel model;
  if (has_d) model.dorsal = LoopModel(opt.preset.gpr, LateralShape::Uniform, sched.dorsal_channels, opt.dt_s);
  if (has_v) model.ventral = LoopModel(opt.preset.gpr, LateralShape::Circular, sched.ventral_channels, opt.dt_s);
  LoopState ds, vs;
  if (has_d) ds.reset(model.dorsal);
  if (has_v) vs.reset(model.ventral);

  std::string out;
  out.reserve(1 << 20);
  out += 't';
  if (has_d) header_for(out, "dorsal", sched.dorsal_channels);
  if (has_v) header_for(out, "ventral", sched.ventral_channels);
  if (has_d) out += ",dorsal.selected";
  if (has_v) out += ",ventral.heading_deg";
  out += '\n';

  const double wd = opt.persistence ? opt.preset.dorsal_persistence : 0.0;
  const double wv = opt.persistence ? opt.preset.ventral_persistence : 0.0;
  Eigen::ArrayXd sd, sv;
  if (has_d) sd.resize(sched.dorsal_channels);
  if (has_v) sv.resize(sched.ventral_channels);
  // The schedule's row plus w * y_P, element by element (the arithmetic of the Eigen
  // expression it replaces); without persistence only when the row changes.
  auto add = [](const Eigen::ArrayXd& row, double w, const Eigen::ArrayXd& p, Eigen::ArrayXd& out) {
    for (Eigen::Index k = 0; k < out.size(); ++k) out[k] = row[k] + w * p[k];
  };
  // The schedule's row at step i, walked forward from the previous step's since i only grows; the
  // saliences are added again only when it changes (or at every step with persistence, whose
  // term moves).
  size_t row = 0, last_row = static_cast<size_t>(-1);
  auto saliences = [&](long i) {
    row = sched.row_at(i * opt.dt_s, row);
    if (row == last_row && !opt.persistence) return;
    last_row = row;
    if (has_d) add(sched.dorsal[row], wd, ds.y[P], sd);
    if (has_v) add(sched.ventral[row], wv, vs.y[P], sv);
  };
  auto observe = [&](long step) {
    const bool stop = opt.stop && opt.stop->load(std::memory_order_relaxed);
    if (!opt.observer) return !stop;
    TraceStep ts;
    ts.step = step;
    ts.t_s = step * opt.dt_s;
    if (has_d) ts.dorsal = &ds, ts.dorsal_salience = &sd;
    if (has_v) ts.ventral = &vs, ts.ventral_salience = &sv;
    return opt.observer(ts) && !stop;
  };
  TraceResult result;
  saliences(0);
  if (!observe(0)) {
    result.stopped = true;
    sink(out);
    return result;
  }
  long until_row = opt.every;  // steps until the next row written
  for (long i = 0; i < steps; ++i) {
    saliences(i);
    // Synchronous coupling: the ventral EP/SNr reads the dorsal STN of the previous step.
    const double dorsal_stn = has_d ? ds.y[STN].sum() : 0.0;
    if (has_d) step(model.dorsal, ds, sd, 0.0);
    if (has_v)
      step(model.ventral, vs, sv, opt.loop == LoopKind::Coupled ? model.ventral.params().w_trans_stn * dorsal_stn : 0.0);

    result.steps = i + 1;
    const bool go_on = observe(i + 1);
    if (!go_on) result.stopped = true;
    if (--until_row != 0) {
      if (!go_on) break;
      continue;
    }
    until_row = opt.every;
    append_double(out, (i + 1) * opt.dt_s);
    if (has_d) values_for(out, ds);
    if (has_v) values_for(out, vs);
    if (has_d) {
      out += ',';
      out += std::to_string(dorsal_select(ds.y[EP], opt.preset.readout.dorsal_threshold));
    }
    if (has_v) {
      out += ',';
      if (auto h = ventral_heading_rad(vs.y[EP], opt.preset.readout.ventral_threshold))
        append_double(out, *h * 180.0 / std::numbers::pi);
    }
    out += '\n';
    if (out.size() > (1u << 20) - 16384) {
      sink(out);
      out.clear();
    }
    if (!go_on) break;
  }
  sink(out);
  return result;
}

}  // namespace animat::bg
