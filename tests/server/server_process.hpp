#pragma once
// A real `studio serve` for the integration tests: started on port 0 with its own --data,
// its ports read back from the line it prints, stopped (or killed) by the test.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace sms::test {

// A fresh, empty directory under the system's temporary directory, removed at destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

class ServerProcess {
 public:
  // Throws std::runtime_error when the server does not announce its ports within 30 s.
  ServerProcess(const std::filesystem::path& data, const std::vector<std::string>& extra_args = {});
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  int http_port() const { return http_port_; }
  int ws_port() const { return ws_port_; }
  // SIGTERM and wait; returns the exit status.
  int stop();
  // SIGKILL and wait: the process gets no chance to clean up.
  void kill_hard();

 private:
  pid_t pid_ = -1;
  int output_ = -1;  // kept open: the server may print more, and a closed pipe would kill it
  int http_port_ = 0, ws_port_ = 0;
};

// Runs `studio serve ARGS` to its end and returns its exit status; stderr goes to `error`.
int run_serve_to_end(const std::vector<std::string>& args, std::string& error);

}  // namespace sms::test
