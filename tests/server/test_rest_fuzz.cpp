// Mutated requests against a real `studio serve`: bodies, paths, query strings and headers of
// every write route, from valid requests. Whatever arrives, the server answers without a 5xx,
// keeps answering, and a request that got no 2xx changes nothing stored. Bounded in requests
// and in time.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/server/api_client.hpp"
#include "tests/support/mutate_text.hpp"
#include "tests/server/server_process.hpp"
#include "tests/support/test_paths.hpp"

using namespace sms::test;

namespace {

// A small deterministic generator: the test is the same on every run.
struct Mixer {
  std::uint64_t state;
  std::uint64_t next() {
    state += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
};

const char* const kAwkward[] = {"-1", "0", "1e308", "1e400", "-2e999", "1e-320", "\"x\"", "null", "[]", "{}", "true",
                                "99999999999999999999", "-0", "3.5", "\"black\"", "\"\\u0000\"", "\"\\ud800\"", "[[[[[[]]]]]]", ",", "\""};

std::string mutate(const std::string& text, Mixer& rng) { return mutate_text(text, rng, kAwkward, "{}[],:\"/=-.0123456789e"); }

std::string source_file(const std::string& path) {
  std::ifstream in(sms::test::source_dir() / path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Route {
  std::string method, path, body;
};

// What the store holds, as the API shows it: every arena with its revision and document, the
// builds and how many jobs there are.
std::string stored(Api& api) {
  const Reply arenas = api.get("/api/v1/arenas");
  const Reply builds = api.get("/api/v1/builds");
  const Reply jobs = api.get("/api/v1/jobs");
  REQUIRE(arenas.status == 200);
  REQUIRE(jobs.status == 200);
  REQUIRE(jobs.body["jobs"].is_array());
  // A job's status and progress move on by themselves; what a request could change is how many there are.
  return arenas.text + "\n" + builds.text + "\n" + std::to_string(jobs.body["jobs"].size()) + " jobs";
}

std::int64_t revision_of(Api& api, const std::string& arena) {
  const Reply r = api.get(arena);
  REQUIRE(r.status == 200);
  return r.body["revision"].get<std::int64_t>();
}

}  // namespace

TEST_CASE("mutated requests to every write route get no 5xx, and those refused change nothing stored") {
  TempDir data;
  ServerProcess server(data.path());
  Api api(server.http_port());
  const Reply created = api.post("/api/v1/arenas", json{{"preset", "aac"}});
  REQUIRE(created.status == 201);
  const int id = created.body["id"].get<int>();
  const std::string arena = "/api/v1/arenas/" + std::to_string(id);
  const std::string document = source_file("assets/missions/aac.json");
  const std::vector<Route> routes = {
      {"POST", "/api/v1/arenas", R"({"preset": "aac", "name": "fuzzed"})"},
      {"POST", "/api/v1/arenas", document},
      {"PUT", arena, document},
      {"PATCH", arena, R"({"mission": {"robots": 10, "length_s": 60, "name": "patched"}})"},
      {"POST", arena + "/patches", R"({"kind": "disk", "center": [0.5, 0], "diameter": 0.3, "color": "black"})"},
      {"PATCH", arena + "/patches/1", R"({"center": [0.4, 0.1]})"},
      {"POST", arena + "/obstacles", R"({"center": [0.3, -0.3], "length": 0.4, "orientation_deg": 30, "thickness": 0.05, "height": 0.2})"},
      {"POST", arena + "/demonstrations", R"({"name": "two", "robots": [{"position": [0, 0.6], "heading_deg": 0}, {"position": [0.1, 0.6], "heading_deg": 90}]})"},
      {"POST", arena + "/builds", R"({"name": "fuzz_build"})"},
      {"POST", "/api/v1/import", document},
      {"POST", "/api/v1/simulate", R"({"arena_id": )" + std::to_string(id) + R"(, "fsm_config": "--nstates 1 --s0 0 --rwm0 50", "seed": 3, "runs": 1, "length_s": 1})"},
      {"POST", "/api/v1/jobs", R"({"method": "chocolate", "arena_id": )" + std::to_string(id) + R"(, "budget": 40, "seed": 1, "length_s": 1})"},
  };
  Mixer rng{20261217};
  std::string before = stored(api);
  const auto start = std::chrono::steady_clock::now();
  int sent = 0, accepted = 0, server_errors = 0, unanswered = 0;
  while (sent < 4000 && std::chrono::steady_clock::now() - start < std::chrono::seconds(20)) {
    const Route& route = routes[rng.below(routes.size())];
    std::string path = route.path, body = route.body;
    httplib::Headers headers = {{"If-Match", "\"" + std::to_string(revision_of(api, arena)) + "\""}};
    switch (rng.below(8)) {
      case 0: path = mutate(path, rng); break;
      case 1: path += "?" + mutate("revision=1&width=800&x=iterations", rng); break;
      case 2: headers = {{"If-Match", mutate(headers.begin()->second, rng)}}; break;
      case 3: headers.emplace("Content-Type", mutate("application/json", rng)); break;
      default: body = mutate(body, rng); break;
    }
    const Reply r = api.send(route.method, path, body, headers);
    ++sent;
    INFO(route.method, " ", path, "\n", body.substr(0, 400), "\n-> ", r.status, " ", r.text.substr(0, 400));
    if (r.status == 0) {  // no answer: a request line the client could not send, or a closed connection
      ++unanswered;
      REQUIRE(api.get("/api/v1/info").status == 200);  // the server is still there
      continue;
    }
    if (r.status >= 500) ++server_errors;
    CHECK(r.status < 500);
    if (r.status >= 200 && r.status < 300) {
      ++accepted;
      // A design job accepted by the fuzzing is not left to run.
      if (route.path == "/api/v1/jobs" && r.body.is_object() && r.body.contains("id"))
        api.post("/api/v1/jobs/" + std::to_string(r.body["id"].get<int>()) + "/cancel", std::string("{}"));
      before = stored(api);
      continue;
    }
    const std::string after = stored(api);
    if (after != before) {
      std::size_t at = 0;
      while (at < after.size() && at < before.size() && after[at] == before[at]) ++at;
      const std::size_t from = at > 120 ? at - 120 : 0;
      FAIL_CHECK("a refused request changed the store near: ", before.substr(from, 240), "\n  now: ", after.substr(from, 240));
    }
    before = after;
  }
  MESSAGE(sent << " mutated requests, " << accepted << " accepted, " << server_errors << " answered 5xx, " << unanswered << " unanswered");
  CHECK(unanswered < sent / 10);
  CHECK(sent >= 100);
  CHECK(server_errors == 0);
  CHECK(api.get("/api/v1/info").status == 200);
}
