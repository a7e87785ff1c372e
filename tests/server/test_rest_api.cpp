// The REST API against a real `studio serve` over real HTTP.
#include <doctest/doctest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <chrono>
#include <thread>

#include "core/design/demonstration_cho.hpp"
#include "core/design/retired_settings.hpp"
#include "studio/render/png_codec.hpp"
#include "tests/server/api_client.hpp"
#include "tests/server/server_process.hpp"
#include "tests/support/test_paths.hpp"

using namespace sms::test;

namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(sms::test::source_dir() / path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kExplore = "--nstates 1 --s0 0 --rwm0 50";

}  // namespace

TEST_CASE("an arena's whole life over REST: create, edit its elements, revisions, export, import, delete") {
  TempDir data;
  ServerProcess server(data.path());
  Api api(server.http_port());

  const Reply info = api.get("/api/v1/info");
  REQUIRE(info.status == 200);
  CHECK(info.body["websocket"]["port"] == server.ws_port());
  CHECK(info.body["missions"].size() == 9);  // the objective catalogue, Shift the ninth
  CHECK(info.body["behaviours"].size() == 6);
  CHECK(info.body["conditions"].size() == 6);

  const Reply empty = api.post("/api/v1/arenas", json::object());
  REQUIRE(empty.status == 201);
  CHECK(empty.body["arena"]["shape"]["sides"] == 12);
  CHECK(empty.body["revision"] == 1);

  Reply aac = api.post("/api/v1/arenas", json{{"preset", "aac"}, {"name", "my AAC"}});
  REQUIRE(aac.status == 201);
  const std::string id = std::to_string(aac.body["id"].get<int>());
  const std::string base = "/api/v1/arenas/" + id;
  CHECK(aac.body["name"] == "my AAC");
  CHECK(aac.etag == "\"1\"");
  CHECK(aac.body["arena"]["demonstrations"].size() == 5);

  // Add a patch: the server gives it the next id and bumps the revision.
  Reply added = api.post(base + "/patches", json{{"kind", "disk"}, {"center", {0.5, 0.0}}, {"diameter", 0.2}, {"color", "black"}}, Api::at(1));
  REQUIRE(added.status == 201);
  CHECK(added.body["revision"] == 2);
  const int patch_id = added.body["element"]["id"].get<int>();
  CHECK(patch_id == aac.body["arena"]["next_id"].get<int>());
  CHECK(added.body["arena"]["patches"].size() == 3);

  Reply moved = api.patch(base + "/patches/" + std::to_string(patch_id), json{{"center", {0.4, 0.1}}}, Api::at(2));
  REQUIRE(moved.status == 200);
  CHECK(moved.body["element"]["center"] == json{0.4, 0.1});
  CHECK(moved.body["element"]["diameter"] == 0.2);

  Reply light = api.put(base + "/lights/3", json{{"position", {0.0, -1.4}}, {"height", 0.5}, {"intensity", 2.0}}, Api::at(3));
  REQUIRE(light.status == 200);
  CHECK(light.body["arena"]["lights"][0]["position"] == json{0.0, -1.4});

  Reply demo = api.post(base + "/demonstrations", json{{"name", "one robot"}, {"robots", {{{"position", {0.0, 0.6}}, {"heading_deg", 0.0}}}}},
                        Api::at(4));
  REQUIRE(demo.status == 201);
  CHECK(demo.body["arena"]["demonstrations"].size() == 6);
  // A demonstration with another robot count than the mission's is a warning, not an error.
  bool warned = false;
  for (const auto& p : demo.body["problems"]) warned = warned || p["severity"] == "warning";
  CHECK(warned);

  Reply removed = api.del(base + "/demonstrations/" + std::to_string(demo.body["element"]["id"].get<int>()), Api::at(5));
  REQUIRE(removed.status == 200);
  CHECK(removed.body["arena"]["demonstrations"].size() == 5);

  Reply patched = api.patch(base, json{{"mission", {{"robots", 20}, {"length_s", 120.0}}}}, Api::at(6));
  REQUIRE(patched.status == 200);
  CHECK(patched.body["arena"]["mission"]["length_s"] == 120.0);
  CHECK(patched.body["revision"] == 7);

  const Reply revisions = api.get(base + "/revisions");
  REQUIRE(revisions.status == 200);
  CHECK(revisions.body["revisions"].size() == 7);
  CHECK(revisions.body["revisions"][1]["change"] == "element.added patches");
  const Reply first = api.get(base + "/revisions/1");
  CHECK(first.body["arena"]["patches"].size() == 2);

  // Export as .argos, import it back: the same arena.
  const Reply argos = api.get(base + "/export.argos");
  REQUIRE(argos.status == 200);
  CHECK(argos.text.find("<argos-configuration>") != std::string::npos);
  const Reply imported = api.post("/api/v1/import", argos.text);
  REQUIRE(imported.status == 201);
  CHECK(imported.body["arena"]["patches"] == patched.body["arena"]["patches"]);
  CHECK(imported.body["arena"]["demonstrations"].size() == 5);
  const Reply exported_json = api.get(base + "/export.json");
  CHECK(json::parse(exported_json.text) == patched.body["arena"]);

  const Reply replaced = api.put(base, json::parse(file_text("assets/missions/sac.json")), Api::at(7));
  REQUIRE(replaced.status == 200);
  CHECK(replaced.body["name"] == "SAC");

  CHECK(api.get("/api/v1/arenas").body["arenas"].size() == 3);
  CHECK(api.del(base, Api::at(8)).status == 200);
  CHECK(api.get(base).status == 404);
  CHECK(api.get("/api/v1/arenas").body["arenas"].size() == 2);
}

