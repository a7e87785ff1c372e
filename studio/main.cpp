// studio: the Swarm Mission Studio command line.
#include <CLI/CLI.hpp>

#include <iostream>

#include "studio/cli/commands.hpp"
#include "studio/cli/fsm_config_argv.hpp"
#ifdef SMS_HAVE_MPI
#include "studio/cluster/mpi_worker.hpp"
#endif

int main(int argc, char** argv) {
#ifdef SMS_HAVE_MPI
  // Under mpirun every rank runs this program: rank 0 the command, the others its runs.
  std::unique_ptr<sms::cluster::MpiWorld> world;
  try {
    world = sms::cluster::start_world_if_launched();
  } catch (const std::exception& e) {
    std::cerr << "studio: " << e.what() << "\n";
    return 1;
  }
  if (world && world->rank() != 0) return sms::cluster::run_worker(*world);
#endif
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
