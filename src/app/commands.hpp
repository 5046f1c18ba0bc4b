// Subcommand registration. Each subcommand adds itself to the CLI11 app and sets `run`
// to the action executed after a successful parse.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace animat::app {

using Action = std::function<int()>;

void add_bg_command(CLI::App& app, Action& run);

}  // namespace animat::app
