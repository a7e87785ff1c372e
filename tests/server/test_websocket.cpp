// Live streams over a real WebSocket: design jobs and arena edits.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "tests/server/api_client.hpp"
#include "tests/server/server_process.hpp"
#include "tests/server/ws_client.hpp"

using namespace sms::test;

namespace {

bool is_final_status(const json& m) {
  if (m["type"] != "job.status") return false;
  const std::string s = m["job"]["status"];
  return s == "finished" || s == "failed" || s == "cancelled" || s == "interrupted";
}

std::vector<json> events_of(const std::vector<json>& messages) {
  std::vector<json> out;
  for (const auto& m : messages)
    if (m["type"] == "job.event") out.push_back(m);
  return out;
}

// An AAC arena with short runs, so a design of a few hundred runs takes seconds.
int short_aac(Api& api) {
  const Reply created = api.post("/api/v1/arenas", json{{"preset", "aac"}});
  REQUIRE(created.status == 201);
  const Reply shorter = api.patch("/api/v1/arenas/" + std::to_string(created.body["id"].get<int>()), json{{"mission", {{"length_s", 8.0}}}},
                                  Api::at(1));
  REQUIRE(shorter.status == 200);
  return created.body["id"].get<int>();
}

}  // namespace

TEST_CASE("a design job's events arrive over WebSocket in order and match its stored history") {
  TempDir data;
  ServerProcess server(data.path());
  Api api(server.http_port());
  const int arena = short_aac(api);

  const Reply job = api.post("/api/v1/jobs", json{{"method", "chocolate"}, {"arena_id", arena}, {"budget", 400}, {"seed", 7}});
  REQUIRE(job.status == 202);
  const std::string topic = "job:" + std::to_string(job.body["id"].get<int>());
  WsClient watcher(server.ws_port());
  watcher.subscribe(topic);
  const auto messages = watcher.receive_until(is_final_status, 120000);
  CHECK(messages.front()["type"] == "subscribed");
  CHECK(messages.back()["job"]["status"] == "finished");

  const auto live = events_of(messages);
  REQUIRE(live.size() >= 2);
  for (std::size_t k = 0; k < live.size(); ++k) CHECK(live[k]["seq"] == static_cast<int>(k + 1));

  const Reply stored = api.get("/api/v1/jobs/" + std::to_string(job.body["id"].get<int>()));
  REQUIRE(stored.status == 200);
  REQUIRE(stored.body["events"].size() == live.size());
  for (std::size_t k = 0; k < live.size(); ++k) CHECK(stored.body["events"][k]["event"] == live[k]["event"]);
  CHECK(stored.body["best"]["fsm_config"].is_string());
  CHECK(stored.body["progress"]["used"].get<int>() > 0);

  const Reply result = api.get("/api/v1/jobs/" + std::to_string(job.body["id"].get<int>()) + "/result");
  REQUIRE(result.status == 200);
  CHECK(result.body["format"] == "swarm-mission-studio/design");
  CHECK(result.body["best"]["fsm_config"] == stored.body["best"]["fsm_config"]);
  CHECK(result.body["budget_used"].get<int>() <= 400);

  // A late subscriber gets the whole history first, then nothing twice.
  WsClient late(server.ws_port());
  late.subscribe(topic);
  const auto replay = late.receive_until([&](const json& m) { return m["type"] == "job.event" && m["seq"] == static_cast<int>(live.size()); });
  CHECK(events_of(replay).size() == live.size());
  CHECK(replay[1]["type"] == "job.status");
  CHECK(replay[1]["job"]["status"] == "finished");
}

