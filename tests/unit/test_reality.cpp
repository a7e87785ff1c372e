#include <doctest/doctest.h>

#include <cmath>

#include "core/arena/presets.hpp"
#include "core/control/pfsm.hpp"
#include "core/design/portfolio.hpp"
#include "core/formats/arena_json.hpp"
#include "core/formats/reality_model_json.hpp"
#include "core/missions/objective.hpp"
#include "core/sim/assessment.hpp"
#include "core/sim/run.hpp"
#include "test_support.hpp"

using namespace sms;
using namespace sms::sim;

namespace {

constexpr const char* kStopOnBlack = "--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1";
constexpr const char* kRepulsion = "--nstates 1 --s0 5 --rep0 3";

Arena aac_for(double seconds) {
  Arena arena = *make_preset("aac");
  arena.mission.length_s = seconds;
  return arena;
}

// A model whose every range is the design model's value alone.
RealityModel design_only() {
  RealityModel model = default_reality_model();
  for (int k = 0; k < kRealityParameters; ++k) {
    const double v = design_model_value(static_cast<RealityParameter>(k));
    model.spans[static_cast<std::size_t>(k)] = {v, v, "fixed"};
  }
  return model;
}

}  // namespace

TEST_CASE("a run given the design model as its reality is the run given none, draw for draw") {
  const CompiledArena arena(aac_for(20));
  for (const char* fsm : {kStopOnBlack, kRepulsion}) {
    CAPTURE(fsm);
    const control::PfsmFactory controllers(test::parsed_pfsm(fsm));
    RunSettings plain = settings_for(arena.arena());
    RunSettings given = plain;
    given.reality = &RunReality::design_model();
    const RunResult a = run(arena, controllers, nullptr, 5, plain), b = run(arena, controllers, nullptr, 5, given);
    for (std::size_t i = 0; i < a.final.size(); ++i) CHECK(a.final[i].position == b.final[i].position);
  }
}

TEST_CASE("pseudo-realities are drawn within the model's ranges, the same for a seed and index, per robot for the wheels") {
  const RealityModel model = default_reality_model();
  CHECK(reality_model_faults(model).empty());
  const RunReality a = draw_pseudo_reality(model, 7, 0, 20), again = draw_pseudo_reality(model, 7, 0, 20);
  const RunReality other = draw_pseudo_reality(model, 7, 1, 20);
  CHECK(a.rab_loss == again.rab_loss);
  CHECK(a.robots.size() == 20);
  CHECK(a.robots[3].left_gain == again.robots[3].left_gain);
  CHECK(a.rab_loss != other.rab_loss);
  for (int k = 0; k < kRealityParameters; ++k) {
    const auto p = static_cast<RealityParameter>(k);
    CAPTURE(reality_parameter_name(p));
    for (const RunReality* r : {&a, &other}) {
      CHECK(reality_value(*r, p) >= model.span(p).low);
      CHECK(reality_value(*r, p) <= model.span(p).high);
    }
  }
  for (const RobotDeviation& d : a.robots) CHECK((d.left_gain >= 0.9 && d.left_gain <= 1.1 && d.right_gain >= 0.9 && d.right_gain <= 1.1));
  // A fixed range is its value exactly.
  const RunReality fixed = draw_pseudo_reality(design_only(), 7, 0, 20);
  CHECK(fixed.rab_loss == epuck_model::kRabLossProbability);
  CHECK(fixed.robots[0].left_gain == 1);
}

TEST_CASE("the default reality model file is the studio's model, and reads back as it") {
  const std::string file = test::read_file(test::source_dir() / "assets/reality/e-puck.json");
  CHECK(file == write_reality_model_json(default_reality_model()));
  const RealityModelRead read = read_reality_model_json(file);
  REQUIRE_MESSAGE(read.model, (read.errors.empty() ? "" : read.errors.front()));
  for (int k = 0; k < kRealityParameters; ++k) {
    CHECK(read.model->spans[static_cast<std::size_t>(k)].low == default_reality_model().spans[static_cast<std::size_t>(k)].low);
    CHECK(read.model->spans[static_cast<std::size_t>(k)].high == default_reality_model().spans[static_cast<std::size_t>(k)].high);
  }
}

TEST_CASE("a reality model file is refused where it is wrong, and what it leaves out keeps the design model's value") {
  const std::string head = R"({"format": "swarm-mission-studio/reality-model", "version": 1, "parameters": )";
  const RealityModelRead only_loss = read_reality_model_json(head + R"({"rab_loss": {"low": 0.9, "high": 0.95, "source": "x"}}})");
  REQUIRE(only_loss.model);
  CHECK(only_loss.model->span(RealityParameter::RabLoss).low == 0.9);
  CHECK(only_loss.model->span(RealityParameter::ProximityNoise).low == epuck_model::kSensorNoise);
  CHECK(only_loss.model->span(RealityParameter::ProximityNoise).high == epuck_model::kSensorNoise);
  const auto first_error = [&](const std::string& text) {
    const RealityModelRead r = read_reality_model_json(text);
    CHECK_FALSE(r.model);
    return r.errors.empty() ? std::string() : r.errors.front();
  };
  CHECK(first_error(head + R"({"rab_los": {"low": 0.9, "high": 0.95}}})").find("/parameters/rab_los: unknown parameter") == 0);
  CHECK(first_error(head + R"({"rab_loss": {"low": 0.95, "high": 0.9}}})") == "/parameters/rab_loss: the range 0.95 - 0.9 ends before it starts");
  CHECK(first_error(head + R"({"rab_loss": {"low": 0.5, "high": 1.5}}})").find("/parameters/rab_loss: the range must lie within 0 - 1") == 0);
  CHECK(first_error(head + R"({"wheel_noise": {"low": "a", "high": 0.1}}})") == "/parameters/wheel_noise/low: a number is expected");
  CHECK(first_error(head + R"({"wheel_noise": {"high": 0.1}}})") == "/parameters/wheel_noise: both low and high are needed");
  CHECK(first_error(R"({"format": "other", "version": 1, "parameters": {}})").find("/format") == 0);
  CHECK(first_error("{").find("not valid JSON") == 0);
}

