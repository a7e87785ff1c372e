// studio: the Swarm Mission Studio command line.
#include <CLI/CLI.hpp>

#include "studio/cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Swarm Mission Studio -- design robot-swarm missions from arenas and demonstrations", "studio"};
  app.set_version_flag("--version", SMS_VERSION);
  app.require_subcommand(1);
  int exit_code = sms::cli::kExitOk;
  sms::cli::register_commands(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, version or the parse error
    return code == 0 ? 0 : 2;
  }
  return exit_code;
}
