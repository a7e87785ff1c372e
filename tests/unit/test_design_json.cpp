// A Demonstration-Cho result written and read back, as `studio design --resume` needs it.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "core/arena/presets.hpp"
#include "core/design/retired_settings.hpp"
#include "core/formats/design_json.hpp"
#include "core/formats/reality_model_json.hpp"
#include "core/formats/text_digest.hpp"
#include "test_support.hpp"

using namespace sms;

namespace {

design::DemoChoEvent event(int i, double t, std::optional<double> score, std::vector<double> features) {
  design::DemoChoEvent e;
  e.iteration = i;
  e.t = t;
  e.w_norm = 1;
  e.design = "--nstates 1 --s0 " + std::to_string(i);
  e.best_design = "--nstates 1 --s0 0";
  e.best_t = t;
  e.best_true_score = score;
  e.runs_used = 10 * (i + 1);
  e.features = std::move(features);
  return e;
}

std::string sample_json() {
  design::DemoChoSettings s;
  s.iterations = 7;
  s.budget_per_iteration = 321;
  s.feature_runs = 4;
  s.evaluation_runs = 3;
  s.features = design::FeatureKind::Patches;
  s.features_over = design::FeatureTiming::Run;
  s.race_test = design::RaceTest::TTestHolm;
  s.seed = 9223372036854775813ULL;
  design::DemoChoResult r;
  r.events = {event(0, 0.1 + 0.2, std::nullopt, {1.0 / 3, 1e-300, 0.7}), event(1, 2.0 / 7, 12.5, {0.1, 0.2, 5e-324})};
  r.best_design = r.events.back().best_design;
  r.best_t = r.events.back().best_t;
  r.best_true_score = 12.5;
  r.runs_used = 57;
  r.stopped = true;
  const DesignContext context{"AAC", "AAC", s.seed, 12.25, std::nullopt, "0123456789abcdef", "--nstates 1 --s0 0 --rwm0 5"};
  return write_demo_cho_json(r, s, context);
}

}  // namespace

TEST_CASE("a Demonstration-Cho result reads back as written, its features to the last bit") {
  std::string error;
  const auto file = read_demo_cho_json(sample_json(), error);
  REQUIRE_MESSAGE(file, error);
  CHECK(file->context.arena == "AAC");
  CHECK(file->context.arena_digest == "0123456789abcdef");
  CHECK(file->context.seconds == 12.25);
  CHECK(nlohmann::json::parse(sample_json())["best"]["simplified_fsm_config"] == "--nstates 1 --s0 0 --rwm0 5");  // beside the design
  CHECK(file->settings.seed == 9223372036854775813ULL);
  CHECK(file->settings.iterations == 7);
  CHECK(file->settings.budget_per_iteration == 321);
  CHECK(file->settings.feature_runs == 4);
  CHECK(file->settings.evaluation_runs == 3);
  CHECK(file->settings.features == design::FeatureKind::Patches);
  CHECK(file->settings.features_over == design::FeatureTiming::Run);
  CHECK(file->settings.race_test == design::RaceTest::TTestHolm);
  CHECK(file->result.runs_used == 57);
  CHECK(file->result.stopped);
  REQUIRE(file->result.events.size() == 2);
  const auto& first = file->result.events[0];
  CHECK(first.t == 0.1 + 0.2);
  CHECK_FALSE(first.best_true_score.has_value());
  CHECK(first.features == std::vector<double>{1.0 / 3, 1e-300, 0.7});
  const auto& second = file->result.events[1];
  CHECK(second.iteration == 1);
  CHECK(second.t == 2.0 / 7);
  CHECK(second.best_true_score == 12.5);
  CHECK(second.runs_used == 20);
  CHECK(second.design == "--nstates 1 --s0 1");
  CHECK(second.features == std::vector<double>{0.1, 0.2, 5e-324});
  CHECK(file->result.best_design == "--nstates 1 --s0 0");
  CHECK(file->result.best_true_score == 12.5);
}

