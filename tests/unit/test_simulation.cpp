// Placement, motion and whole runs: the properties a design method relies on.
#include <doctest/doctest.h>

#include <thread>

#include "core/arena/arena_queries.hpp"
#include "core/arena/arena_shape.hpp"
#include "core/arena/presets.hpp"
#include "core/control/pfsm.hpp"
#include "core/control/fsm_config.hpp"
#include "core/sim/flush_subnormals.hpp"
#include "core/sim/physics.hpp"
#include "core/sim/placement.hpp"
#include "core/sim/pose_calibration.hpp"
#include "core/stats/two_sample.hpp"
#include "test_support.hpp"
#include "core/sim/run.hpp"

using namespace sms;
using namespace sms::sim;
using doctest::Approx;

namespace {

Arena plain_arena() {
  Arena arena;
  arena.shape = standard_dodecagon();
  return arena;
}

control::PfsmFactory pfsm(const char* text) { return control::PfsmFactory(*parse_fsm_config(text).pfsm); }

void check_no_overlap(const std::vector<Pose>& robots) {
  for (std::size_t i = 0; i < robots.size(); ++i)
    for (std::size_t j = i + 1; j < robots.size(); ++j) CHECK((robots[i].position - robots[j].position).norm() >= 0.07 - 1e-9);
}

}  // namespace

TEST_CASE("placement: within 1.2 m without spawns, uniform in area, no overlap, clear of walls") {
  const Arena arena = plain_arena();
  int inner = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    Rng rng(seed);
    const auto robots = place_robots(arena, 20, rng);
    REQUIRE(robots.size() == 20);
    check_no_overlap(robots);
    for (const Pose& p : robots) {
      CHECK(p.position.norm() <= 1.2);
      CHECK(disc_inside_arena(arena, p.position, 0.035));
      inner += p.position.norm() <= 0.6 ? 1 : 0;
      ++total;
    }
  }
  CHECK(static_cast<double>(inner) / total == Approx(0.25).epsilon(0.2));  // (0.6 / 1.2)^2 of the disc's area
}

TEST_CASE("placement: inside the spawn areas, hand-placed robots kept, an impossible start is an error") {
  Arena arena = plain_arena();
  add_spawn(arena, SpawnArea{0, Quad{{0, 0.8}, 1.3, 0.4, 0}});
  arena.placed_robots.push_back({{-0.5, -0.5}, 90});
  Rng rng(4);
  const auto robots = place_robots(arena, 20, rng);
  CHECK(robots[0].position == Vec2{-0.5, -0.5});
  CHECK(robots[0].heading == Approx(kPi / 2));
  for (std::size_t i = 1; i < robots.size(); ++i) CHECK(contains(arena.spawns[0].area, robots[i].position));
  check_no_overlap(robots);

  Arena tiny = plain_arena();
  add_spawn(tiny, SpawnArea{0, Disk{{0, 0}, 0.2}});
  Rng rng2(1);
  CHECK_THROWS_AS(place_robots(tiny, 20, rng2), PlacementError);
}

TEST_CASE("physics: the wheels' speed, a wall stops a robot, a robot pushes another slowly") {
  const Arena arena = plain_arena();
  const StaticScene scene(arena);
  PhysicsWorld free_world(scene, {{{0, 0}, 0}});
  free_world.set_wheels(0, 0.12, 0.12);
  for (int t = 0; t < 10; ++t) free_world.advance(0.1, 1);
  CHECK(free_world.pose(0).position.x() == Approx(0.12).epsilon(0.01));

  PhysicsWorld spin(scene, {{{0, 0}, 0}});
  spin.set_wheels(0, -0.0265, 0.0265);  // 1 rad/s on the spot
  for (int t = 0; t < 10; ++t) spin.advance(0.1, 1);
  CHECK(spin.pose(0).heading == Approx(1.0).epsilon(0.02));
  CHECK(spin.pose(0).position.norm() < 1e-3);

  PhysicsWorld wall(scene, {{{1.0, 0}, 0}});
  wall.set_wheels(0, 0.12, 0.12);
  for (int t = 0; t < 50; ++t) wall.advance(0.1, 1);
  CHECK(wall.pose(0).position.x() <= 1.226 - 0.035 + 0.002);
  CHECK(wall.pose(0).position.x() >= 1.226 - 0.035 - 0.005);

  PhysicsWorld push(scene, {{{0, 0}, 0}, {{0.1, 0}, 0}});
  push.set_wheels(0, 0.12, 0.12);
  for (int t = 0; t < 50; ++t) push.advance(0.1, 1);
  // Both velocity servos are under their force limit, so the solver meets them halfway.
  CHECK(push.pose(1).position.x() - 0.1 == Approx(0.5 * (0.12 * 5 - 0.03)).epsilon(0.1));
  CHECK(push.pose(1).position.x() - push.pose(0).position.x() >= 0.07 - 0.001);
}

