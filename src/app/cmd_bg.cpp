// `animat bg`: trace the GPR loops under a salience schedule (see bg/trace.hpp), and
// optionally watch them: --video streams an MP4 of the dorsal bars and the ventral polar panel,
// --frames writes one PNG + JSON per chosen step (render/capture.hpp). The default --speed is
// 0.1 simulated second per video second (slow motion): the loops settle within ~0.1 s.
// SIGINT/SIGTERM stop the trace after the current step: the CSV holds every row up to it, the
// video and frames are finalised, exit 130 / 143. A killed process leaves the CSV's .partial
// holding the rows of every 1 MB chunk bg/trace.cpp handed over (the last may be cut).
#include <cstdio>
#include <memory>
#include <string>

#include "app/capture_cli.hpp"
#include "app/commands.hpp"
#include "app/gfx.hpp"
#include "bg/trace.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/stop.hpp"

namespace animat::app {

namespace {

void add_bg_command(CLI::App& app, Action& run) {
  struct Args {
    std::string loop = "dorsal", saliences, preset = "paper", out;
    double duration = 0, dt = 0.001;
    double tau = 0;  // 0: the preset's
    long every = 1;
    bool persistence = false;
  };
  auto a = std::make_shared<Args>();
  auto cap = std::make_shared<CaptureCli>();
  CLI::App* sub = app.add_subcommand("bg", "Trace the basal-ganglia loops under a salience schedule");
  sub->add_option("--loop", a->loop, "dorsal | ventral | coupled")->required();
  sub->add_option("--saliences", a->saliences, "CSV schedule: t,d0..d{N-1},v0..v{M-1}")->required();
  sub->add_option("--duration", a->duration, "simulated seconds")->required();
  sub->add_option("--dt", a->dt, "integration step in seconds (0 < dt <= tau)")->capture_default_str();
  sub->add_option("--every", a->every, "write one row every K steps")->capture_default_str();
  sub->add_option("--preset", a->preset, "parameter preset: paper | gpr40")->capture_default_str();
  sub->add_option("--tau", a->tau, "override the preset's time constant tau (s)");
  sub->add_flag("--persistence", a->persistence,
                "add the appendix's thalamo-cortical persistence terms (0.4 P dorsal, 0.2 P ventral) to the saliences");
  sub->add_option("--out", a->out, "output CSV")->required();
  add_capture_options(sub, *cap, "--frames-every", 0.1);
  // Set the action only when this subcommand is the one parsed (several commands register).
  sub->callback([a, cap, &run] { run = [a, cap]() {
    const stop::StopScope stop_scope;
    bg::TraceOptions opt;
    opt.loop = bg::parse_loop_kind(a->loop);
    opt.preset = bg::preset(a->preset);
    if (a->tau != 0) {
      if (!(a->tau > 0)) throw InputError("--tau", "expected a positive time constant in seconds");
      opt.preset.gpr.tau_s = a->tau;
    }
    opt.duration_s = a->duration;
    opt.dt_s = a->dt;
    opt.every = a->every;
    opt.persistence = a->persistence;
    const bg::Schedule sched = bg::load_schedule(a->saliences);
    bg::validate(opt, sched);  // before any output exists
    opt.stop = &stop::flag();
    // With --video or --frames the render module's capture (app/gfx.hpp) observes every step;
    // without, nothing does (bg/trace.hpp).
    std::unique_ptr<gfx::BgCapture> capture;
    if (cap->enabled()) {
      capture = gfx::module().bg_capture(*cap, opt.duration_s, opt.preset.readout);
      opt.observer = [&capture](const bg::TraceStep& ts) {
        capture->observe(ts);
        return true;
      };
    }
    AtomicFile out(a->out);  // removed again if anything below throws
    const bg::TraceResult r = bg::run_trace(opt, sched, [&](std::string_view s) { out.write(s); });
    if (capture) capture->finish();
    auto report_capture = [&](std::FILE* f) {
      if (!capture) return;
      if (!cap->video.empty())
        std::fprintf(f, "animat bg: wrote video %s (%ld frames, %s)\n", cap->video.c_str(), capture->video_frames(),
                     capture->codec_name().c_str());
      if (!cap->frames.empty())
        std::fprintf(f, "animat bg: wrote %ld PNG frames and frames.csv in %s\n", capture->png_frames(), cap->frames.c_str());
    };
    out.commit();
    if (r.stopped) {
      std::fprintf(stderr, "animat bg: interrupted by a signal at t = %g s; wrote %s up to then\n", r.steps * opt.dt_s, a->out.c_str());
      report_capture(stderr);
      return stop::exit_code();
    }
    std::printf("animat bg: wrote %s\n", a->out.c_str());
    report_capture(stdout);
    return 0;
  }; });
}

const Registrar registrar{"bg", add_bg_command};

}  // namespace
}  // namespace animat::app
