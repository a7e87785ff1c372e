#pragma once
// How a job's design runs: in this process on a thread pool, or launched as `studio design
// --json-lines` (serve --job-launch), and what it leaves.
#include <string>

namespace sms::server {

// What a design leaves: its result (the partial one when stopped) and whether it was stopped.
struct DesignEnd {
  std::string result_json;
  bool stopped = false;
};

}  // namespace sms::server
