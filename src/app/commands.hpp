// Subcommand registry. Each cmd_*.cpp defines one `static const Registrar r{"name", add_fn};`
// that adds its subcommand to the CLI11 app and, in the subcommand's CLI11 callback (so only
// when that subcommand was given), sets the action to run after a successful parse.
// Registration order is the order of the --help listing (sorted by name).
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace animat::app {

using Action = std::function<int()>;
using AddCommand = void (*)(CLI::App& app, Action& run);

struct Registrar {
  Registrar(const char* name, AddCommand add);
};

// Adds every registered subcommand to `app`.
void add_all_commands(CLI::App& app, Action& run);

}  // namespace animat::app
