#include "studio/cli/serve_command.hpp"

#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <pthread.h>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "studio/cli/commands.hpp"
#include "studio/cli/sibling_program.hpp"
#include "studio/server/access_policy.hpp"
#include "studio/server/launched_design.hpp"
#include "studio/server/studio_server.hpp"

namespace sms::cli {

namespace {

struct ServeOptions {
  server::ServerOptions server;
  std::string web;
  std::string job_launch;
};

// The program a launch command starts, found as posix_spawnp will find it.
bool on_path(const std::string& program) {
  if (program.find('/') != std::string::npos) return access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && access((dir + "/" + program).c_str(), X_OK) == 0) return true;
  return false;
}

// --job-launch: its words, and the studio program beside this server as what the launcher runs.
bool configure_launch(ServeOptions& o, int& exit_code) {
  o.server.jobs.launch = server::split_launch_command(o.job_launch);
  if (o.server.jobs.launch.empty()) return true;
  if (!on_path(o.server.jobs.launch.front())) {
    std::cerr << "studio serve: --job-launch: cannot find '" << o.server.jobs.launch.front() << "' (not an executable on PATH)\n";
    exit_code = kExitBadInput;
    return false;
  }
  const std::filesystem::path studio = sibling_program("studio");
  if (studio.empty() || access(studio.c_str(), X_OK) != 0) {
    std::cerr << "studio serve: --job-launch: cannot find the studio program beside this server (" << studio.string() << ")\n";
    exit_code = kExitIo;
    return false;
  }
  o.server.jobs.studio_binary = studio.string();
  return true;
}

// SIGINT and SIGTERM are blocked in every thread and taken by one waiting thread, which
// stops the server cleanly: running jobs end as "interrupted" with their partial results.
sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

void serve(ServeOptions& o, int& exit_code) {
  const sigset_t signals = stop_signals();
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  if (o.web.empty()) {
    if (std::filesystem::is_directory(SMS_WEB_DIR)) o.server.web_dir = SMS_WEB_DIR;
  } else {
    o.server.web_dir = o.web;
  }
  if (!configure_launch(o, exit_code)) return;
  if (!server::is_loopback_host(o.server.host) && o.server.token.empty()) {
    std::cerr << "studio serve: binding " << o.server.host
              << " would let any machine that reaches it edit arenas and start jobs: give --token SECRET (every request must "
                 "then carry it) or bind 127.0.0.1\n";
    exit_code = kExitBadInput;
    return;
  }
  std::unique_ptr<server::StudioServer> studio;
  try {
    studio = std::make_unique<server::StudioServer>(o.server);
    studio->bind();
  } catch (const std::exception& e) {
    std::cerr << "studio serve: " << e.what() << "\n";
    exit_code = kExitIo;
    return;
  }
  const std::string host = o.server.host.find(':') != std::string::npos ? "[" + o.server.host + "]" : o.server.host;
  std::cout << "studio serve: http://" << host << ":" << studio->http_port() << " (WebSocket ws://" << host << ":" << studio->ws_port()
            << "), data in " << std::filesystem::absolute(o.server.data_dir).string() << std::endl;
  if (studio->interrupted_at_start() > 0)
    std::cout << "studio serve: " << studio->interrupted_at_start() << " job(s) left unfinished by the last run are marked interrupted"
              << std::endl;
  std::atomic<bool> signalled{false};
  std::thread waiter([&] {
    int signal = 0;
    sigwait(&signals, &signal);
    signalled.store(true);
    std::cout << "studio serve: stopping" << std::endl;
    studio->stop();
  });
  studio->run();
  // run() also returns when the HTTP server fails; wake the waiter so it can be joined.
  if (!signalled.load()) pthread_kill(waiter.native_handle(), SIGTERM);
  waiter.join();
  studio.reset();
}

}  // namespace

void configure_serve(CLI::App& app, int& exit_code) {
  CLI::App* cmd = &app;
  auto o = std::make_shared<ServeOptions>();
  cmd->add_option("--host", o->server.host, "Address to bind; anything but loopback needs --token")->capture_default_str();
  cmd->add_option("--port", o->server.port, "HTTP port (0: any free one, printed at start)")->check(CLI::Range(0, 65535))->capture_default_str();
  cmd->add_option("--ws-port", o->server.ws_port, "WebSocket port (default: --port + 1; any free one with --port 0)")->check(CLI::Range(0, 65535));
  cmd->add_option("--data", o->server.data_dir, "Directory of the SQLite store (created when missing)")->capture_default_str();
  cmd->add_option("--web", o->web, "Directory served at / (default: the studio's web/)");
  cmd->add_option("--token", o->server.token, "Secret every request and WebSocket upgrade must carry (Authorization: Bearer, or ?token=)");
  cmd->add_option("--allow-origin", o->server.extra_origins, "Another browser origin allowed to write and to open WebSockets");
  cmd->add_option("--jobs", o->server.jobs.concurrent, "Design jobs run at once (more wait in a queue)")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_option("--job-threads", o->server.jobs.threads_per_job, "Simulation threads per job, or per MPI rank with --job-launch (default: one per core)")->check(CLI::Range(1, 256));
  cmd->add_option("--job-launch", o->job_launch,
                  "Run each job as a separate design launched by this command, e.g. \"mpirun -n 8 --hostfile hosts\" (words split at "
                  "spaces; docs/cluster.md)");
  cmd->add_option("--max-body", o->server.max_body_bytes, "Largest request body in bytes (larger: 413)")->check(CLI::Range(1024, 1 << 30))->capture_default_str();
  cmd->add_option("--ws-queue", o->server.ws_queue, "Messages one WebSocket client may fall behind before it is dropped")
      ->check(CLI::Range(8, 1 << 20))
      ->capture_default_str();
  cmd->add_option("--simulate-max-runs", o->server.simulate.max_runs, "Most runs one POST /api/v1/simulate may ask for (the request thread runs them)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--simulate-max-length", o->server.simulate.max_length_s, "Longest run, in seconds, POST /api/v1/simulate may ask for")
      ->check(CLI::Range(0.1, 86400.0))
      ->capture_default_str();
  cmd->add_option("--http-threads", o->server.http_threads, "Threads answering HTTP requests (each keep-alive connection holds one while open)")->check(CLI::Range(1, 256))->capture_default_str();
  cmd->callback([o, &exit_code] {
    o->server.version = SMS_VERSION;
    serve(*o, exit_code);
  });
}

}  // namespace sms::cli