TEST_CASE("an assessment: the design model's runs are plain runs, the outcome does not depend on threads, a fixed model drops nothing") {
  const CompiledArena arena(aac_for(30));
  const control::PfsmFactory controllers(test::parsed_pfsm(kStopOnBlack));
  const RunSettings settings = settings_for(arena.arena());
  const Assessment one = assess(arena, controllers, default_reality_model(), settings, {3, 4, 11, 1});
  const Assessment three = assess(arena, controllers, default_reality_model(), settings, {3, 4, 11, 3});
  CHECK(one.design == three.design);
  REQUIRE(one.pseudo.size() == 3);
  for (std::size_t r = 0; r < 3; ++r) CHECK(one.pseudo[r].scores == three.pseudo[r].scores);
  auto objective = missions::make_objective("AAC", arena.arena());
  CHECK(one.design[2] == run(arena, controllers, objective.objective.get(), 13, settings).score->score);
  const Assessment fixed = assess(arena, controllers, design_only(), settings, {2, 4, 11, 2});
  for (const PseudoRealityScores& p : fixed.pseudo) CHECK(p.scores == fixed.design);
  CHECK(fixed.drop() == 0);
}

TEST_CASE("a pseudo-reality whose ground sensor is noisier misses the black disc: stopping on black loses") {
  const CompiledArena arena(aac_for(60));
  const control::PfsmFactory controllers(test::parsed_pfsm(kStopOnBlack));
  RealityModel noisy_ground = design_only();
  noisy_ground.spans[static_cast<std::size_t>(RealityParameter::GroundNoise)] = {0.2, 0.2, "test"};
  const Assessment a = assess(arena, controllers, noisy_ground, settings_for(arena.arena()), {2, 6, 1, 2});
  // Black reads below 0.03 on (0.2 + 0.03) / 0.4 of the noise's span: 8.6 of 15 samples on
  // average vote black, and more than 10 are needed.
  CHECK(a.pseudo_median() < 0.85 * a.design_median());
  CHECK(a.drop() > 0);
}

TEST_CASE("a portfolio: the lowest-t design, then the farthest by features among the better half, each design once") {
  std::vector<design::DemoChoEvent> events;
  const auto add = [&](const char* design, double t, std::vector<double> features) {
    design::DemoChoEvent e;
    e.iteration = static_cast<int>(events.size());
    e.design = design;
    e.t = t;
    e.features = std::move(features);
    events.push_back(e);
  };
  add("a", 1.0, {0, 0});
  add("b", 1.1, {0.1, 0});   // close to a
  add("c", 1.2, {1, 1});     // far from a
  add("a", 0.9, {0, 0});     // a again, lower: its lowest-t iteration counts
  add("d", 5.0, {10, 10});   // farthest, but in the worse half
  add("e", 1.3, {0, 1});
  add("f", 9.0, {-10, 0});   // worse half
  add("g", 1.15, {});        // no features (an older result): left out
  const auto picks = design::diverse_designs(events, 3);
  REQUIRE(picks.size() == 3);
  CHECK(events[picks[0].event].design == "a");
  CHECK(picks[0].event == 3);
  CHECK(picks[0].distance == 0);
  CHECK(events[picks[1].event].design == "c");
  CHECK(picks[1].distance == doctest::Approx(std::sqrt(2.0)));
  // The better half of the six distinct designs is a, b and c: e (1.3) is not among them.
  CHECK(events[picks[2].event].design == "b");
  CHECK(picks[2].distance == doctest::Approx(0.1));
  CHECK(design::diverse_designs(events, 100).size() == 6);  // every distinct design with features
  CHECK(design::diverse_designs({}, 3).empty());
}

TEST_CASE("an arena may name its robots' reality model: it reads back, is version 2, and is what assessments draw from") {
  Arena arena = aac_for(20);
  CHECK(reality_model_of(arena).spans[0].high == default_reality_model().spans[0].high);
  const RealityModel fixed = design_only();
  arena.reality_model_json = write_reality_model_json(fixed);
  const std::string text = write_arena_json(arena);
  CHECK(text.find("\"version\": 2") != std::string::npos);
  ArenaReadResult back = read_arena_json(text);
  REQUIRE_MESSAGE(back.arena, test::all(back.problems));
  CHECK(*back.arena == arena);
  CHECK(reality_model_of(*back.arena).spans[static_cast<std::size_t>(RealityParameter::RabLoss)].high == fixed.spans[static_cast<std::size_t>(RealityParameter::RabLoss)].high);
  // A model that is wrong is refused where it is wrong, inside the arena.
  std::string wrong = text;
  const std::string key = "\"rab_loss\": {";
  const std::size_t at = wrong.find(key);
  REQUIRE(at != std::string::npos);
  wrong.insert(at + key.size(), "\"extra\": 1, ");
  const ArenaReadResult refused = read_arena_json(wrong);
  CHECK_FALSE(refused.arena);
  CHECK(test::has_problem_at(refused.problems, "/reality_model/parameters/rab_loss/extra"));
  // Without one, an arena is written as before.
  CHECK(write_arena_json(aac_for(20)).find("reality_model") == std::string::npos);
}
