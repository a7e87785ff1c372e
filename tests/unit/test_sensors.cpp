// The simulated sensors against values worked out by hand from the reference model.
#include <doctest/doctest.h>

#include <cmath>

#include "core/arena/arena.hpp"
#include "core/arena/arena_shape.hpp"
#include "core/sim/compiled_arena.hpp"
#include "core/arena/epuck_model.hpp"
#include "core/sim/sensors.hpp"

using namespace sms;
using namespace sms::sim;
using doctest::Approx;

namespace {

constexpr double kNoise = epuck_model::kSensorNoise + 1e-12;

Arena plain_arena() {
  Arena arena;
  arena.shape = standard_dodecagon();
  return arena;
}

SwarmPoses poses(std::vector<std::pair<Vec2, double>> list) {
  SwarmPoses s;
  for (const auto& [p, h] : list) {
    s.positions.push_back(p);
    s.headings.push_back(h);
    s.facings.push_back(unit_vector(h));
  }
  return s;
}

std::vector<control::SensorReadings> sense_once(const CompiledArena& arena, const SwarmPoses& swarm, std::uint64_t seed = 1) {
  SwarmSensing sensing(arena);
  Rng rng(seed);
  std::vector<control::SensorReadings> out;
  sensing.sense(swarm, {}, rng, out);
  return out;
}

}  // namespace

TEST_CASE("proximity: a wall ahead reads the reference curve at the ray's distance") {
  const CompiledArena arena(plain_arena());
  const double wall_face = 1.231 - 0.005;
  const double x = wall_face - 0.036 - 0.02;  // the ring is 2 cm from the wall straight ahead
  const auto r = sense_once(arena, poses({{{x, 0}, 0}}))[0];
  // Rays 0 and 7 point 11.25 degrees left and 33.75 degrees right of ahead.
  for (std::size_t k : {0u, 7u}) {
    const double angle = epuck_model::kProximityRayAngles[k];
    const double origin_x = x + 0.036 * std::cos(angle);
    const double along_ray = (wall_face - origin_x) / std::cos(angle);
    CHECK(std::abs(r.proximity[k] - epuck_model::proximity_curve(along_ray)) <= kNoise);
  }
  CHECK(r.proximity[0] > r.proximity[7]);
  for (std::size_t k = 2; k <= 5; ++k) CHECK(r.proximity[k] <= kNoise);  // nothing behind or beside
}

TEST_CASE("proximity: nothing in range reads only noise, another robot ahead reads high") {
  const CompiledArena arena(plain_arena());
  const auto alone = sense_once(arena, poses({{{0, 0}, 0.3}}))[0];
  for (double v : alone.proximity) CHECK(v <= kNoise);
  const auto pair = sense_once(arena, poses({{{0, 0}, 0}, {{0.08, 0}, kPi}}));
  CHECK(pair[0].proximity[0] > 0.3);  // the ray 11.25 degrees left grazes it
  CHECK(pair[0].proximity[4] <= kNoise);
  CHECK(pair[1].proximity[0] > 0.3);  // it sees the first one too
}

TEST_CASE("light: exp(-2 d) spread over the sensors within 90 degrees, blocked by a tall obstacle") {
  Arena a = plain_arena();
  add_light(a, Light{0, {1.0, 0}, 0.4, 1.0});
  const CompiledArena arena(a);
  const auto r = sense_once(arena, poses({{{0, 0}, 0}}))[0];
  const double rise = 0.4 - epuck_model::kLightSensorHeight;
  const double base = std::exp(-2 * std::sqrt(1 + rise * rise));
  const double off0 = epuck_model::kReportedAngles[0];
  CHECK(std::abs(r.light[0] - base * (1 - 2 * off0 / kPi)) <= kNoise);
  CHECK(std::abs(r.light[7] - base * (1 - 2 * (2 * kPi - epuck_model::kReportedAngles[7]) / kPi)) <= kNoise);
  CHECK(r.light[3] <= kNoise);  // 150 degrees away

  Arena tall = a;
  add_obstacle(tall, Obstacle{0, {0.5, 0}, 0.3, 90, 0.01, 0.5});
  const CompiledArena blocked(tall);
  const auto shaded = sense_once(blocked, poses({{{0, 0}, 0}}))[0];
  for (double v : shaded.light) CHECK(v <= kNoise);

  Arena low = a;
  add_obstacle(low, Obstacle{0, {0.5, 0}, 0.3, 90, 0.01, 0.05});  // the ray passes 21 cm above it
  const CompiledArena over(low);
  CHECK(sense_once(over, poses({{{0, 0}, 0}}))[0].light[0] > base * 0.5);
}

TEST_CASE("light: the reference arena's light outside the walls is seen from the middle, not from behind the wall") {
  Arena a = plain_arena();
  add_light(a, Light{0, {0, -1.5}, 0.4, 3.0});
  const CompiledArena arena(a);
  const auto middle = sense_once(arena, poses({{{0, 0}, -kPi / 2}}))[0];
  CHECK(middle.light[0] > 0.2);
  const auto hugging = sense_once(arena, poses({{{0, -1.19}, -kPi / 2}}))[0];  // 3.6 cm from the wall
  for (double v : hugging.light) CHECK(v <= kNoise);
}