TEST_CASE("a Demonstration-Cho result written before the features were recorded reads with the old defaults") {
  auto doc = nlohmann::json::parse(sample_json());
  for (const char* key : {"arena_digest", "feature_runs", "evaluation_runs", "features", "features_over", "test_type"}) doc.erase(key);
  for (auto& e : doc["t_curve"]) e.erase("features");
  std::string error;
  const auto file = read_demo_cho_json(doc.dump(), error);
  REQUIRE_MESSAGE(file, error);
  CHECK(file->context.arena_digest.empty());
  CHECK(file->settings.feature_runs == 10);
  CHECK(file->settings.evaluation_runs == 10);
  CHECK(file->settings.features == design::FeatureKind::PatchesObstaclesNeighbours);
  CHECK(file->settings.features_over == design::FeatureTiming::End);
  CHECK(file->settings.race_test == design::RaceTest::Friedman);
  CHECK(file->result.events[1].features.empty());
  doc["features_over"] = "final";
  CHECK_FALSE(read_demo_cho_json(doc.dump(), error));
  CHECK(error.find("/features_over") != std::string::npos);
}

TEST_CASE("an incremental result keeps its restarts, and one written before they existed reads 0") {
  design::DemoChoSettings s;
  s.protocol = design::DemoChoProtocol::Incremental;
  s.restarts = 2;
  design::DemoChoResult r;
  r.events = {event(0, 0.5, std::nullopt, {0.25})};
  r.best_design = r.events[0].best_design;
  r.end = design::DemoChoEnd::Budget;
  const std::string text = write_demo_cho_json(r, s, {"AAC", "AAC", 1, 1.0, std::nullopt, "0123456789abcdef"});
  std::string error;
  auto file = read_demo_cho_json(text, error);
  REQUIRE_MESSAGE(file, error);
  CHECK(file->settings.restarts == 2);
  CHECK(file->retired.empty());
  CHECK(file->result.end == design::DemoChoEnd::Budget);
  auto doc = nlohmann::json::parse(text);
  CHECK(doc["version"] == kDesignFormatVersion);
  for (const char* retired : {"warm_start", "progress", "stall_growth"}) CHECK_FALSE(doc.contains(retired));
  doc.erase("restarts");
  file = read_demo_cho_json(doc.dump(), error);
  REQUIRE_MESSAGE(file, error);
  CHECK(file->settings.restarts == 0);
  doc["restarts"] = -1;
  CHECK_FALSE(read_demo_cho_json(doc.dump(), error));
  CHECK(error == "/restarts: expected a count");
}

namespace {

// A one-iteration result of the protocol, as written.
nlohmann::json one_iteration_result(design::DemoChoProtocol protocol) {
  design::DemoChoSettings s;
  s.protocol = protocol;
  design::DemoChoResult r;
  r.events = {event(0, 0.5, std::nullopt, {0.25})};
  r.best_design = r.events[0].best_design;
  return nlohmann::json::parse(write_demo_cho_json(r, s, {"AAC", "AAC", 1, 1.0, std::nullopt, "0123456789abcdef"}));
}

}  // namespace

TEST_CASE("a result made with a retired setting reads, names it, and says which studio resumes it") {
  auto doc = one_iteration_result(design::DemoChoProtocol::Incremental);
  doc["version"] = 1;
  // The retired settings at their kept values are no retired setting.
  doc["warm_start"] = "continue";
  doc["progress"] = "lower";
  doc["stall_growth"] = 1;
  std::string error;
  auto file = read_demo_cho_json(doc.dump(), error);
  REQUIRE_MESSAGE(file, error);
  CHECK(file->retired.empty());
  doc["warm_start"] = "fresh";
  doc["progress"] = "epsilon";
  doc["stall_growth"] = 2;
  doc["features"] = "final-inside";
  file = read_demo_cho_json(doc.dump(), error);
  REQUIRE_MESSAGE(file, error);
  CHECK(design::describe(file->retired) == "--features final-inside, --warm-start fresh, --progress epsilon and --stall-growth 2.0");
  CHECK(file->result.events.size() == 1);
  const std::string refusal = design::resume_refusal(file->retired);
  CHECK(refusal.find("no longer runs") != std::string::npos);
  CHECK(refusal.find(std::string(design::kRetiredSettingsCommit)) != std::string::npos);
  // A value that no studio wrote is an error, as before.
  doc["warm_start"] = "hot";
  CHECK_FALSE(read_demo_cho_json(doc.dump(), error));
  CHECK(error.find("/warm_start") == 0);
  doc["warm_start"] = "fresh";
  doc["stall_growth"] = 17;
  CHECK_FALSE(read_demo_cho_json(doc.dump(), error));
  CHECK(error == "/stall_growth: expected a number from 1.0 to 16.0");
}