TEST_CASE("two editors of one revision: exactly one write wins, the others get 409 with the current revision") {
  TempDir data;
  ServerProcess server(data.path());
  Api setup(server.http_port());
  const Reply created = setup.post("/api/v1/arenas", json{{"preset", "homing"}});
  REQUIRE(created.status == 201);
  const std::string base = "/api/v1/arenas/" + std::to_string(created.body["id"].get<int>());

  Reply a = setup.patch(base, json{{"mission", {{"robots", 15}}}}, Api::at(1));
  Reply b = setup.patch(base, json{{"mission", {{"robots", 10}}}}, Api::at(1));
  CHECK(a.status == 200);
  REQUIRE(b.status == 409);
  CHECK(b.error()["code"] == "stale_revision");
  CHECK(b.error()["current_revision"] == 2);
  CHECK(setup.get(base).body["arena"]["mission"]["robots"] == 15);

  // Eight clients at once, all against revision 2.
  std::atomic<int> won{0}, refused{0};
  std::vector<std::thread> editors;
  for (int k = 0; k < 8; ++k)
    editors.emplace_back([&, k] {
      Api api(server.http_port());
      const Reply r = api.post(base + "/obstacles", json{{"center", {0.1 * k - 0.4, 0.0}}, {"length", 0.2}}, Api::at(2));
      if (r.status == 201) ++won;
      if (r.status == 409) ++refused;
    });
  for (auto& t : editors) t.join();
  CHECK(won == 1);
  CHECK(refused == 7);
  const Reply now = setup.get(base);
  CHECK(now.body["revision"] == 3);
  CHECK(now.body["arena"]["obstacles"].size() == 1);
}

