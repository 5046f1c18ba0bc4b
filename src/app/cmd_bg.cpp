// `animat bg`: trace the GPR loops under a salience schedule (see bg/trace.hpp).
#include <cstdio>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "bg/trace.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"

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
  // Set the action only when this subcommand is the one parsed (several commands register).
  sub->callback([a, &run] { run = [a]() {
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
    AtomicFile out(a->out);  // removed again if anything below throws
    bg::run_trace(opt, sched, [&](std::string_view s) { out.write(s); });
    out.commit();
    std::printf("animat bg: wrote %s\n", a->out.c_str());
    return 0;
  }; });
}

const Registrar registrar{"bg", add_bg_command};

}  // namespace
}  // namespace animat::app