TEST_CASE("an incremental result without best_by took the lowest-t design: it reads, and its resume names the studio that ran that") {
  auto doc = one_iteration_result(design::DemoChoProtocol::Incremental);
  CHECK(doc["best_by"] == std::string(design::kBestBy));
  doc.erase("best_by");
  std::string error;
  auto file = read_demo_cho_json(doc.dump(), error);
  REQUIRE_MESSAGE(file, error);
  CHECK(design::describe(file->retired) == "the best design by t alone");
  const std::string refusal = design::resume_refusal(file->retired);
  CHECK(refusal.find(std::string(design::kBestByTAloneCommit)) != std::string::npos);
  // With a setting the older studio retired too, that older studio resumes it.
  doc["warm_start"] = "fresh";
  file = read_demo_cho_json(doc.dump(), error);
  REQUIRE_MESSAGE(file, error);
  CHECK(design::resume_refusal(file->retired).find(std::string(design::kRetiredSettingsCommit)) != std::string::npos);
  doc.erase("warm_start");
  doc["best_by"] = "t";
  CHECK_FALSE(read_demo_cho_json(doc.dump(), error));
  CHECK(error == "/best_by: expected \"t-or-closer\"");
  // The thesis's loop takes the lowest-t design, as it always did: nothing is retired.
  const auto thesis = one_iteration_result(design::DemoChoProtocol::Thesis);
  CHECK_FALSE(thesis.contains("best_by"));
  file = read_demo_cho_json(thesis.dump(), error);
  REQUIRE_MESSAGE(file, error);
  CHECK(file->retired.empty());
}

TEST_CASE("a result carries the arena it was designed on, overrides included, and reads it back") {
  Arena arena = make_preset("aac").value();
  arena.mission.length_s = 30;
  design::DemoChoSettings s;
  design::DemoChoResult r;
  r.events = {event(0, 0.5, std::nullopt, {0.25})};
  r.best_design = r.events[0].best_design;
  DesignContext context{"AAC", "AAC", 1, 1.0, std::nullopt, "0123456789abcdef"};
  context.arena_json = write_arena_json(arena);
  const std::string text = write_demo_cho_json(r, s, context);
  CHECK(is_design_result(text));
  std::string error;
  const auto file = read_demo_cho_json(text, error);
  REQUIRE_MESSAGE(file, error);
  REQUIRE(file->designed_arena);
  CHECK(file->designed_arena->mission.length_s == 30);
  CHECK(write_arena_json(*file->designed_arena) == context.arena_json);
  const ArenaReadResult read = read_designed_arena(text);
  REQUIRE(read.arena);
  CHECK(write_arena_json(*read.arena) == context.arena_json);
  REQUIRE(best_controller_of(text));
  CHECK(best_controller_of(text)->text == r.best_design);
  // A result without one (version 1) reads the preset of its fingerprint, or says what to give.
  auto doc = nlohmann::json::parse(text);
  doc.erase("arena_as_designed");
  const ArenaReadResult unknown = read_designed_arena(doc.dump());
  CHECK_FALSE(unknown.arena);
  REQUIRE(unknown.problems.size() == 1);
  CHECK(unknown.problems[0].message.find("give the arena file") != std::string::npos);
  const Arena preset = make_preset("aac").value();
  doc["arena_digest"] = text_digest(write_arena_json(preset));
  const ArenaReadResult found = read_designed_arena(doc.dump());
  REQUIRE(found.arena);
  CHECK(write_arena_json(*found.arena) == write_arena_json(preset));
  // A damaged arena inside a result names where.
  doc = nlohmann::json::parse(text);
  doc["arena_as_designed"]["mission"]["robots"] = "many";
  CHECK_FALSE(read_demo_cho_json(doc.dump(), error));
  CHECK(error.find("/arena_as_designed") == 0);
  CHECK_FALSE(is_design_result(R"({"format": "swarm-mission-studio/arena"})"));
}

