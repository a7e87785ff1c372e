// The bytes the MPI ranks exchange (studio/cluster/wire): exact round trips, and clear
// errors for messages that do not decode.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "core/arena/flows.hpp"
#include "core/arena/moments.hpp"
#include "core/arena/presets.hpp"
#include "studio/cluster/wire.hpp"
#include "test_support.hpp"

using namespace sms;

TEST_CASE("a target crosses the wire unchanged: a worker's runs equal the sender's bit for bit") {
  for (const char* preset : {"aac", "sca", "homing", "cfa", "foraging", "shift"}) {
    CAPTURE(preset);
    cluster::TargetMessage sent{{*make_preset(preset), "", {}}, 3};
    sent.target.objective = sent.target.arena.mission.objective;
    sent.target.arena.mission.length_s = 8;
    sent.target.settings = sim::settings_for(sent.target.arena);
    sent.target.settings.physics_substeps = 2;
    sent.target.settings.position_samples = 4;
    const cluster::TargetMessage got = cluster::decode_target(cluster::encode(sent));
    CHECK(got.threads == 3);
    CHECK(got.target.objective == sent.target.objective);
    CHECK(got.target.settings.ticks == sent.target.settings.ticks);
    CHECK(got.target.settings.physics_substeps == 2);
    CHECK(got.target.settings.position_samples == 4);
    const exec::Experiment experiment{exec::ControllerKind::Pfsm, "--nstates 2 --s0 0 --rwm0 20 --n0 1 --n0x0 0 --c0x0 2 --p0x0 0.7 --s1 2", 17};
    exec::TargetWorker here(sent.target), there(got.target);
    const exec::Outcome a = here.run(experiment), b = there.run(experiment);
    CHECK(a.score == b.score);
    REQUIRE(a.final_positions.size() == b.final_positions.size());
    for (std::size_t i = 0; i < a.final_positions.size(); ++i) CHECK(a.final_positions[i] == b.final_positions[i]);
    CHECK(a.earlier_positions.size() == 3 * a.final_positions.size());
    CHECK(a.earlier_positions == b.earlier_positions);
    // A run of an arena with a demonstrated flow counts its trips there as here.
    CHECK(a.trips.size() == demonstrated_routes(sent.target.arena).size());
    CHECK(a.trips == b.trips);
    // One with demonstrations at moments keeps the swarm at their ticks there as here.
    CHECK(a.moment_positions.size() == a.final_positions.size() * demonstrated_moment_ticks(sent.target.arena, 10, sent.target.settings.ticks).size());
    CHECK(a.moment_positions == b.moment_positions);
  }
}

TEST_CASE("a robust design's target brings its reality model: a worker's run in a pseudo-reality equals the sender's") {
  cluster::TargetMessage sent{test::short_aac(6), 1};
  sim::RealityModel model = sim::default_reality_model();
  model.spans[static_cast<std::size_t>(sim::RealityParameter::GroundBlur)] = {0.004, 0.009, "a test's"};
  sent.target.reality_model = model;
  const cluster::TargetMessage got = cluster::decode_target(cluster::encode(sent));
  REQUIRE(got.target.reality_model);
  for (int k = 0; k < sim::kRealityParameters; ++k) {
    CHECK(got.target.reality_model->spans[static_cast<std::size_t>(k)].low == model.spans[static_cast<std::size_t>(k)].low);
    CHECK(got.target.reality_model->spans[static_cast<std::size_t>(k)].high == model.spans[static_cast<std::size_t>(k)].high);
  }
  exec::Experiment robust{exec::ControllerKind::Pfsm, "--nstates 1 --s0 0 --rwm0 20", 5, true};
  const cluster::Chunk chunk = cluster::decode_chunk(cluster::encode(cluster::Chunk{0, {robust, {robust.kind, robust.controller, 5}}}));
  CHECK(chunk.experiments[0].in_pseudo_reality);
  CHECK_FALSE(chunk.experiments[1].in_pseudo_reality);
  exec::TargetWorker here(sent.target), there(got.target);
  CHECK(here.run(robust).final_positions == there.run(chunk.experiments[0]).final_positions);
  CHECK_FALSE(cluster::decode_target(cluster::encode(cluster::TargetMessage{test::short_aac(6), 1})).target.reality_model);
}