TEST_CASE("a Demonstration-Cho job streams its t-values, and a job can be cancelled with a partial result") {
  TempDir data;
  ServerProcess server(data.path());
  Api api(server.http_port());
  const int arena = short_aac(api);
  WsClient watcher(server.ws_port());

  const Reply job = api.post("/api/v1/jobs", json{{"method", "demo-cho"}, {"arena_id", arena}, {"iterations", 2}, {"budget", 150}, {"seed", 3}});
  REQUIRE(job.status == 202);
  watcher.subscribe("job:" + std::to_string(job.body["id"].get<int>()));
  const auto messages = watcher.receive_until(is_final_status, 180000);
  CHECK(messages.back()["job"]["status"] == "finished");
  const auto events = events_of(messages);
  REQUIRE(events.size() == 3);  // PFSM_0 and two iterations
  for (std::size_t k = 0; k < events.size(); ++k) {
    CHECK(events[k]["event"]["iteration"] == static_cast<int>(k));
    CHECK(events[k]["event"]["t"].is_number());
    CHECK(events[k]["event"]["best_true_score"].is_number());
  }

  // A long job, cancelled after its first event: status cancelled, the best so far kept.
  const Reply slow = api.post("/api/v1/jobs", json{{"method", "evostick"}, {"arena_id", arena}, {"budget", 100000}, {"seed", 1}});
  REQUIRE(slow.status == 202);
  const std::string path = "/api/v1/jobs/" + std::to_string(slow.body["id"].get<int>());
  WsClient canceller(server.ws_port());
  canceller.subscribe("job:" + std::to_string(slow.body["id"].get<int>()));
  canceller.receive_until([](const json& m) { return m["type"] == "job.event"; }, 120000);
  CHECK(api.post(path + "/cancel", json::object()).status == 202);
  const auto end = canceller.receive_until(is_final_status, 60000);
  CHECK(end.back()["job"]["status"] == "cancelled");
  const Reply partial = api.get(path + "/result");
  REQUIRE(partial.status == 200);
  CHECK(partial.body["stopped"] == true);
  CHECK(partial.body["best"]["weights"].is_string());
  // A cancelled job restarts as a new one.
  const Reply restarted = api.post(path + "/restart", json::object());
  REQUIRE(restarted.status == 202);
  CHECK(restarted.body["restarted_from"] == slow.body["id"]);
  CHECK(api.post("/api/v1/jobs/" + std::to_string(restarted.body["id"].get<int>()) + "/cancel", json::object()).status == 202);
}

TEST_CASE("two subscribers of one arena see each other's edits with the new revision") {
  TempDir data;
  ServerProcess server(data.path());
  Api alice(server.http_port(), {{"X-Client-Id", "alice"}});
  Api bob(server.http_port(), {{"X-Client-Id", "bob"}});
  const Reply created = alice.post("/api/v1/arenas", json{{"preset", "sac"}});
  const int id = created.body["id"].get<int>();
  const std::string topic = "arena:" + std::to_string(id);

  WsClient alice_ws(server.ws_port()), bob_ws(server.ws_port());
  alice_ws.subscribe(topic);
  bob_ws.subscribe(topic);
  for (WsClient* ws : {&alice_ws, &bob_ws}) {
    const auto start = ws->receive_until([](const json& m) { return m["type"] == "arena.snapshot"; });
    CHECK(start.back()["revision"] == 1);
  }

  REQUIRE(alice.post("/api/v1/arenas/" + std::to_string(id) + "/obstacles", json{{"center", {0.5, 0.5}}, {"length", 0.2}}, Api::at(1)).status == 201);
  const auto seen_by_bob = bob_ws.receive_until([](const json& m) { return m["type"] == "arena.changed"; });
  CHECK(seen_by_bob.back()["revision"] == 2);
  CHECK(seen_by_bob.back()["by"] == "alice");
  CHECK(seen_by_bob.back()["change"]["kind"] == "element.added");
  CHECK(seen_by_bob.back()["change"]["collection"] == "obstacles");
  CHECK(seen_by_bob.back()["arena"]["obstacles"].size() == created.body["arena"]["obstacles"].size() + 1);

  REQUIRE(bob.patch("/api/v1/arenas/" + std::to_string(id), json{{"mission", {{"name", "bob's SAC"}}}}, Api::at(2)).status == 200);
  const auto seen_by_alice = alice_ws.receive_until([](const json& m) { return m["type"] == "arena.changed" && m["by"] == "bob"; });
  CHECK(seen_by_alice.back()["revision"] == 3);
  CHECK(seen_by_alice.back()["arena"]["mission"]["name"] == "bob's SAC");

  REQUIRE(bob.del("/api/v1/arenas/" + std::to_string(id), Api::at(3)).status == 200);
  CHECK(alice_ws.receive_until([](const json& m) { return m["type"] == "arena.deleted"; }).back()["topic"] == topic);
}

