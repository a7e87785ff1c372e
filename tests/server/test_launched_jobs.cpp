// Jobs run as separate processes (studio serve --job-launch): the launched design's JSON lines
// become the job's events and result, exactly as a design run inside the server. `env` is the
// launcher here (it runs the rest of the line); tests/cluster runs the same with mpirun.
#include <doctest/doctest.h>

#include <chrono>
#include <thread>

#include "tests/server/api_client.hpp"
#include "tests/server/server_process.hpp"
#include "tests/server/ws_client.hpp"

using namespace sms::test;

namespace {

int short_aac(Api& api) {
  const Reply created = api.post("/api/v1/arenas", json{{"preset", "aac"}});
  REQUIRE(created.status == 201);
  const int id = created.body["id"].get<int>();
  REQUIRE(api.patch("/api/v1/arenas/" + std::to_string(id), json{{"mission", {{"length_s", 8.0}}}}, Api::at(1)).status == 200);
  return id;
}

bool final_status(const std::string& s) { return s == "finished" || s == "failed" || s == "cancelled" || s == "interrupted"; }

// The job once it has ended (polling its REST view).
json wait_for_end(Api& api, int id, int seconds = 180) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  for (;;) {
    const Reply r = api.get("/api/v1/jobs/" + std::to_string(id));
    REQUIRE(r.status == 200);
    if (final_status(r.body["status"].get<std::string>())) return r.body;
    REQUIRE(std::chrono::steady_clock::now() < until);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

int start_job(Api& api, const json& body) {
  const Reply job = api.post("/api/v1/jobs", body);
  REQUIRE(job.status == 202);
  return job.body["id"].get<int>();
}

json result_without_time(Api& api, int id) {
  Reply r = api.get("/api/v1/jobs/" + std::to_string(id) + "/result");
  REQUIRE(r.status == 200);
  r.body.erase("seconds");
  return r.body;
}

json events_of(const json& job) {
  json out = json::array();
  for (const auto& e : job["events"]) out.push_back(e["event"]);
  return out;
}

}  // namespace

TEST_CASE("a launched job gives the in-process job's events and result, for irace, EvoStick and Demonstration-Cho, plain and robust") {
  TempDir here_data, launched_data;
  ServerProcess here(here_data.path());
  ServerProcess launched(launched_data.path(), {"--job-launch", "env"});
  Api a(here.http_port()), b(launched.http_port());
  const int arena_a = short_aac(a), arena_b = short_aac(b);
  for (const json& settings : {json{{"method", "chocolate"}, {"budget", 300}, {"seed", 7}, {"evaluate", 3}, {"test_type", "t-test"}},
                               json{{"method", "evostick"}, {"budget", 200}, {"seed", 2}},
                               json{{"method", "demo-cho"}, {"budget", 100}, {"iterations", 2}, {"seed", 3}, {"evaluate", 2}, {"evaluate_seed", 40}},
                               json{{"method", "chocolate"}, {"budget", 200}, {"seed", 7}, {"robust", true}, {"evaluate", 3}}}) {
    CAPTURE(settings.dump());
    json body_a = settings, body_b = settings;
    body_a["arena_id"] = arena_a;
    body_b["arena_id"] = arena_b;
    const int job_a = start_job(a, body_a), job_b = start_job(b, body_b);
    const json end_a = wait_for_end(a, job_a), end_b = wait_for_end(b, job_b);
    REQUIRE(end_a["status"] == "finished");
    REQUIRE(end_b["status"] == "finished");
    CHECK(events_of(end_b) == events_of(end_a));
    CHECK(end_b["best"] == end_a["best"]);
    CHECK(end_b["progress"]["used"].get<int>() > 0);
    const json result = result_without_time(a, job_a);
    CHECK(result_without_time(b, job_b) == result);
    // A robust design names the reality model it drew from; a plain one has none.
    CHECK(result.contains("robust") == settings.value("robust", false));
    CHECK(end_a["settings"].value("robust", false) == settings.value("robust", false));
    // The race's test as asked (F-race by default); EvoStick has none.
    if (settings["method"] == "evostick")
      CHECK_FALSE(result.contains("test_type"));
    else
      CHECK(result["test_type"] == settings.value("test_type", "F-test"));
    // A held-out score when asked for: its runs and seeds, and the result has none otherwise.
    if (settings.contains("evaluate")) {
      REQUIRE(result.contains("held_out"));
      CHECK(result["held_out"]["runs"] == settings["evaluate"]);
      CHECK(result["held_out"]["first_seed"] == settings.value("evaluate_seed", 100000));
      CHECK(result["held_out"]["sd"].get<double>() >= 0);
    } else {
      CHECK_FALSE(result.contains("held_out"));
    }
  }
}

TEST_CASE("a launched job streams over WebSocket, is cancelled with its partial result, and ends interrupted when the server stops") {
  TempDir data;
  ServerProcess server(data.path(), {"--job-launch", "env"});
  Api api(server.http_port());
  const int arena = short_aac(api);

  const int slow = start_job(api, json{{"method", "evostick"}, {"arena_id", arena}, {"budget", 100000}, {"seed", 1}});
  WsClient watcher(server.ws_port());
  watcher.subscribe("job:" + std::to_string(slow));
  const auto first = watcher.receive_until([](const json& m) { return m["type"] == "job.event"; }, 120000);
  CHECK(first.back()["event"]["elites"].is_array());
  REQUIRE(api.post("/api/v1/jobs/" + std::to_string(slow) + "/cancel", json::object()).status == 202);
  const json cancelled = wait_for_end(api, slow, 60);
  CHECK(cancelled["status"] == "cancelled");
  const json partial = result_without_time(api, slow);
  CHECK(partial["stopped"] == true);
  CHECK(partial["best"]["weights"].is_string());

  // The server stopping mid-job: the launched design ends too, its partial result kept.
  // Its first irace iteration (the first event) is about a ninth of the budget: short enough for a
  // sanitized build, and the rest far from done when the server stops.
  const int cut = start_job(api, json{{"method", "chocolate"}, {"arena_id", arena}, {"budget", 20000}, {"seed", 5}});
  WsClient cut_watcher(server.ws_port());
  cut_watcher.subscribe("job:" + std::to_string(cut));
  cut_watcher.receive_until([](const json& m) { return m["type"] == "job.event"; }, 120000);
  CHECK(server.stop() == 0);
  ServerProcess again(data.path(), {"--job-launch", "env"});
  Api after(again.http_port());
  const Reply job = after.get("/api/v1/jobs/" + std::to_string(cut));
  CHECK(job.body["status"] == "interrupted");
  CHECK(job.body["has_result"] == true);
}

TEST_CASE("a launch command that does not run a design fails the job with its exit status, and a missing launcher is refused") {
  TempDir data;
  ServerProcess server(data.path(), {"--job-launch", "false"});
  Api api(server.http_port());
  const int arena = short_aac(api);
  const json end = wait_for_end(api, start_job(api, json{{"method", "chocolate"}, {"arena_id", arena}, {"budget", 100}}));
  CHECK(end["status"] == "failed");
  CHECK(end["error"].get<std::string>().find("exited with status 1") != std::string::npos);
  CHECK(end["has_result"] == false);

  std::string error;
  CHECK(run_serve_to_end({"--port", "0", "--data", data.path().string(), "--job-launch", "/nonexistent/mpirun -n 2"}, error) == 1);
  CHECK(error.find("cannot find '/nonexistent/mpirun'") != std::string::npos);
}
