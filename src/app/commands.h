// The lancer subcommands, each registered on the CLI11 app by main.cpp.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace lancer::app {

/// Adds a subcommand to app; the returned function runs it and returns the exit code.
using Command = std::function<int()>;

Command add_render_command(CLI::App& app);
Command add_info_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_merge_command(CLI::App& app);
Command add_bench_command(CLI::App& app);

}  // namespace lancer::app