TEST_CASE("the WebSocket protocol answers bad messages and unknown topics with errors and stays open") {
  TempDir data;
  ServerProcess server(data.path());
  WsClient ws(server.ws_port());
  ws.send_text("not json at all");
  CHECK(ws.receive()->at("error")["code"] == "malformed_json");
  ws.send_text(R"({"type": "ping", "n": 1e400})");
  CHECK(ws.receive()->at("error")["code"] == "malformed_json");
  ws.send(json{{"type", "subscribe"}, {"topic", "job:12345"}});
  CHECK(ws.receive()->at("error")["code"] == "unknown_topic");
  ws.send(json{{"type", "subscribe"}, {"topic", "weather"}});
  CHECK(ws.receive()->at("error")["code"] == "unknown_topic");
  ws.send(json{{"type", "dance"}});
  CHECK(ws.receive()->at("error")["code"] == "bad_request");
  ws.send(json{{"type", "ping"}});
  CHECK(ws.receive()->at("type") == "pong");
}

TEST_CASE("a client that stops reading is dropped while the server and the other clients go on") {
  TempDir data;
  ServerProcess server(data.path(), {"--ws-queue", "32"});
  Api api(server.http_port());
  const Reply created = api.post("/api/v1/arenas", json{{"preset", "aac"}});
  const int id = created.body["id"].get<int>();
  const std::string topic = "arena:" + std::to_string(id);
  WsClient stalled(server.ws_port(), "/", "", 4096);
  stalled.subscribe(topic);
  WsClient reader(server.ws_port());
  reader.subscribe(topic);
  reader.receive_until([](const json& m) { return m["type"] == "arena.snapshot"; });

  // Each change carries the whole arena (about 7 kB with its demonstrations): a few hundred
  // fill the server's socket send buffer and the stalled client's queue of 32 messages.
  std::int64_t revision = 1;
  bool dropped = false;
  for (int k = 0; k < 1600 && !dropped; ++k) {
    const Reply r = api.patch("/api/v1/arenas/" + std::to_string(id), json{{"mission", {{"seed", k}}}}, Api::at(revision));
    REQUIRE(r.status == 200);
    revision = r.body["revision"].get<std::int64_t>();
    const auto m = reader.receive_until([](const json& x) { return x["type"] == "arena.changed"; });
    CHECK(m.back()["revision"] == revision);
    if (k % 20 == 19) dropped = api.get("/api/v1/info").body["websocket"]["clients"] == 1;
    if (dropped) MESSAGE("dropped after " << k + 1 << " changes");
  }
  CHECK(dropped);
  CHECK(api.get("/api/v1/info").status == 200);
}

