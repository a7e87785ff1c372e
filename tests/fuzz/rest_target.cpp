#include "tests/fuzz/rest_target.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "studio/server/studio_server.hpp"
#include "tests/fuzz/fuzz_targets.hpp"

namespace sms::fuzz {

namespace {

std::filesystem::path& data_directory() {
  static std::filesystem::path dir;
  return dir;
}

void remove_data_directory() {
  std::error_code ec;
  if (!data_directory().empty()) std::filesystem::remove_all(data_directory(), ec);
}

// One server for the whole process, its store in a fresh temporary directory: what one input
// stores (an arena, a job) is there for the next, as on a real server. Never destroyed: its job
// workers may still run when the process ends.
server::StudioServer& studio() {
  static server::StudioServer* const instance = [] {
    std::string dir = (std::filesystem::temp_directory_path() / "sms-fuzz-rest-XXXXXX").string();
    if (!mkdtemp(dir.data())) throw std::runtime_error("cannot make a temporary directory for the fuzzed server's store");
    data_directory() = dir;
    std::atexit(remove_data_directory);
    server::ServerOptions options;
    options.port = 0;
    options.data_dir = dir;
    options.jobs.concurrent = 1;
    options.jobs.threads_per_job = 1;
    // The request's own thread simulates: small enough that no input takes seconds.
    options.simulate.max_runs = 2;
    options.simulate.max_length_s = 5;
    return new server::StudioServer(options);
  }();
  return *instance;
}

int status_of(const std::string& response) {
  // "HTTP/1.1 200 OK\r\n..."
  if (response.size() < 12 || response.compare(0, 5, "HTTP/") != 0) return 0;
  return std::atoi(response.c_str() + 9);
}

std::string first_line(std::string_view text) {
  const std::string line(text.substr(0, std::min(text.find('\r'), std::min(text.find('\n'), std::size_t{200}))));
  return line;
}

// A job the input created is cancelled at once: the fuzzer asks for designs faster than one
// core runs them, and a queue of them would slow every later input.
void cancel_created_job(const std::string& response) {
  const std::size_t body = response.find("\r\n\r\n");
  if (body == std::string::npos) return;
  const auto json = nlohmann::json::parse(response.substr(body + 4), nullptr, false);
  if (!json.is_object() || !json.contains("id") || !json["id"].is_number_integer()) return;
  const std::string cancel = "POST /api/v1/jobs/" + std::to_string(json["id"].get<long long>()) + "/cancel HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 0\r\n\r\n";
  studio().answer(cancel);
}

}  // namespace

void rest(std::string_view request) {
  const std::string response = studio().answer(request);
  const int status = status_of(response);
  if (status >= 500)
    throw InvariantBroken("REST: " + first_line(response) + " for " + first_line(request) + "\n" + response.substr(0, 2000));
  if (status == 202 && request.substr(0, 5) == "POST ") cancel_created_job(response);
}

}  // namespace sms::fuzz
