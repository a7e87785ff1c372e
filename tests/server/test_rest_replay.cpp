// The REST fuzz target's in-process answers (tests/fuzz/rest_target.hpp): the same server code a
// connection reaches, and every input kept under tests/data/fuzz/rest (requests that once got a
// 5xx, and the crashes libFuzzer finds, kept with their fix) replayed in one process, in order.
#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "studio/server/studio_server.hpp"
#include "tests/fuzz/fuzz_targets.hpp"
#include "tests/fuzz/rest_target.hpp"
#include "tests/support/test_paths.hpp"

namespace {

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct TemporaryDirectory {
  std::filesystem::path path = std::filesystem::temp_directory_path() / ("sms-answer-" + std::to_string(::getpid()));
  TemporaryDirectory() { std::filesystem::create_directories(path); }
  ~TemporaryDirectory() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

}  // namespace

TEST_CASE("a request answered in process goes through the server's parsing, routes and error answers") {
  TemporaryDirectory data;
  sms::server::ServerOptions options;
  options.port = 0;
  options.data_dir = data.path;
  sms::server::StudioServer studio(options);
  const std::string info = studio.answer("GET /api/v1/info HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  CHECK(info.rfind("HTTP/1.1 200 ", 0) == 0);
  CHECK(info.find("Swarm Mission Studio") != std::string::npos);
  const std::string created = studio.answer(
      "POST /api/v1/arenas HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: 17\r\n\r\n{\"preset\": \"aac\"}");
  CHECK(created.rfind("HTTP/1.1 201 ", 0) == 0);
  CHECK(studio.answer("GET /api/v1/arenas/1 HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n").find("\"AAC\"") != std::string::npos);
  CHECK(studio.answer("GET /api/v1/arenas/9 HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n").rfind("HTTP/1.1 404 ", 0) == 0);
  CHECK(studio.answer("BREW /api/v1/info HTCPCP/1.0\r\n\r\n").rfind("HTTP/1.1 400 ", 0) == 0);
}

TEST_CASE("the REST fuzz target's kept inputs get no 5xx") {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(sms::test::source_dir() / "tests/data/fuzz/rest"))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 6);
  for (const auto& file : files) {
    CAPTURE(file.filename().string());
    CHECK_NOTHROW(sms::fuzz::rest(read_file(file)));
  }
}
