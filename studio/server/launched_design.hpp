#pragma once
// A design run as a separate process -- typically `mpirun -n K ... studio design -
// --json-lines ...` -- fed the arena on stdin, its JSON lines read as they come. The server
// uses it for jobs when `studio serve --job-launch` is given (docs/cluster.md).
#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace sms::server {

class LaunchedDesign {
 public:
  // Starts argv[0] (searched in PATH) in a process group of its own. Throws
  // std::runtime_error naming the program when it cannot be started.
  LaunchedDesign(const std::vector<std::string>& argv, std::string stdin_text);
  ~LaunchedDesign();  // a process still running is killed with its group
  LaunchedDesign(const LaunchedDesign&) = delete;
  LaunchedDesign& operator=(const LaunchedDesign&) = delete;

  struct Ended {
    int exit_code = -1;  // -1 when ended by a signal
    int signal = 0;
    std::string stderr_tail;  // its last lines, for the job's error message
  };
  // Feeds stdin, hands each stdout line to on_line, and returns when the process has ended.
  Ended run(const std::function<void(std::string_view line)>& on_line);
  // From any thread: SIGUSR1 (the design stops and writes its partial result; mpirun
  // forwards it to the ranks); the group is killed if it has not ended after `grace`.
  void request_stop(std::chrono::seconds grace = std::chrono::seconds(60));

 private:
  pid_t pid_ = -1;
  int stdin_ = -1, stdout_ = -1, stderr_ = -1;
  std::string stdin_text_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<std::int64_t> grace_seconds_{60};
};

// "mpirun -n 4 --hostfile hosts" -> its words (split at spaces; no shell quoting).
std::vector<std::string> split_launch_command(std::string_view text);

}  // namespace sms::server
