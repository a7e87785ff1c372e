// studio-serve: `studio serve`, a program of its own so that the server's libraries load only
// for it (studio/cli/sibling_program.hpp); `studio serve ARGS` runs `studio-serve ARGS`.
#include <CLI/CLI.hpp>

#include "studio/cli/commands.hpp"
#include "studio/cli/serve_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Run the web studio: REST API, WebSocket and the browser editor, with a SQLite store", "studio serve"};
  app.set_version_flag("--version", SMS_VERSION);
  int exit_code = sms::cli::kExitOk;
  sms::cli::configure_serve(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, version or the parse error
    return code == 0 ? 0 : 2;
  }
  return exit_code;
}