TEST_CASE("bad requests get JSON errors with the right status, never a 500, and change nothing") {
  TempDir data;
  ServerProcess server(data.path(), {"--max-body", "65536"});
  Api api(server.http_port());
  const Reply created = api.post("/api/v1/arenas", json{{"preset", "aac"}});
  const std::string base = "/api/v1/arenas/" + std::to_string(created.body["id"].get<int>());
  const json before = api.get(base).body;

  const auto expect = [&](const Reply& r, int status, const std::string& code) {
    INFO(r.text);
    CHECK(r.status == status);
    REQUIRE(r.body.is_object());
    CHECK(r.error()["code"] == code);
    CHECK(r.error()["message"].get<std::string>().size() > 10);
  };
  expect(api.post("/api/v1/arenas", std::string("{not json")), 400, "malformed_json");
  const Reply huge = api.post("/api/v1/arenas", std::string(R"({"preset": "aac", "mission": {"length_s": 1e400}})"));
  expect(huge, 422, "number_out_of_range");
  CHECK(huge.error()["path"] == "/mission/length_s");
  expect(api.patch(base, std::string(R"({"mission": {"robots": -1e999}})"), Api::at(1)), 422, "number_out_of_range");
  expect(api.get("/api/v1/arenas/999"), 404, "not_found");
  expect(api.get("/api/v1/nowhere"), 404, "not_found");
  expect(api.post("/api/v1/arenas", json{{"preset", "nope"}}), 404, "unknown_preset");
  expect(api.patch(base, json{{"mission", {{"robots", 3}}}}), 428, "revision_required");
  expect(api.patch(base, json{{"mission", {{"robots", 3}}}}, {{"If-Match", "\"x\""}}), 400, "bad_revision");
  expect(api.patch(base, json{{"mission", {{"robots", 3}}}}, Api::at(9)), 409, "stale_revision");
  expect(api.post(base + "/windows", json::object(), Api::at(1)), 404, "not_found");
  expect(api.patch(base + "/patches/77", json::object(), Api::at(1)), 404, "not_found");
  expect(api.post(base + "/patches", json{{"id", 5}, {"kind", "disk"}}, Api::at(1)), 422, "invalid_element");
  expect(api.post("/api/v1/arenas", std::string(100000, ' ')), 413, "payload_too_large");
  expect(api.post("/api/v1/import", std::string("<argos-configuration><arena size=\"x\"")), 422, "invalid_arena");
  expect(api.post("/api/v1/import", std::string("   ")), 400, "bad_request");

  // An invalid arena lists every problem with its path.
  const Reply invalid = api.post(base + "/patches", json{{"kind", "disk"}, {"center", {0, 0}}, {"diameter", -1}, {"color", "blue"}}, Api::at(1));
  expect(invalid, 422, "invalid_arena");
  CHECK(invalid.error()["path"] == "/patches/2/color");
  const Reply outside = api.post(base + "/patches", json{{"kind", "disk"}, {"center", {9, 0}}, {"diameter", 0.3}, {"color", "black"}}, Api::at(1));
  expect(outside, 422, "invalid_arena");
  CHECK(outside.error()["problems"].size() >= 1);
  CHECK(outside.error()["problems"][0]["path"].get<std::string>().rfind("/patches/2", 0) == 0);

  expect(api.post("/api/v1/simulate", json{{"arena_id", 1}, {"fsm_config", "--nstates 1 --s0 9"}}), 422, "invalid_simulation");
  expect(api.post("/api/v1/simulate", json{{"arena_id", 1}}), 422, "invalid_simulation");
  expect(api.post("/api/v1/simulate", json{{"arena_id", 1}, {"fsm_config", kExplore}, {"runs", 100000}}), 422, "invalid_simulation");
  expect(api.post("/api/v1/simulate", json{{"arena_id", 42}, {"fsm_config", kExplore}}), 422, "invalid_simulation");
  expect(api.post("/api/v1/jobs", json{{"method", "magic"}, {"arena_id", 1}}), 422, "invalid_job");
  expect(api.post("/api/v1/jobs", json{{"method", "chocolate"}, {"arena_id", 1}, {"budget", 1}}), 422, "invalid_job");
  expect(api.post("/api/v1/jobs", json{{"method", "chocolate"}, {"arena_id", 1}, {"budgett", 100}}), 422, "invalid_job");
  const Reply negative = api.post("/api/v1/jobs", json{{"method", "chocolate"}, {"arena_id", 1}, {"evaluate", -1}});
  expect(negative, 422, "invalid_job");
  CHECK(negative.error()["path"] == "/evaluate");
  expect(api.post("/api/v1/jobs", json{{"method", "chocolate"}, {"arena_id", 1}, {"evaluate", "3"}}), 422, "invalid_job");
  for (const json& test : {json("friedman"), json(1)}) {
    const Reply bad_test = api.post("/api/v1/jobs", json{{"method", "chocolate"}, {"arena_id", 1}, {"test_type", test}});
    expect(bad_test, 422, "invalid_job");
    CHECK(bad_test.error()["path"] == "/test_type");
  }
  // Demonstration-Cho's protocol and the incremental protocol's settings.
  for (const auto& [field, value] : std::vector<std::pair<std::string, json>>{{"protocol", "warm"},
                                                                                {"protocol", 2},
                                                                                {"warm_start", "continue"},
                                                                                {"patience", -1},
                                                                                {"patience", "3"},
                                                                                {"restarts", -1},
                                                                                {"restarts", 1.5},
                                                                                {"stall_growth", 1},
                                                                                {"epsilon", -0.5},
                                                                                {"epsilon", "small"},
                                                                                {"features_over", "final"},
                                                                                {"features_over", 1},
                                                                                {"features", "inside"},
                                                                                {"features", "final-inside"},
                                                                                {"progress", "lower"}}) {
    CAPTURE(field);
    const Reply bad = api.post("/api/v1/jobs", json{{"method", "demo-cho"}, {"arena_id", 1}, {field, value}});
    expect(bad, 422, "invalid_job");
    CHECK(bad.error()["path"] == "/" + field);
  }
  const Reply unknown_kind = api.post("/api/v1/jobs", json{{"method", "demo-cho"}, {"arena_id", 1}, {"features", "inside"}});
  CHECK(unknown_kind.error()["message"].get<std::string>().find("hungarian") != std::string::npos);
  // A retired setting says what replaced it and which studio ran it.
  const Reply retired = api.post("/api/v1/jobs", json{{"method", "demo-cho"}, {"arena_id", 1}, {"warm_start", "fresh"}});
  CHECK(retired.error()["message"].get<std::string>().find("no longer a job setting") != std::string::npos);
  CHECK(retired.error()["message"].get<std::string>().find(std::string(sms::design::kRetiredSettingsCommit)) != std::string::npos);
  // A held-out score needs an objective, which Demonstration-Cho itself does not.
  const Reply unscored = api.post("/api/v1/arenas", json{{"preset", "aac"}});
  const std::string unscored_path = "/api/v1/arenas/" + std::to_string(unscored.body["id"].get<int>());
  REQUIRE(api.patch(unscored_path, json{{"mission", {{"objective", ""}}}}, Api::at(1)).status == 200);
  const json demo{{"method", "demo-cho"}, {"arena_id", unscored.body["id"]}, {"budget", 100}, {"iterations", 1}, {"evaluate", 2}};
  const Reply no_objective = api.post("/api/v1/jobs", demo);
  expect(no_objective, 422, "invalid_job");
  CHECK(no_objective.error()["path"] == "/evaluate");
  CHECK(api.get("/api/v1/jobs").body["jobs"].empty());  // no refused job was queued
  expect(api.get("/api/v1/jobs/5"), 404, "not_found");
  expect(api.get("/api/v1/jobs/99999999999999999999999"), 404, "not_found");

  // Nothing above changed the arena.
  CHECK(api.get(base).body == before);
}

