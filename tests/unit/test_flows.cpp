// Demonstrated flows: the file formats, validation with located errors, the trips a run
// counts, and the features Demonstration-Cho compares.
#include <doctest/doctest.h>

#include "core/arena/flows.hpp"
#include "core/arena/presets.hpp"
#include "core/arena/validation.hpp"
#include "core/design/demo_cho_features.hpp"
#include "core/exec/simulation_target.hpp"
#include "core/formats/arena_argos.hpp"
#include "core/formats/arena_json.hpp"
#include "core/sim/trip_counter.hpp"
#include "test_support.hpp"

using namespace sms;
using doctest::Approx;
using sms::test::all;
using sms::test::has_problem_at;

namespace {

const FlowRegion kBlack{FlowRegion::Kind::Color, 0, FloorColor::Black};

FlowRegion patch(ElementId id) { return {FlowRegion::Kind::Patch, id}; }

// Foraging with its flow, and robots placed in the nest as a second demonstration.
Arena foraging_with_nest_demo() {
  Arena arena = *make_preset("foraging");
  std::vector<RobotPose> in_nest;
  for (int k = 0; k < arena.mission.robots; ++k) in_nest.push_back({{-0.7 + 0.074 * k, -0.9}, 0});
  add_demonstration(arena, Demonstration{0, "in the nest", in_nest, {}, std::nullopt});
  return arena;
}

}  // namespace

TEST_CASE("flows round-trip through JSON and .argos, and only an arena with flows is written as version 2") {
  Arena arena = *make_preset("foraging");
  add_spawn(arena, SpawnArea{0, Quad{{0, 0.8}, 0.6, 0.3, 0}});
  arena.demonstrations[0].flows.push_back({{FlowRegion::Kind::Spawn, arena.spawns[0].id}, patch(arena.patches[0].id), 0.25});
  const std::string text = write_arena_json(arena);
  CHECK(text.find("\"version\": 2") != std::string::npos);
  const auto back = read_arena_json(text);
  REQUIRE_MESSAGE(back.arena, all(back.problems));
  CHECK(*back.arena == arena);
  const auto argos = read_arena_argos(write_arena_argos(arena));
  REQUIRE_MESSAGE(argos.arena, all(argos.problems));
  CHECK(argos.arena->demonstrations == arena.demonstrations);
  CHECK(write_arena_json(*make_preset("aac")).find("\"version\": 1") != std::string::npos);
  CHECK(write_arena_json(*make_preset("aac")).find("flows") == std::string::npos);
}

TEST_CASE("a malformed flow in a file names where it is and what is wrong") {
  const auto read = [](const std::string& flow) {
    return read_arena_json(R"({"format": "swarm-mission-studio/arena", "version": 2, "demonstrations": [{"robots": [], "flows": [)" + flow + "]}]}").problems;
  };
  CHECK(has_problem_at(read(R"({"from": {"patch": 1, "spawn": 2}, "to": {"patch": 1}})"), "/demonstrations/0/flows/0/from"));
  CHECK(has_problem_at(read(R"({"from": {"color": "purple"}, "to": {"patch": 1}})"), "/demonstrations/0/flows/0/from/color"));
  CHECK(has_problem_at(read(R"({"from": {"lake": 1}, "to": {"patch": 1}})"), "/demonstrations/0/flows/0/from/lake"));
  CHECK(has_problem_at(read(R"({"from": {"patch": 1}})"), "/demonstrations/0/flows/0/to"));
  CHECK(has_problem_at(read(R"({"from": {"patch": 1}, "to": {"patch": 2}, "rate": "often"})"), "/demonstrations/0/flows/0/rate"));
  CHECK(has_problem_at(read(R"({"from": {"patch": 1}, "to": {"patch": 2}, "speed": 3})"), "/demonstrations/0/flows/0/speed"));
  const auto argos = read_arena_argos(R"(<argos-configuration><loop_functions><demonstration name="d"><flow from="lake:1" to="patch:2"/></demonstration></loop_functions></argos-configuration>)");
  CHECK(all(argos.problems).find("patch:ID, spawn:ID or color:COLOUR, not 'lake:1'") != std::string::npos);
}