#if defined(__SSE__)
TEST_CASE("physics steps flush subnormal floats and give the caller its floating-point mode back") {
  volatile float tiny = 1e-39f;  // subnormal: below FLT_MIN, about 1.18e-38
  volatile float one = 1;
  // The control bits; the low six are sticky exception flags that any operation may set.
  const auto control_bits = [] { return _mm_getcsr() & ~0x3Fu; };
  const unsigned mode = control_bits();
  CHECK(tiny * one != 0);
  {
    const FlushSubnormals flush;
    CHECK(tiny * one == 0);
    CHECK(1e-20f * 1e-20f * static_cast<float>(one) == 0);
  }
  CHECK(control_bits() == mode);
  CHECK(tiny * one != 0);

  const Arena arena = plain_arena();
  const StaticScene scene(arena);
  PhysicsWorld world(scene, {{{0, 0}, 0}, {{0.1, 0}, 0}});
  world.set_wheels(0, 0.12, 0.12);
  world.advance(0.1, 1);
  CHECK(control_bits() == mode);
}
#endif

TEST_CASE("a run is a pure function of its inputs and seed, on any thread") {
  Arena aac = *make_preset("aac");
  aac.mission.length_s = 20;
  const CompiledArena arena(aac);
  const auto controllers = pfsm("--nstates 2 --s0 4 --att0 3 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.05 --s1 0 --rwm1 10 --n1 1 --n1x0 0 --c1x0 0 --p1x0 0.5");
  auto objective = missions::make_objective("AAC", arena.arena());
  RunSettings settings = settings_for(arena.arena());
  settings.record_trace = true;
  const RunResult a = run(arena, controllers, objective.objective.get(), 42, settings);
  const RunResult b = run(arena, controllers, objective.objective.get(), 42, settings);
  RunResult c;
  std::thread([&] {
    auto own = missions::make_objective("AAC", arena.arena());
    c = run(arena, controllers, own.objective.get(), 42, settings);
  }).join();
  const RunResult other = run(arena, controllers, objective.objective.get(), 43, settings);
  REQUIRE(a.final.size() == 20);
  for (std::size_t i = 0; i < a.final.size(); ++i) {
    CHECK(a.final[i].position == b.final[i].position);
    CHECK(a.final[i].position == c.final[i].position);
    CHECK(a.final[i].heading == c.final[i].heading);
  }
  CHECK(a.score->score == b.score->score);
  CHECK(a.score->score == c.score->score);
  CHECK(a.trace.size() == 200);
  CHECK(a.trace.back().robots[3].position == a.final[3].position);
  bool differs = false;
  for (std::size_t i = 0; i < a.final.size(); ++i) differs |= a.final[i].position != other.final[i].position;
  CHECK(differs);
}

// A pile of 40 robots all pushing at full force into the wall under the light is the worst
// case: Box2D lets it compress. Measured over seeds 1-8, with the uniform and the reference
// start: the closest two robots came to 5.2 cm (7 cm apart when touching), so 2 cm is the bound.
TEST_CASE("robots stay on the floor and apart during a crowded run") {
  Arena aac = *make_preset("aac");
  aac.mission.length_s = 60;
  aac.mission.robots = 40;
  const CompiledArena arena(aac);
  const auto controllers = pfsm("--nstates 1 --s0 2");  // everyone into the wall under the light
  RunSettings settings = settings_for(arena.arena());
  settings.record_trace = true;
  const RunResult r = run(arena, controllers, nullptr, 5, settings);
  CHECK_FALSE(r.score.has_value());
  for (const TraceTick& t : r.trace) {
    for (std::size_t i = 0; i < t.robots.size(); ++i) {
      CHECK(disc_inside_arena(aac, t.robots[i].position, 0.035 - 0.005));
      for (std::size_t j = i + 1; j < t.robots.size(); ++j)
        CHECK((t.robots[i].position - t.robots[j].position).norm() > 0.07 - 0.02);
    }
  }
}

TEST_CASE("the per-tick states of a trace follow the PFSM") {
  Arena aac = *make_preset("aac");
  aac.mission.length_s = 5;
  const CompiledArena arena(aac);
  const auto controllers = pfsm("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 1 --s1 1 --n1 1 --n1x0 0 --c1x0 5 --p1x0 1");
  RunSettings settings = settings_for(arena.arena());
  settings.record_trace = true;
  const RunResult r = run(arena, controllers, nullptr, 1, settings);
  // An entry tick, then a tick that fires the transition: every state drives exactly 2 ticks.
  std::vector<int> states;
  for (const TraceTick& t : r.trace) states.push_back(t.states[0]);
  REQUIRE(states.size() == 50);
  for (std::size_t t = 0; t < states.size(); ++t) CHECK(states[t] == static_cast<int>((t / 2) % 2));
}

