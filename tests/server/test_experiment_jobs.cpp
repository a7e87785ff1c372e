// Experiment jobs over REST: the protocol of thesis chapter 7 run by the server, its designs
// as events, its experiment.json as the result, its box plots and t-curves as pictures.
#include <doctest/doctest.h>

#include <chrono>
#include <thread>

#include "core/formats/experiment_files.hpp"
#include "studio/render/png_codec.hpp"
#include "tests/server/api_client.hpp"
#include "tests/server/server_process.hpp"

using namespace sms::test;

namespace {

json wait_for(Api& api, const std::string& path, const std::function<bool(const json&)>& done) {
  json job;
  for (int k = 0; k < 1200; ++k) {
    job = api.get(path).body;
    if (done(job)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return job;
}

bool ended(const json& job) { return job["status"] != "queued" && job["status"] != "running"; }

}  // namespace

TEST_CASE("an experiment job runs K designs of each method, and shows their scores as box plots and their t-curves") {
  TempDir data;
  ServerProcess server(data.path());
  Api api(server.http_port());
  const Reply created = api.post("/api/v1/arenas", json{{"preset", "sac"}});
  const json arena_id = created.body["id"];
  REQUIRE(api.patch("/api/v1/arenas/" + std::to_string(arena_id.get<int>()), json{{"mission", {{"length_s", 6.0}}}}, Api::at(1)).status == 200);

  const Reply job = api.post("/api/v1/jobs", json{{"method", "experiment"}, {"arena_id", arena_id}, {"designs", 2}, {"budget", 150},
                                                  {"iterations", 1}, {"methods", {"chocolate", "demo-cho"}}, {"seed", 3}});
  REQUIRE(job.status == 202);
  CHECK(job.body["settings"]["designs"] == 2);
  CHECK(job.body["settings"]["methods"] == json{"chocolate", "demo-cho"});
  const std::string path = "/api/v1/jobs/" + std::to_string(job.body["id"].get<int>());
  const json done = wait_for(api, path, ended);
  REQUIRE_MESSAGE(done["status"] == "finished", done["error"]);
  CHECK(done["ending"]["end"] == "designs");
  CHECK(done["ending"]["designs"] == 4);
  CHECK(done["ending"]["runs_used"].get<int>() > 0);
  REQUIRE(done["events"].size() == 4);
  CHECK(done["events"][0]["event"].contains("score"));

  // The result is an experiment.json like studio experiment's, in the protocol's order.
  std::string error;
  const auto file = sms::read_experiment_json(api.get(path + "/result").text, error);
  REQUIRE_MESSAGE(file, error);
  REQUIRE(file->result.designs.size() == 4);
  CHECK(file->result.designs[0].method == "demo-cho");
  CHECK(file->result.designs[1].method == "chocolate");
  CHECK(file->result.designs[2].design == 2);
  CHECK(file->settings.seed == 3);
  CHECK(file->header.arena == api.get("/api/v1/arenas/" + std::to_string(arena_id.get<int>())).body["arena"]["mission"]["name"]);
  CHECK_FALSE(file->result.designs[0].t_curve.empty());

  const Reply box = api.get(path + "/boxplot.png?width=640&height=480");
  REQUIRE(box.status == 200);
  const auto image = sms::render::decode_png(box.text, error);
  REQUIRE_MESSAGE(image, error);
  CHECK(image->width == 640);
  CHECK(api.get(path + "/tplot.png").status == 200);
  CHECK(api.get(path + "/tplot.png?x=simulations").status == 200);
  // One design per picture is a design job's; an experiment's controllers are in its result.
  CHECK(api.get(path + "/fsm.png").error()["code"] == "not_a_design");
  CHECK(api.get(path + "/export.argos").error()["code"] == "not_a_design");
  CHECK(api.get(path + "/reward.png").error()["code"] == "not_demo_cho");

  // A design job has no box plots.
  const Reply design = api.post("/api/v1/jobs", json{{"method", "chocolate"}, {"arena_id", arena_id}, {"budget", 10000000}});
  const std::string design_path = "/api/v1/jobs/" + std::to_string(design.body["id"].get<int>());
  CHECK(api.get(design_path + "/boxplot.png").error()["code"] == "not_an_experiment");
  CHECK(api.post(design_path + "/cancel", json::object()).status == 202);
  CHECK(api.get("/api/v1/jobs/999/boxplot.png").status == 404);
}

TEST_CASE("an experiment job's wrong settings are refused at the field, and a restart takes over its finished designs") {
  TempDir data;
  ServerProcess server(data.path());
  Api api(server.http_port());
  const json arena_id = api.post("/api/v1/arenas", json{{"preset", "aac"}}).body["id"];
  const auto refusal = [&](json body) {
    body.update(json{{"arena_id", arena_id}});
    const Reply r = api.post("/api/v1/jobs", body);
    CHECK(r.status == 422);
    return r.error()["path"].get<std::string>();
  };
  CHECK(refusal(json{{"method", "experiment"}, {"designs", 0}}) == "/designs");
  CHECK(refusal(json{{"method", "experiment"}, {"methods", {"demo-cho", "demo-cho"}}}) == "/methods");
  CHECK(refusal(json{{"method", "experiment"}, {"methods", {"irace"}}}) == "/methods");
  CHECK(refusal(json{{"method", "experiment"}, {"methods", "chocolate"}}) == "/methods");
  CHECK(refusal(json{{"method", "experiment"}, {"protocol", "thesis"}}) == "/protocol");
  CHECK(refusal(json{{"method", "experiment"}, {"evaluate", 10}}) == "/evaluate");
  CHECK(refusal(json{{"method", "chocolate"}, {"designs", 3}}) == "/designs");
  const json blank = api.post("/api/v1/arenas", json::object()).body["id"];
  const Reply no_objective = api.post("/api/v1/jobs", json{{"method", "experiment"}, {"arena_id", blank}});
  CHECK(no_objective.status == 422);

  // Two Objective-Cho designs, cancelled once the first has finished: the restart runs the second only.
  REQUIRE(api.patch("/api/v1/arenas/" + std::to_string(arena_id.get<int>()), json{{"mission", {{"length_s", 20.0}}}}, Api::at(1)).status == 200);
  const Reply first = api.post("/api/v1/jobs", json{{"method", "experiment"}, {"arena_id", arena_id}, {"designs", 2}, {"budget", 3000},
                                                    {"methods", {"chocolate"}}});
  REQUIRE(first.status == 202);
  const std::string first_path = "/api/v1/jobs/" + std::to_string(first.body["id"].get<int>());
  const json one_done = wait_for(api, first_path, [](const json& j) { return j["event_count"].get<int>() >= 1 || ended(j); });
  REQUIRE(one_done["status"] == "running");
  const json planned_first = one_done["progress"]["planned"];
  REQUIRE(api.get(first_path + "/boxplot.png").status == 200);  // drawn from the designs so far
  api.post(first_path + "/cancel", json::object());
  const json cancelled = wait_for(api, first_path, ended);
  REQUIRE(cancelled["status"] == "cancelled");
  REQUIRE(cancelled["events"].size() == 1);

  const Reply again = api.post(first_path + "/restart", json::object());
  REQUIRE(again.status == 202);
  const std::string again_path = "/api/v1/jobs/" + std::to_string(again.body["id"].get<int>());
  const json finished = wait_for(api, again_path, ended);
  REQUIRE(finished["status"] == "finished");
  REQUIRE(finished["events"].size() == 2);
  CHECK(finished["events"][0]["event"] == cancelled["events"][0]["event"]);
  // Only the second design was run: half the simulations of the first job's plan.
  CHECK(finished["progress"]["planned"].get<int>() < planned_first.get<int>());
  CHECK(finished["ending"]["designs"] == 2);
}