TEST_CASE("what is not a Demonstration-Cho result is refused with the field that is wrong") {
  const auto refused = [](const std::string& text) {
    std::string error;
    CHECK_FALSE(read_demo_cho_json(text, error));
    return error;
  };
  CHECK(refused("{").rfind("not valid JSON: ", 0) == 0);
  CHECK(refused("[1]") == "not a JSON object");
  CHECK(refused(R"({"format": "swarm-mission-studio/design", "method": "chocolate"})").find("not a Demonstration-Cho design") !=
        std::string::npos);
  const auto with = [](const char* pointer, const nlohmann::json& value) {
    auto doc = nlohmann::json::parse(sample_json());
    doc[nlohmann::json::json_pointer(pointer)] = value;
    return doc.dump();
  };
  CHECK(refused(with("/budget_per_iteration", "many")) == "/budget_per_iteration: expected an integer");
  CHECK(refused(with("/t_curve", 3)) == "/t_curve: expected an array");
  CHECK(refused(with("/t_curve/1/t", "low")) == "/t_curve/1/t: expected a number");
  CHECK(refused(with("/t_curve/0/features", nlohmann::json::array({1, "x"}))) == "/t_curve/0/features: expected an array of numbers");
  CHECK(refused(with("/t_curve/1/best_true_score", "high")) == "/t_curve/1/best_true_score: expected a number or null");
  CHECK(refused(with("/test_type", "z-test")).find("/test_type: 'z-test' is not irace's") == 0);
  CHECK(refused(with("/feature_runs", 2.5)) == "/feature_runs: expected an integer");
}

TEST_CASE("the protocol comparison kept in docs/results reads back, each incremental design within its thesis twin's simulations") {
  for (int seed = 1; seed <= 5; ++seed) {
    std::string error;
    const auto dir = test::source_dir() / "docs/results/protocols";
    const auto incremental = read_demo_cho_json(test::read_file(dir / ("continue-" + std::to_string(seed) + ".json")), error);
    REQUIRE_MESSAGE(incremental, error);
    const auto thesis = read_demo_cho_json(test::read_file(dir / ("thesis-" + std::to_string(seed) + ".json")), error);
    REQUIRE_MESSAGE(thesis, error);
    CHECK(incremental->settings.protocol == design::DemoChoProtocol::Incremental);
    CHECK(thesis->settings.protocol == design::DemoChoProtocol::Thesis);
    CHECK(incremental->settings.seed == static_cast<std::uint64_t>(seed));
    CHECK(incremental->result.runs_used <= thesis->result.runs_used);
    int simulations = 0;
    for (const auto& e : incremental->result.events) simulations += e.simulations;
    CHECK(simulations == incremental->result.runs_used);
  }
}

TEST_CASE("a robust result records the reality model it drew from, and reads it back as the studio writes it") {
  design::DemoChoSettings s;
  design::DemoChoResult r;
  r.events = {event(0, 0.5, std::nullopt, {0.25})};
  r.best_design = r.events[0].best_design;
  DesignContext context{"SAC", "SAC", 1, 1.0, std::nullopt, "0123456789abcdef"};
  sim::RealityModel model = sim::default_reality_model();
  model.spans[0].high = 0.2;
  context.robust_model_json = write_reality_model_json(model);
  const std::string text = write_demo_cho_json(r, s, context);
  auto doc = nlohmann::json::parse(text);
  CHECK(doc["robust"]["reality_digest"] == text_digest(context.robust_model_json));
  CHECK(doc["robust"]["reality_model"]["parameters"]["proximity_noise"]["high"] == 0.2);
  std::string error;
  auto file = read_demo_cho_json(text, error);
  REQUIRE_MESSAGE(file, error);
  CHECK(file->context.robust_model_json == context.robust_model_json);
  // A plain design has no "robust" and reads back as one.
  CHECK_FALSE(nlohmann::json::parse(write_demo_cho_json(r, s, {"SAC", "SAC", 1, 1.0, std::nullopt, "0123456789abcdef"})).contains("robust"));
  doc["robust"]["reality_model"]["parameters"]["rab_loss"]["low"] = "much";
  CHECK_FALSE(read_demo_cho_json(doc.dump(), error));
  CHECK(error == "/robust/reality_model/parameters/rab_loss/low: a number is expected");
  doc["robust"] = true;
  CHECK_FALSE(read_demo_cho_json(doc.dump(), error));
  CHECK(error.rfind("/robust: expected an object", 0) == 0);
}
