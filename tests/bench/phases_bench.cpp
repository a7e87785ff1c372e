// Where a run's time goes: the tick loop of sim::run with a clock around each
// phase -- sensing, controllers, physics (Box2D and reading the poses back), objective -- on
// the controllers irace starts from (uniform points of the Chocolate grammar) and on the
// hand-written ones. The physics share bounds how fast a design can be with this physics:
// even with free sensing, controllers and irace, a B-run design on C cores takes at least
// B x physics / C. The loop is checked against sim::run: same seed, same score, or it stops.
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "tests/bench/calibration_settings.hpp"
#include "core/control/pfsm.hpp"
#include "core/design/chocolate_grammar.hpp"
#include "core/control/fsm_config.hpp"
#include "core/arena/epuck_model.hpp"
#include "core/sim/physics.hpp"
#include "core/sim/run.hpp"
#include "core/sim/sensors.hpp"
#include "tests/bench/baseline_workload.hpp"
#include "tests/bench/hand_written.hpp"

namespace {

using namespace sms;
using Clock = std::chrono::steady_clock;

enum Phase { kSensing, kControl, kPhysics, kObjective, kPhases };
constexpr std::array<const char*, kPhases> kPhaseNames{"sensing", "controllers", "physics", "objective"};

struct PhaseTimes {
  std::array<double, kPhases> ms{};
  double total() const { return ms[kSensing] + ms[kControl] + ms[kPhysics] + ms[kObjective]; }
  void add(const PhaseTimes& o) {
    for (int p = 0; p < kPhases; ++p) ms[p] += o.ms[p];
  }
};

class Stopwatch {
 public:
  double lap_ms() {
    const auto now = Clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  Clock::time_point last_ = Clock::now();
};

void read_poses(const sim::PhysicsWorld& world, sim::SwarmPoses& swarm) {
  for (std::size_t i = 0; i < world.robots(); ++i) {
    const sim::Pose p = world.pose(i);
    swarm.positions[i] = p.position;
    swarm.headings[i] = p.heading;
    swarm.facings[i] = world.facing(i);
  }
}

// sim::run's loop (core/sim/run.cpp) step for step, with the same draws in the same order.
PhaseTimes timed_run(const sim::CompiledArena& arena, const control::ControllerFactory& controllers, std::uint64_t seed,
                     const sim::RunSettings& settings, double& score) {
  auto objective = missions::make_objective("AAC", arena.arena()).objective;
  Rng rng(seed);
  const std::vector<sim::Pose> start = sim::place_robots(arena.arena(), settings.robots, rng);
  sim::PhysicsWorld world(arena.scene(), start);
  std::vector<std::unique_ptr<control::Controller>> robots;
  for (int i = 0; i < settings.robots; ++i) robots.push_back(controllers.make());
  const auto n = static_cast<std::size_t>(settings.robots);
  sim::SwarmPoses swarm{std::vector<Vec2>(n), std::vector<double>(n), std::vector<Vec2>(n)};
  read_poses(world, swarm);
  sim::SwarmSensing sensing(arena);
  std::vector<control::SensorReadings> readings;
  const control::SensorNeeds needs = controllers.needs();
  const double dt = 1.0 / settings.ticks_per_second;
  objective->reset();

  PhaseTimes times;
  Stopwatch watch;
  for (int tick = 0; tick < settings.ticks; ++tick) {
    sensing.sense(swarm, needs, rng, readings);
    times.ms[kSensing] += watch.lap_ms();
    for (std::size_t i = 0; i < n; ++i) {
      const control::WheelSpeeds w = robots[i]->step(readings[i], rng);
      const double right = w.right / 100 * (1 + rng.normal(0, epuck_model::kWheelNoise));
      const double left = w.left / 100 * (1 + rng.normal(0, epuck_model::kWheelNoise));
      world.set_wheels(i, left, right);
    }
    times.ms[kControl] += watch.lap_ms();
    world.advance(dt, settings.physics_substeps);
    read_poses(world, swarm);
    times.ms[kPhysics] += watch.lap_ms();
    objective->observe_tick(swarm.positions);
    times.ms[kObjective] += watch.lap_ms();
  }
  score = objective->finish(swarm.positions).score;
  return times;
}

double reference_score(const sim::CompiledArena& arena, const control::ControllerFactory& controllers, std::uint64_t seed,
                       const sim::RunSettings& settings) {
  auto objective = missions::make_objective("AAC", arena.arena()).objective;
  return sim::run(arena, controllers, objective.get(), seed, settings).score->score;
}

// Mean phase times per run over `seeds` seeds; exits if the loop drifted from sim::run.
PhaseTimes mean_phases(const sim::CompiledArena& arena, const control::PfsmFactory& controllers, int seeds) {
  const sim::RunSettings settings = sim::settings_for(arena.arena());
  PhaseTimes sum;
  for (int s = 1; s <= seeds; ++s) {
    double score = 0;
    sum.add(timed_run(arena, controllers, static_cast<std::uint64_t>(s), settings, score));
    if (score != reference_score(arena, controllers, static_cast<std::uint64_t>(s), settings)) {
      std::fprintf(stderr, "phases_bench: the timed loop no longer matches sim::run (seed %d); update it\n", s);
      std::exit(EXIT_FAILURE);
    }
  }
  for (double& ms : sum.ms) ms /= seeds;
  return sum;
}

void print_row(const char* label, const PhaseTimes& t, double base) {
  std::printf("%-24s %8.2f %8.3f", label, t.total(), t.total() / base);
  for (double ms : t.ms) std::printf(" %10.1f%%", 100 * ms / t.total());
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<bool> quick_flag = bench::quick_option(argc, argv, "phases_bench");
  if (!quick_flag) return 2;
  const bool quick = *quick_flag;
  const int samples = quick ? 10 : 40;
  const int seeds = quick ? 2 : 3;
  const sim::CompiledArena arena(bench::calibration_arena("aac"));
  const double base = bench::baseline_ms();
  std::printf("baseline workload: %.1f ms (the unit of the ratios below)\n\n", base);
  std::printf("AAC, 20 robots, 120 s, one core; mean per run over %d seeds; shares of the run's time\n", seeds);
  std::printf("%-24s %8s %8s", "controller", "ms/run", "ratio");
  for (const char* name : kPhaseNames) std::printf(" %11s", name);
  std::printf("\n");
  for (const bench::HandWritten& c : bench::kHandWritten)
    print_row(c.label, mean_phases(arena, control::PfsmFactory(*parse_fsm_config(c.fsm).pfsm), seeds), base);

  Rng sampler(7);
  PhaseTimes uniform;
  for (int k = 0; k < samples; ++k) {
    const design::Configuration point = design::uniform_configuration(design::chocolate_space(), sampler);
    uniform.add(mean_phases(arena, control::PfsmFactory(design::to_pfsm(point)), seeds));
  }
  for (double& ms : uniform.ms) ms /= samples;
  const std::string label = std::to_string(samples) + " uniform PFSMs";
  print_row(label.c_str(), uniform, base);

  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const double physics_s = uniform.ms[kPhysics] / 1000;
  std::printf("\nWith this physics, on %u cores, even if sensing, controllers and the optimiser cost nothing:\n", cores);
  std::printf("  a 10,000-run design (the goal: 60 s) takes at least %.0f s\n", 10'000 * physics_s / cores);
  constexpr double kThesisRunLength = 180.0 / 120.0;  // the presets' 180-s runs against these 120-s ones
  std::printf("  the thesis's protocol for one design, 50 x 10,000 runs of 180 s (the goal: 1,800 s),\n"
              "  takes at least %.0f s\n", 500'000 * physics_s * kThesisRunLength / cores);
  return EXIT_SUCCESS;
}
