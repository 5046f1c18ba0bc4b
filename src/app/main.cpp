// `animat`: the command-line entry point. Parses the subcommand, runs it, and turns every
// InputError into one line on stderr with exit code 2 (no half-written output: commands write
// through AtomicFile). A command stopped by SIGINT or SIGTERM exits with 130 or 143.
#include <cstdio>
#include <exception>
#include <map>

#include "app/commands.hpp"
#include "core/errors.hpp"
#include "core/stop.hpp"

namespace animat::app {

static std::map<std::string, AddCommand>& registry() {
  static std::map<std::string, AddCommand> r;  // function-local: safe from init order
  return r;
}

Registrar::Registrar(const char* name, AddCommand add) { registry()[name] = add; }

void add_all_commands(CLI::App& app, Action& run) {
  for (auto& [name, add] : registry()) add(app, run);
}

}  // namespace animat::app

int main(int argc, char** argv) {
  CLI::App app{"animat: basal-ganglia action selection and navigation (Girard et al. 2005)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "animat 0.1.0");
  animat::app::Action run;
  animat::app::add_all_commands(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "animat: error: %s (see animat --help)\n", animat::one_line(e.what()).c_str());
    return animat::kExitBadInput;
  }
  try {
    const int rc = run ? run() : 0;
    // Stopped by SIGINT/SIGTERM (core/stop.hpp) with its files finalised: 128 + the signal.
    return rc == 0 && animat::stop::requested() ? animat::stop::exit_code() : rc;
  } catch (const animat::InputError& e) {
    std::fprintf(stderr, "animat: error: %s\n", animat::one_line(e.what()).c_str());
    return animat::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "animat: internal error: %s\n", animat::one_line(e.what()).c_str());
    return 1;
  }
}