TEST_CASE("simulate runs a controller in a stored arena and returns scores and final positions") {
  TempDir data;
  ServerProcess server(data.path());
  Api api(server.http_port());
  const Reply created = api.post("/api/v1/arenas", json{{"preset", "aac"}});
  const int id = created.body["id"].get<int>();
  const Reply sim = api.post("/api/v1/simulate", json{{"arena_id", id}, {"fsm_config", kExplore}, {"seed", 3}, {"runs", 2}, {"length_s", 10}});
  REQUIRE(sim.status == 200);
  REQUIRE(sim.body["runs"].size() == 2);
  CHECK(sim.body["runs"][0]["seed"] == 3);
  CHECK(sim.body["runs"][1]["final"].size() == 20);
  CHECK(sim.body["runs"][0]["score"].is_number());
  // The same seed again gives the same run.
  const Reply again = api.post("/api/v1/simulate", json{{"arena_id", id}, {"fsm_config", kExplore}, {"seed", 3}, {"length_s", 10}, {"trace", true}});
  CHECK(again.body["runs"][0] == sim.body["runs"][0]);
  CHECK(again.body["trace"]["ticks"].size() == 100);
  // A posted arena without an objective runs too (no score).
  json doc = created.body["arena"];
  doc["mission"]["objective"] = "";
  const Reply free = api.post("/api/v1/simulate", json{{"arena", doc}, {"fsm_config", kExplore}, {"length_s", 5}});
  REQUIRE(free.status == 200);
  CHECK(free.body["runs"][0]["final"].size() == 20);
}