TEST_CASE("placement before the obstacles, as the reference SCA: a robot that starts inside one is not pushed out") {
  Arena arena = plain_arena();
  add_obstacle(arena, Obstacle{0, {0, 0}, 1.0, 0, 0.4, 0.2});  // a big block in the middle
  arena.mission.obstacles_after_placement = true;
  int inside = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    for (const Pose& p : place_robots(arena, 20, rng)) inside += distance(footprint(arena.obstacles[0]), p.position) < 0.035 ? 1 : 0;
  }
  CHECK(inside > 0);
  arena.mission.length_s = 3;
  const CompiledArena compiled(arena);
  // Robots that never move stay exactly where they were placed, inside the block or not.
  const RunResult still = run(compiled, pfsm("--nstates 1 --s0 1"), nullptr, 3, settings_for(compiled.arena()));
  REQUIRE(still.final.size() == still.start.size());
  for (std::size_t i = 0; i < still.final.size(); ++i) CHECK((still.final[i].position - still.start[i].position).norm() < 1e-6);
  // A robot that drives leaves the block it started in, and from then on the block stops it.
  Arena block = plain_arena();
  add_obstacle(block, Obstacle{0, {0, 0}, 1.0, 0, 0.2, 0.2});  // 20 cm deep, from y = -0.1 to 0.1
  const StaticScene scene(block);
  PhysicsWorld inside_world(scene, {{{0, 0}, kPi / 2}});  // inside it, facing +y
  inside_world.set_wheels(0, 0.12, 0.12);
  for (int t = 0; t < 30; ++t) inside_world.advance(0.1, 1);
  CHECK(inside_world.pose(0).position.y() == Approx(0.36).epsilon(0.02));  // through the face ahead
  inside_world.set_wheels(0, -0.12, -0.12);
  for (int t = 0; t < 30; ++t) inside_world.advance(0.1, 1);
  CHECK(inside_world.pose(0).position.y() >= 0.1 + 0.035 - 0.003);  // back against it: out of it, it stops the robot
  CHECK(inside_world.pose(0).position.y() <= 0.1 + 0.035 + 0.002);
}

TEST_CASE("a run keeps the swarm's positions at moments spread evenly over it, and runs as without them") {
  Arena aac = *make_preset("aac");
  aac.mission.length_s = 20;
  const CompiledArena arena(aac);
  const auto controllers = pfsm("--nstates 1 --s0 0 --rwm0 20");
  RunSettings settings = settings_for(arena.arena());
  settings.record_trace = true;
  const RunResult plain = run(arena, controllers, nullptr, 7, settings);
  CHECK(plain.earlier_samples.empty());
  settings.position_samples = 4;
  CHECK(earlier_sample_ticks(settings) == std::vector<int>{50, 100, 150});
  const RunResult sampled = run(arena, controllers, nullptr, 7, settings);
  REQUIRE(sampled.earlier_samples.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CAPTURE(k);
    const auto& tick = sampled.trace[50 * (k + 1) - 1];  // the trace's entry k is after tick k + 1
    for (std::size_t i = 0; i < tick.robots.size(); ++i) CHECK(sampled.earlier_samples[k][i] == tick.robots[i].position);
  }
  for (std::size_t i = 0; i < plain.final.size(); ++i) CHECK(sampled.final[i].position == plain.final[i].position);
  // A run shorter than its moments has fewer of them, never one twice.
  settings.ticks = 3;
  settings.position_samples = 10;
  CHECK(earlier_sample_ticks(settings) == std::vector<int>{1, 2});
}

TEST_CASE("reference-grid placement: robots waiting on the creation grid keep the others off it, as in the reference") {
  Arena sca = *make_preset("sca");
  REQUIRE(sca.mission.placement == Placement::ReferenceGrid);
  const auto in_shelter = [](const Pose& p) { return std::abs(p.position.x()) < 0.3 && std::abs(p.position.y()) < 0.075; };
  const auto shelter_counts = [&](const Arena& arena) {
    std::vector<double> counts;
    for (std::uint64_t seed = 1; seed <= 100; ++seed) {
      Rng rng(seed);
      const auto robots = place_robots(arena, 20, rng);
      check_no_overlap(robots);
      counts.push_back(static_cast<double>(std::count_if(robots.begin(), robots.end(), in_shelter)));
    }
    return counts;
  };
  // The reference's start, from its poses (tests/data/calibration/argos-poses.tsv).
  const auto table = parse_pose_table(test::read_file(test::source_dir() / "tests/data/calibration/argos-poses.tsv"));
  REQUIRE_MESSAGE(table.error.empty(), table.error);
  std::vector<double> reference;
  for (const PoseRuns& r : table.runs)
    if (r.mission == "SCA" && r.fsm == "stop")
      for (const auto& [seed, robots] : r.start)
        reference.push_back(static_cast<double>(std::count_if(robots.begin(), robots.end(), [](const Vec2& p) {
          return std::abs(p.x()) < 0.3 && std::abs(p.y()) < 0.075;
        })));
  REQUIRE(reference.size() == 100);
  const auto grid = stats::compare_samples(reference, shelter_counts(sca));
  MESSAGE("robots in SCA's shelter at the start: reference " << grid.a.mean << ", reference-grid " << grid.b.mean);
  CHECK(std::abs(grid.difference) <= 3 * grid.standard_error);
  // Drawn uniformly instead, the shelter starts with its share of the disc: far more.
  sca.mission.placement = Placement::Uniform;
  const auto uniform = stats::compare_samples(reference, shelter_counts(sca));
  MESSAGE("uniform: " << uniform.b.mean);
  CHECK(uniform.difference < -3 * uniform.standard_error);
}
