// kill -9 during writes and a running job: what was committed survives, the job is marked
// interrupted with its history, and it can be restarted.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "studio/store/studio_store.hpp"
#include "tests/server/api_client.hpp"
#include "tests/server/server_process.hpp"
#include "tests/server/ws_client.hpp"

using namespace sms::test;

TEST_CASE("a server killed with SIGKILL during edits and a job loses no committed write") {
  TempDir data;
  std::int64_t arena = 0, last_acknowledged = 0;
  std::int64_t job = 0;
  std::size_t events_seen = 0;
  {
    ServerProcess server(data.path());
    Api api(server.http_port());
    const Reply created = api.post("/api/v1/arenas", json{{"preset", "aac"}});
    arena = created.body["id"].get<int>();
    REQUIRE(api.patch("/api/v1/arenas/" + std::to_string(arena), json{{"mission", {{"length_s", 8.0}}}}, Api::at(1)).status == 200);

    const Reply started = api.post("/api/v1/jobs", json{{"method", "evostick"}, {"arena_id", arena}, {"budget", 1000000}, {"seed", 2}});
    REQUIRE(started.status == 202);
    job = started.body["id"].get<int>();
    WsClient watcher(server.ws_port());
    watcher.subscribe("job:" + std::to_string(job));
    const auto first = watcher.receive_until([](const json& m) { return m["type"] == "job.event"; }, 120000);
    events_seen = 1;

    // An editor writes as fast as it can; the server is killed in the middle.
    std::atomic<std::int64_t> acknowledged{2};
    std::atomic<bool> stop{false};
    std::thread editor([&] {
      Api writer(server.http_port());
      for (int k = 0; !stop.load(); ++k) {
        const std::int64_t at = acknowledged.load();
        const Reply r = writer.patch("/api/v1/arenas/" + std::to_string(arena), json{{"mission", {{"seed", k}}}}, Api::at(at));
        if (r.status != 200) break;  // the server is gone
        acknowledged.store(r.body["revision"].get<std::int64_t>());
      }
    });
    // Killed once several writes are acknowledged (a loaded or sanitized build is slow to get there).
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (acknowledged.load() <= 8 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    server.kill_hard();
    stop.store(true);
    editor.join();
    last_acknowledged = acknowledged.load();
    REQUIRE(last_acknowledged > 5);
  }

  ServerProcess restarted(data.path());
  Api api(restarted.http_port());
  const Reply now = api.get("/api/v1/arenas/" + std::to_string(arena));
  REQUIRE(now.status == 200);
  // Every acknowledged write is there (one more may have committed as the answer was lost).
  CHECK(now.body["revision"].get<std::int64_t>() >= last_acknowledged);
  CHECK(now.body["revision"].get<std::int64_t>() <= last_acknowledged + 1);
  CHECK(api.get("/api/v1/arenas/" + std::to_string(arena) + "/revisions").body["revisions"].size() == now.body["revision"].get<std::size_t>());

  const Reply interrupted = api.get("/api/v1/jobs/" + std::to_string(job));
  REQUIRE(interrupted.status == 200);
  CHECK(interrupted.body["status"] == "interrupted");
  CHECK(interrupted.body["events"].size() >= events_seen);
  CHECK(interrupted.body["best"].is_object());

  const Reply again = api.post("/api/v1/jobs/" + std::to_string(job) + "/restart", json::object());
  REQUIRE(again.status == 202);
  CHECK(again.body["restarted_from"] == job);
  CHECK(api.post("/api/v1/jobs/" + std::to_string(again.body["id"].get<int>()) + "/cancel", json::object()).status == 202);
  // The interrupted job and its history are untouched by the restart.
  CHECK(api.get("/api/v1/jobs/" + std::to_string(job)).body["events"] == interrupted.body["events"]);
}

TEST_CASE("a clean stop (SIGTERM) ends running jobs as interrupted with their partial result") {
  TempDir data;
  std::int64_t job = 0;
  {
    ServerProcess server(data.path());
    Api api(server.http_port());
    const Reply created = api.post("/api/v1/arenas", json{{"preset", "aac"}});
    const int arena = created.body["id"].get<int>();
    const Reply started = api.post("/api/v1/jobs", json{{"method", "evostick"}, {"arena_id", arena}, {"budget", 1000000}});
    job = started.body["id"].get<int>();
    WsClient watcher(server.ws_port());
    watcher.subscribe("job:" + std::to_string(job));
    watcher.receive_until([](const json& m) { return m["type"] == "job.status" && m["job"]["status"] == "running"; }, 60000);
    const int status = server.stop();
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
  }
  ServerProcess restarted(data.path());
  Api api(restarted.http_port());
  const Reply after = api.get("/api/v1/jobs/" + std::to_string(job));
  CHECK(after.body["status"] == "interrupted");
  CHECK(after.body["has_result"] == true);
}

TEST_CASE("a job stored with a retired setting shows and draws, and its restart is refused naming the setting and the studio") {
  TempDir data;
  std::int64_t finished = 0;
  {
    ServerProcess server(data.path());
    Api api(server.http_port());
    const Reply created = api.post("/api/v1/arenas", json{{"preset", "aac"}});
    const int arena = created.body["id"].get<int>();
    REQUIRE(api.patch("/api/v1/arenas/" + std::to_string(arena), json{{"mission", {{"length_s", 5.0}}}}, Api::at(1)).status == 200);
    const Reply job = api.post("/api/v1/jobs", json{{"method", "demo-cho"}, {"arena_id", arena}, {"iterations", 1}, {"budget", 100}});
    REQUIRE(job.status == 202);
    finished = job.body["id"].get<int>();
    const std::string path = "/api/v1/jobs/" + std::to_string(finished);
    for (int k = 0; k < 600 && api.get(path).body["status"] != "finished"; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    REQUIRE(api.get(path).body["status"] == "finished");
  }
  // What a studio of commit 78dcf73 stored for an interrupted job with its fresh warm start.
  std::int64_t old_job = 0, t_alone_job = 0;
  {
    sms::store::StudioStore store(data.path());
    const auto record = store.job(finished);
    REQUIRE(record);
    sms::store::JobSpec spec = record->spec;
    json settings = json::parse(spec.settings_json);
    settings["warm_start"] = "fresh";
    settings["progress"] = "epsilon";
    spec.settings_json = settings.dump();
    old_job = store.create_job(spec).id;
    for (const auto& e : store.job_events(finished)) store.append_job_event(old_job, e.json);
    store.set_job_status(old_job, "interrupted", "the server stopped during the job");
    // And what a studio of commit dc86a0b stored: an incremental job that took the lowest-t design.
    settings = json::parse(record->spec.settings_json);
    settings.erase("best_by");
    spec.settings_json = settings.dump();
    t_alone_job = store.create_job(spec).id;
    store.set_job_status(t_alone_job, "interrupted", "the server stopped during the job");
  }
  ServerProcess server(data.path());
  Api api(server.http_port());
  const std::string path = "/api/v1/jobs/" + std::to_string(old_job);
  const Reply shown = api.get(path);
  REQUIRE(shown.status == 200);
  CHECK(shown.body["settings"]["warm_start"] == "fresh");
  CHECK(shown.body["status"] == "interrupted");
  CHECK(api.get(path + "/tplot.png").status == 200);
  const Reply restart = api.post(path + "/restart", json::object());
  CHECK(restart.status == 409);
  const std::string message = restart.error()["message"].get<std::string>();
  CHECK(message.find("--warm-start fresh and --progress epsilon") != std::string::npos);
  CHECK(message.find("78dcf73") != std::string::npos);
  const Reply t_alone = api.post("/api/v1/jobs/" + std::to_string(t_alone_job) + "/restart", json::object());
  CHECK(t_alone.status == 409);
  CHECK(t_alone.error()["message"].get<std::string>().find("the best design by t alone") != std::string::npos);
  CHECK(t_alone.error()["message"].get<std::string>().find("dc86a0b") != std::string::npos);
}