TEST_CASE("pictures over REST: an arena snapshot with a demonstration, a job's t-plot and its best PFSM") {
  TempDir data;
  ServerProcess server(data.path());
  Api api(server.http_port());
  const Reply created = api.post("/api/v1/arenas", json{{"preset", "sac"}});
  const std::string base = "/api/v1/arenas/" + std::to_string(created.body["id"].get<int>());
  const Reply snapshot = api.get(base + "/snapshot.png?demo=1&width=640&height=480");
  REQUIRE(snapshot.status == 200);
  std::string error;
  const auto image = sms::render::decode_png(snapshot.text, error);
  REQUIRE_MESSAGE(image, error);
  CHECK(image->width == 640);
  CHECK(image->height == 480);
  CHECK(api.get(base + "/snapshot.png?revision=1").status == 200);
  CHECK(api.get(base + "/snapshot.png?demo=42").error()["code"] == "invalid_picture");
  CHECK(api.get(base + "/snapshot.png?width=9000").error()["code"] == "invalid_parameter");
  CHECK(api.get(base + "/snapshot.png?revision=7").status == 404);

  REQUIRE(api.patch(base, json{{"mission", {{"length_s", 6.0}}}}, Api::at(1)).status == 200);
  const Reply job = api.post("/api/v1/jobs", json{{"method", "demo-cho"}, {"arena_id", created.body["id"]}, {"iterations", 2}, {"budget", 100}});
  const std::string path = "/api/v1/jobs/" + std::to_string(job.body["id"].get<int>());
  for (int k = 0; k < 600 && api.get(path).body["status"] != "finished"; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  REQUIRE(api.get(path).body["status"] == "finished");
  const Reply tplot = api.get(path + "/tplot.png");
  REQUIRE(tplot.status == 200);
  CHECK(sms::render::decode_png(tplot.text, error)->width == 800);
  const Reply by_simulations = api.get(path + "/tplot.png?x=simulations&width=600&height=400");
  REQUIRE(by_simulations.status == 200);
  CHECK(sms::render::decode_png(by_simulations.text, error)->width == 600);
  CHECK(by_simulations.text != api.get(path + "/tplot.png?width=600&height=400").text);  // another x axis, another picture
  const Reply bad_axis = api.get(path + "/tplot.png?x=seconds");
  CHECK(bad_axis.status == 422);
  CHECK(bad_axis.error()["path"] == "/x");
  // The default protocol is recorded with the job, and its result says it.
  CHECK(api.get(path).body["settings"]["protocol"] == "incremental");
  CHECK(json::parse(api.get(path + "/result").text)["protocol"] == "incremental");
  CHECK(api.get(path).body["settings"]["restarts"] == sms::design::DemoChoSettings{}.restarts);
  CHECK(json::parse(api.get(path + "/result").text)["restarts"] == sms::design::DemoChoSettings{}.restarts);
  // The result carries the arena as the job designed on it, its 6-s runs included.
  CHECK(json::parse(api.get(path + "/result").text)["arena_as_designed"]["mission"]["length_s"] == 6.0);
  CHECK_FALSE(api.get(path).body["settings"].contains("warm_start"));
  // The incremental protocol's features are over the run unless asked otherwise.
  CHECK(api.get(path).body["settings"]["features_over"] == "run");
  // Features at the end: recorded, and measured so (the same first design, other features).
  const Reply at_end = api.post("/api/v1/jobs", json{{"method", "demo-cho"}, {"arena_id", created.body["id"]}, {"iterations", 1}, {"budget", 100},
                                                     {"features_over", "end"}});
  const std::string end_path = "/api/v1/jobs/" + std::to_string(at_end.body["id"].get<int>());
  for (int k = 0; k < 600 && api.get(end_path).body["status"] != "finished"; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  REQUIRE(api.get(end_path).body["status"] == "finished");
  CHECK(api.get(end_path).body["settings"]["features_over"] == "end");
  const json over_result = json::parse(api.get(path + "/result").text), end_result = json::parse(api.get(end_path + "/result").text);
  CHECK(over_result["features_over"] == "run");
  CHECK(end_result["features_over"] == "end");
  CHECK(over_result["t_curve"][0]["design"] == end_result["t_curve"][0]["design"]);
  CHECK(over_result["t_curve"][0]["features"] != end_result["t_curve"][0]["features"]);
  // The reward map of any iteration, and refusals that say what is wrong.
  const Reply reward = api.get(path + "/reward.png?iteration=1&width=450&height=350");
  REQUIRE(reward.status == 200);
  CHECK(sms::render::decode_png(reward.text, error)->width == 450);
  CHECK(api.get(path + "/reward.png").status == 200);
  const Reply no_iteration = api.get(path + "/reward.png?iteration=7");
  CHECK(no_iteration.status == 422);
  CHECK(no_iteration.error()["path"] == "/iteration");
  CHECK(api.get(path + "/reward.png?demo=9").error()["path"] == "/demo");
  CHECK(api.get("/api/v1/jobs/999/reward.png").status == 404);
  const Reply fsm = api.get(path + "/fsm.png?width=400&height=300");
  REQUIRE(fsm.status == 200);
  CHECK(sms::render::decode_png(fsm.text, error)->height == 300);
  const Reply used = api.get(path + "/fsm.png?width=400&height=300&simplify=1&usage=1&runs=2");
  REQUIRE(used.status == 200);
  CHECK(used.text != fsm.text);  // the title says how the runs used it, and the fills show it
  CHECK(api.get(path + "/fsm.png?usage=1&runs=0").error()["path"] == "/runs");

  const Reply evo = api.post("/api/v1/jobs", json{{"method", "evostick"}, {"arena_id", created.body["id"]}, {"budget", 10000000}});
  const std::string evo_path = "/api/v1/jobs/" + std::to_string(evo.body["id"].get<int>());
  CHECK(api.get(evo_path + "/fsm.png").error()["code"] == "not_a_pfsm");
  CHECK(api.get(evo_path + "/reward.png").error()["code"] == "not_demo_cho");
  CHECK(api.post(evo_path + "/cancel", json::object()).status == 202);
  CHECK(api.get("/api/v1/jobs/999/tplot.png").status == 404);

  // Demonstrations that hold at the end: the incremental protocol's default is the run's second
  // half, the thesis's stays the end; an explicit timing still wins.
  REQUIRE(api.patch(base, json{{"mission", {{"demonstrations_hold", "at-the-end"}}}}, Api::at(2)).status == 200);
  CHECK(api.get(base).body["arena"]["mission"]["demonstrations_hold"] == "at-the-end");
  const auto timing_of = [&](json body) {
    body.update(json{{"method", "demo-cho"}, {"arena_id", created.body["id"]}, {"iterations", 1}, {"budget", 100}});
    const Reply queued = api.post("/api/v1/jobs", body);
    REQUIRE(queued.status == 202);
    const std::string queued_path = "/api/v1/jobs/" + std::to_string(queued.body["id"].get<int>());
    api.post(queued_path + "/cancel", json::object());
    return queued.body["settings"]["features_over"].get<std::string>();
  };
  CHECK(timing_of(json::object()) == "late");
  CHECK(timing_of(json{{"protocol", "thesis"}}) == "end");
  CHECK(timing_of(json{{"features_over", "run"}}) == "run");
  CHECK(api.patch(base, json{{"mission", {{"demonstrations_hold", "sometimes"}}}}, Api::at(3)).error()["path"] == "/mission/demonstrations_hold");
}

TEST_CASE("Build stores the arena as a named .argos on the server, and arenas carry their wall geometry") {
  TempDir data;
  ServerProcess server(data.path());
  Api api(server.http_port());
  const Reply created = api.post("/api/v1/arenas", json{{"preset", "aac"}});
  REQUIRE(created.status == 201);
  CHECK(created.body["geometry"]["walls"].size() == 12);
  CHECK(created.body["geometry"]["floor"].size() == 12);
  CHECK(created.body["geometry"]["outer_radius"].get<double>() > 1.2);
  const std::string base = "/api/v1/arenas/" + std::to_string(created.body["id"].get<int>());
  const Reply built = api.post(base + "/builds", json{{"name", "my_aac.argos"}});
  REQUIRE(built.status == 201);
  CHECK(built.body["name"] == "my_aac");
  CHECK(built.body["revision"] == 1);
  const Reply file = api.get("/api/v1/builds/my_aac.argos");
  REQUIRE(file.status == 200);
  CHECK(file.text == api.get(base + "/export.argos").text);
  CHECK(api.get("/api/v1/builds").body["builds"].size() == 1);
  CHECK(api.post(base + "/builds", json{{"name", "../../etc/passwd"}}).error()["code"] == "invalid_build");
  CHECK(api.post(base + "/builds", json{{"name", ".hidden"}}).error()["code"] == "invalid_build");
  CHECK(api.post(base + "/builds", json::object()).error()["code"] == "invalid_build");
  CHECK(api.get("/api/v1/builds/nothing.argos").status == 404);
  CHECK(!std::filesystem::exists(data.path() / "my_aac.argos"));
}
