// lancer's entry point: parse the command line, run one subcommand, map errors to exit codes
// (0 success, 1 runtime failure, 2 bad arguments or bad scene).
#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/version_info.h"
#include "lancer/core/error.h"

#include <cstdio>
#include <exception>
#include <map>
#include <string>

// NOLINTNEXTLINE(bugprone-exception-escape): only building the CLI (fixed option tables) can throw outside the try blocks
int main(int argc, char** argv) {
  CLI::App app{"lancer: a Whitted ray tracer (Embree, OpenImageIO). Renders scene files to EXR/PNG/JPEG.", "lancer"};
  app.set_version_flag("--version", [] { return lancer::app::version_text(); }, "Print the version, commit and library versions");
  app.require_subcommand(0, 1);

  std::map<std::string, lancer::app::Command> commands;
  commands["render"] = lancer::app::add_render_command(app);
  commands["info"] = lancer::app::add_info_command(app);
  commands["compare"] = lancer::app::add_compare_command(app);
  commands["merge"] = lancer::app::add_merge_command(app);
  commands["bench"] = lancer::app::add_bench_command(app);
  lancer::app::require_finite_numbers(&app);
  std::vector<std::string> names;
  for (const auto& [name, run] : commands) names.push_back(name);
  const std::string sub = lancer::app::subcommand_of(argc, argv, names);
  const std::string help = sub.empty() ? "lancer --help" : "lancer " + sub + " --help";

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "error: %s\nRun '%s' for usage.\n", e.what(), help.c_str());
    return 2;
  }
  if (app.get_subcommands().empty()) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  }
  try {
    return commands.at(app.get_subcommands().front()->get_name())();
  } catch (const lancer::SceneError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const lancer::UsageError& e) {
    std::fprintf(stderr, "error: %s\nRun '%s' for usage.\n", e.what(), help.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
