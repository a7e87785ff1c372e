// studio: the Swarm Mission Studio command line.
#include <CLI/CLI.hpp>

#include "studio/cli/commands.hpp"
#include "studio/cli/fsm_config_argv.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Swarm Mission Studio -- design robot-swarm missions from arenas and demonstrations", "studio"};
  app.set_version_flag("--version", SMS_VERSION);
  app.require_subcommand(1);
  int exit_code = sms::cli::kExitOk;
  sms::cli::register_commands(app, exit_code);
  const std::vector<std::string> words = sms::cli::join_fsm_config_words(argc, argv);
  std::vector<const char*> args;
  for (const std::string& w : words) args.push_back(w.c_str());
  try {
    app.parse(static_cast<int>(args.size()), args.data());
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, version or the parse error
    return code == 0 ? 0 : 2;
  }
  return exit_code;
}