TEST_CASE("validation places each flow problem: a region the arena lacks, one region twice, a rate the robots cannot reach") {
  Arena arena = *make_preset("foraging");
  CHECK_MESSAGE(validate(arena).empty(), all(validate(arena)));  // a flow-only demonstration is a demonstration
  const ElementId nest = arena.patches[2].id;
  auto with_flow = [&](Flow flow) {
    Arena a = arena;
    a.demonstrations[0].flows = {flow};
    return validate(a);
  };
  CHECK(has_problem_at(with_flow({patch(99), patch(nest), std::nullopt}), "/demonstrations/0/flows/0/from"));
  CHECK(has_problem_at(with_flow({{FlowRegion::Kind::Color, 0, FloorColor::Gray}, patch(nest), std::nullopt}), "/demonstrations/0/flows/0/from/color"));
  const Problems same = with_flow({kBlack, kBlack, std::nullopt});
  CHECK(has_problem_at(same, "/demonstrations/0/flows/0/to"));
  CHECK(all(same).find("to the same region") != std::string::npos);
  // The sources are 0.45 m from the nest: at 12 cm/s a robot makes at most 8 trips a minute.
  CHECK(region_distance(arena, kBlack, patch(nest)) == Approx(0.45));
  CHECK(max_rate_per_minute(0.45) == Approx(8));
  CHECK(with_flow({kBlack, patch(nest), 8.0}).empty());
  const Problems fast = with_flow({kBlack, patch(nest), 9.0});
  CHECK(has_problem_at(fast, "/demonstrations/0/flows/0/rate"));
  CHECK(all(fast).find("at most 8 at the e-puck's top speed over 0.45 m") != std::string::npos);
  CHECK(has_problem_at(with_flow({kBlack, patch(nest), -1.0}), "/demonstrations/0/flows/0/rate"));
  arena.demonstrations[0].flows.clear();
  CHECK(has_problem_at(validate(arena), "/demonstrations/0/robots"));  // nothing demonstrated at all
}

TEST_CASE("a trip is a robot that was in the first region and then enters the second, once per entry") {
  const Arena arena = *make_preset("foraging");
  sim::TripCounter trips(arena, 2);
  REQUIRE_FALSE(trips.empty());
  trips.observe({{0.75, 0}, {0, -0.9}});  // robot 0 on a source; robot 1 starts in the nest
  trips.observe({{0.5, -0.3}, {0, -0.9}});
  trips.observe({{0.4, -0.7}, {0, -0.9}});  // robot 0 enters the nest: one trip; robot 1 never left
  trips.observe({{0.4, -0.8}, {0, -0.9}});
  CHECK(trips.trips() == std::vector<int>{1});
  trips.observe({{0.4, -0.5}, {0, -0.5}});  // out and back in without a source: no trip
  trips.observe({{0.4, -0.7}, {0, -0.7}});
  CHECK(trips.trips() == std::vector<int>{1});
  trips.observe({{-0.75, 0.05}, {0, -0.7}});
  trips.observe({{-0.5, -0.7}, {0, -0.7}});
  CHECK(trips.trips() == std::vector<int>{2});
  CHECK(sim::TripCounter(*make_preset("aac"), 2).empty());
}

TEST_CASE("on Foraging a run's trips from the sources to the nest are the items the objective counts") {
  const Arena arena = *make_preset("foraging");
  exec::SimulationTarget target{arena, "Foraging", sim::settings_for(arena)};
  exec::TargetWorker worker(target);
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    CAPTURE(seed);
    const exec::Outcome o = worker.run({exec::ControllerKind::Pfsm, "--nstates 1 --s0 0 --rwm0 50", seed});
    REQUIRE(o.trips.size() == 1);
    CHECK(o.trips[0] == o.score);
  }
}

TEST_CASE("flow features: trips over the most the top speed allows, rates alike, parts a demonstration leaves out taken from the others") {
  const Arena arena = foraging_with_nest_demo();
  const design::FeatureMap map = design::feature_map(arena, design::FeatureKind::PatchesObstaclesNeighbours);
  const auto demos = design::demonstration_features(arena, design::FeatureKind::PatchesObstaclesNeighbours);
  REQUIRE(demos.size() == 2);
  // 20 robots x 4 patch features each... 3 patches and the neighbours: 80 position features, then the flow.
  REQUIRE(demos[0].size() == 81);
  CHECK(demos[0][80] == 1);  // as often as they can
  CHECK(demos[1][80] == 1);  // the nest demonstration says nothing of the flow: it takes the flow's
  CHECK(demos[0].head(80) == demos[1].head(80));  // the flow demonstration places no robot: it takes the nest's
  // 250 s, 0.45 m: at most 250 x 0.12 / 0.9 = 33.3 trips a robot, 666.7 for the swarm.
  CHECK(flow_feature(20, 20, 0.45, 250) == Approx(0.03));
  CHECK(demonstrated_flow_feature(2.0, 0.45) == Approx(0.25));
  const design::RunFeatures of_run(arena, design::FeatureKind::PatchesObstaclesNeighbours, design::FeatureTiming::End);
  exec::Outcome o;
  for (int k = 0; k < 20; ++k) o.final_positions.push_back({0.05 * k - 0.5, 0.3});
  o.trips = {40};
  const Eigen::VectorXd f = of_run(o);
  REQUIRE(f.size() == 81);
  CHECK(f[80] == Approx(0.06));
  CHECK(f.head(80) == map.features(o.final_positions));
  o.trips = {1, 2};
  CHECK_THROWS_AS(of_run(o), std::logic_error);
  // A flow-only arena's features are its flows alone.
  const Arena flows_only = *make_preset("foraging");
  const auto only = design::demonstration_features(flows_only, design::FeatureKind::PatchesObstaclesNeighbours);
  REQUIRE(only.size() == 1);
  CHECK(only[0].size() == 1);
}