TEST_CASE("chunks and outcomes round-trip exactly, doubles to the last bit") {
  const cluster::Chunk chunk{40, {{exec::ControllerKind::Pfsm, "--nstates 1 --s0 0 --rwm0 5", 1},
                                  {exec::ControllerKind::Evostick, "0.1 -0.2 0.30000000000000004", 18446744073709551615ull},
                                  {exec::ControllerKind::Pfsm, "", 0}}};
  const cluster::Chunk got = cluster::decode_chunk(cluster::encode(chunk));
  CHECK(got.first == 40);
  REQUIRE(got.experiments.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(got.experiments[i].kind == chunk.experiments[i].kind);
    CHECK(got.experiments[i].controller == chunk.experiments[i].controller);
    CHECK(got.experiments[i].seed == chunk.experiments[i].seed);
  }
  cluster::ChunkOutcomes outcomes{7, {{0.1 + 0.2, {Vec2(1.0 / 3, -0.0), Vec2(1e-300, 5e300)}}, {-7.25, {}}}};
  outcomes.outcomes.push_back({std::numeric_limits<double>::denorm_min(), {Vec2(2, 3)}, {Vec2(-1, 0.5), Vec2(1e-310, 7)}, {3, 0, 2147483647}, {Vec2(0.25, -4), Vec2(5e-324, 1)}});
  const cluster::ChunkOutcomes back = cluster::decode_outcomes(cluster::encode(outcomes));
  CHECK(back.first == 7);
  REQUIRE(back.outcomes.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(std::memcmp(&back.outcomes[i].score, &outcomes.outcomes[i].score, sizeof(double)) == 0);
    CHECK(back.outcomes[i].final_positions == outcomes.outcomes[i].final_positions);
    CHECK(back.outcomes[i].earlier_positions == outcomes.outcomes[i].earlier_positions);
    CHECK(back.outcomes[i].trips == outcomes.outcomes[i].trips);
    CHECK(back.outcomes[i].moment_positions == outcomes.outcomes[i].moment_positions);
  }
  CHECK(std::signbit(back.outcomes[0].final_positions[0].y()));
  const cluster::WorkerFailure failure = cluster::decode_failure(cluster::encode(cluster::WorkerFailure{true, "fsm-config: token 3"}));
  CHECK(failure.invalid_argument);
  CHECK(failure.message == "fsm-config: token 3");
}

TEST_CASE("a message that does not decode is a WireError that says why, never a crash or a huge allocation") {
  const cluster::Bytes good = cluster::encode(cluster::Chunk{0, {{exec::ControllerKind::Pfsm, "--nstates 1 --s0 0", 5}}});
  for (std::size_t cut = 0; cut < good.size(); ++cut) {
    const cluster::Bytes truncated(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(cut));
    CHECK_THROWS_AS(cluster::decode_chunk(truncated), cluster::WireError);
  }
  cluster::Bytes longer = good;
  longer.push_back('x');
  CHECK_THROWS_WITH_AS(cluster::decode_chunk(longer), doctest::Contains("malformed"), cluster::WireError);

  cluster::Bytes other_build = good;
  other_build[0] ^= 0x40;  // the version word
  CHECK_THROWS_WITH_AS(cluster::decode_chunk(other_build), doctest::Contains("different studio builds"), cluster::WireError);

  cluster::Bytes huge_count = good;
  const std::uint64_t count = std::uint64_t{1} << 60;
  std::memcpy(huge_count.data() + 4 + 8, &count, sizeof count);  // after the version and `first`
  CHECK_THROWS_AS(cluster::decode_chunk(huge_count), cluster::WireError);

  CHECK_THROWS_AS(cluster::decode_target(good), cluster::WireError);  // a chunk is no target
}