TEST_CASE("ground: black 0, grey 127/255, white 1, read 3 cm ahead of the centre") {
  Arena a = plain_arena();
  add_patch(a, FloorPatch{0, Disk{{0.5, 0}, 0.4}, FloorColor::Black});
  add_patch(a, FloorPatch{0, Quad{{-0.5, 0}, 0.4, 0.4, 0}, FloorColor::White});
  const CompiledArena arena(a);
  const auto r = sense_once(arena, poses({{{0.5, 0}, 0}, {{-0.5, 0}, 0}, {{0, 0.8}, 0}, {{0.28, 0}, 0}}));
  for (double v : r[0].ground) CHECK(v <= kNoise);
  for (double v : r[1].ground) CHECK(v >= 1 - kNoise);
  for (double v : r[2].ground) CHECK(std::abs(v - 127.0 / 255) <= kNoise);
  for (double v : r[3].ground) CHECK(v <= kNoise);  // centre on grey, sensors on the disc's edge
}

TEST_CASE("range and bearing: 15% of messages arrive, range in cm minus 7, bearing in the receiver's frame") {
  const CompiledArena arena(plain_arena());
  const auto swarm = poses({{{0, 0}, 0}, {{0, 0.5}, kPi}});
  SwarmSensing sensing(arena);
  Rng rng(7);
  std::vector<control::SensorReadings> out;
  int received = 0;
  const int ticks = 4000;
  for (int t = 0; t < ticks; ++t) {
    sensing.sense(swarm, {}, rng, out);
    for (const auto& m : out[0].messages) {
      ++received;
      CHECK(m.sender == 2);
      CHECK(m.range_cm == Approx(43));
      CHECK(std::atan2(m.direction.y(), m.direction.x()) == Approx(kPi / 2));
    }
    for (const auto& m : out[1].messages) CHECK(std::atan2(m.direction.y(), m.direction.x()) == Approx(kPi / 2));  // facing down, the other is on its left
  }
  CHECK(static_cast<double>(received) / ticks == Approx(0.15).epsilon(0.15));
}

TEST_CASE("range and bearing: nothing beyond 0.7 m or through a robot, a wall or an obstacle") {
  Arena with_obstacle = plain_arena();
  add_obstacle(with_obstacle, Obstacle{0, {0.25, 0.3}, 0.2, 90, 0.01, 0.08});
  const CompiledArena open(plain_arena()), walled(with_obstacle);
  const auto far = poses({{{0, 0}, 0}, {{0.71, 0}, 0}});
  const auto shadowed = poses({{{0, 0}, 0}, {{0.6, 0}, 0}, {{0.3, 0.01}, 0}});
  const auto behind_obstacle = poses({{{0, 0.3}, 0}, {{0.5, 0.3}, 0}});
  SwarmSensing a(open), b(walled);
  Rng rng(3);
  std::vector<control::SensorReadings> out;
  for (int t = 0; t < 300; ++t) {
    a.sense(far, {}, rng, out);
    CHECK(out[0].messages.empty());
    a.sense(shadowed, {}, rng, out);
    for (const auto& m : out[0].messages) CHECK(m.sender != 2);
    b.sense(behind_obstacle, {}, rng, out);
    CHECK(out[0].messages.empty());
  }
}

TEST_CASE("range and bearing: a robot in the way blocks wherever it comes in the swarm, small or large") {
  const CompiledArena arena(plain_arena());
  for (std::size_t robots : {3u, 4u, 60u}) {
    for (std::size_t shadow = 2; shadow < robots; shadow += robots > 4 ? 7 : 1) {
      CAPTURE(robots);
      CAPTURE(shadow);
      // Robots 0 and 1 are 0.6 m apart; the shadow stands between them or, for the check that
      // messages do pass, beside the line; the others stand far below it.
      std::vector<std::pair<Vec2, double>> list{{{0, 0}, 0}, {{0.6, 0}, 0}};
      for (std::size_t k = 2; k < robots; ++k) list.push_back({{-0.9 + 0.06 * static_cast<double>(k % 30), -0.6 - 0.1 * static_cast<double>(k / 30)}, 0});
      for (bool in_the_way : {true, false}) {
        list[shadow].first = in_the_way ? Vec2{0.3, 0.01} : Vec2{0.3, 0.2};
        const auto swarm = poses(list);
        SwarmSensing sensing(arena);
        Rng rng(5);
        std::vector<control::SensorReadings> out;
        int between = 0;
        for (int t = 0; t < 200; ++t) {
          sensing.sense(swarm, {}, rng, out);
          for (const auto& m : out[0].messages) between += m.sender == 2;
          for (const auto& m : out[1].messages) between += m.sender == 1;
        }
        if (in_the_way)
          CHECK(between == 0);
        else
          CHECK(between > 20);
      }
    }
  }
}

TEST_CASE("skipped sensors read zero and draw nothing") {
  Arena a = plain_arena();
  add_light(a, Light{0, {0.5, 0}, 0.4, 1.0});
  const CompiledArena arena(a);
  SwarmSensing sensing(arena);
  Rng rng(1);
  std::vector<control::SensorReadings> out;
  sensing.sense(poses({{{0, 0}, 0}, {{0.2, 0}, 0}}), {false, false, false}, rng, out);
  for (double v : out[0].light) CHECK(v == 0);
  for (double v : out[0].ground) CHECK(v == 0);
  CHECK(out[0].messages.empty());
}

TEST_CASE("wrap_angle keeps angles above -pi and up to pi") {
  CHECK(wrap_angle(3 * kPi) == Approx(kPi));
  CHECK(wrap_angle(-kPi) == Approx(kPi));
  CHECK(wrap_angle(-0.5) == Approx(-0.5));
  CHECK(wrap_angle(7) == Approx(7 - 2 * kPi));
}