TEST_CASE("a restarted Demonstration-Cho job goes on after its last iteration, to the uninterrupted job's design") {
  TempDir data;
  ServerProcess server(data.path());
  Api api(server.http_port());
  const int arena = short_aac(api);
  const json body{{"method", "demo-cho"}, {"arena_id", arena}, {"iterations", 3}, {"budget", 1500}, {"seed", 6}};
  WsClient watcher(server.ws_port());
  std::vector<json> messages;
  const auto run_to_end = [&](int id) {
    watcher.subscribe("job:" + std::to_string(id));
    messages = watcher.receive_until(is_final_status, 300000);
    REQUIRE(messages.back()["job"]["status"] == "finished");
    return json::parse(api.get("/api/v1/jobs/" + std::to_string(id) + "/result").text);
  };
  const json whole = run_to_end(api.post("/api/v1/jobs", body).body["id"].get<int>());
  REQUIRE(whole["t_curve"].size() == 4);

  const int cut = api.post("/api/v1/jobs", body).body["id"].get<int>();
  watcher.subscribe("job:" + std::to_string(cut));
  watcher.receive_until([](const json& m) { return m["type"] == "job.event" && m["event"]["iteration"] == 1; }, 300000);
  REQUIRE(api.post("/api/v1/jobs/" + std::to_string(cut) + "/cancel", json::object()).status == 202);
  watcher.receive_until(is_final_status, 300000);
  const json cut_events = api.get("/api/v1/jobs/" + std::to_string(cut)).body["events"];
  REQUIRE(cut_events.size() >= 2);
  REQUIRE(cut_events.size() < 4);  // the cancel came before the end

  // The incremental job's runs wait in the store's directory for a restart.
  const std::filesystem::path cut_runs = data.path() / "run-caches" / ("job-" + std::to_string(cut) + ".runs");
  CHECK(std::filesystem::file_size(cut_runs) > 0);
  const Reply restarted = api.post("/api/v1/jobs/" + std::to_string(cut) + "/restart", json::object());
  REQUIRE(restarted.status == 202);
  const int again = restarted.body["id"].get<int>();
  const json resumed = run_to_end(again);
  // It ran only what was left: its first progress is where the cancelled job's events ended.
  const auto progress = std::find_if(messages.begin(), messages.end(), [](const json& m) { return m["type"] == "job.progress"; });
  REQUIRE(progress != messages.end());
  CHECK((*progress)["used"].get<int>() >= cut_events.back()["event"]["runs_used"].get<int>());
  // The same designs and margins as the uninterrupted job; runs_used also counts the runs lost.
  REQUIRE(resumed["t_curve"].size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    CAPTURE(i);
    for (const char* key : {"design", "t", "best_design", "best_t", "best_true_score", "features"})
      CHECK(resumed["t_curve"][i][key] == whole["t_curve"][i][key]);
  }
  CHECK(resumed["best"] == whole["best"]);
  CHECK(resumed["runs_used"].get<int>() >= whole["runs_used"].get<int>());
  CHECK(resumed["cache_hits"] == whole["cache_hits"]);
  // A finished job is never restarted: its runs are not kept.
  CHECK_FALSE(std::filesystem::exists(data.path() / "run-caches" / ("job-" + std::to_string(again) + ".runs")));
  // Its history starts with the cancelled job's events.
  const json history = api.get("/api/v1/jobs/" + std::to_string(again)).body["events"];
  REQUIRE(history.size() == 4);
  for (std::size_t i = 0; i < cut_events.size(); ++i) CHECK(history[i]["event"] == cut_events[i]["event"]);
}

TEST_CASE("an assessment job streams its runs as they are done, then its result, and a late subscriber hears where it is") {
  TempDir data;
  ServerProcess server(data.path());
  Api api(server.http_port());
  const int arena = short_aac(api);
  const json request{{"arena_id", arena}, {"fsm_config", "--nstates 1 --s0 0 --rwm0 50"}, {"realities", 6}, {"runs", 10}};
  const Reply started = api.post("/api/v1/assessments", request);
  REQUIRE(started.status == 202);
  const std::string topic = started.body["topic"];
  WsClient watcher(server.ws_port());
  watcher.subscribe(topic);
  const auto messages = watcher.receive_until([](const json& m) { return m["type"] == "assessment.status" && m["status"] != "running"; }, 120000);
  CHECK(messages.back()["status"] == "finished");
  CHECK(messages.back()["progress"]["used"] == 70);
  int last = -1;
  for (const json& m : messages)
    if (m["type"] == "assessment.progress") {
      CHECK(m["used"].get<int>() > last);
      CHECK(m["planned"] == 70);
      last = m["used"].get<int>();
    }
  // The job's result is the synchronous assessment's, run for run.
  const Reply sync = api.post("/api/v1/assess", request);
  REQUIRE(sync.status == 200);
  CHECK(messages.back()["result"]["pseudo_realities"] == sync.body["pseudo_realities"]);
  WsClient late(server.ws_port());
  late.subscribe(topic);
  const auto replay = late.receive_until([](const json& m) { return m["type"] == "assessment.status"; });
  CHECK(replay.back()["status"] == "finished");
  CHECK(api.get("/api/v1/assessments/" + std::to_string(started.body["id"].get<int>())).body["result"]["drop"] == sync.body["drop"]);
}
