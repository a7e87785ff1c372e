// Simulator benchmark: milliseconds per AAC run of 120 s on one core, runs per
// second on all cores, and the scaling with the robot count. Every figure is also given as a
// ratio to a fixed baseline workload timed in the same process, since the machines are shared
// and noisy: compare ratios between commits, not milliseconds.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "tests/bench/calibration_settings.hpp"
#include "tests/bench/baseline_workload.hpp"
#include "tests/bench/hand_written.hpp"
#include "core/control/pfsm.hpp"
#include "core/control/fsm_config.hpp"
#include "core/arena/presets.hpp"
#include "core/sim/run.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace sms;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }


control::PfsmFactory factory(const char* fsm) { return control::PfsmFactory(*parse_fsm_config(fsm).pfsm); }

// Median milliseconds per run over `runs` seeds, scored on the arena's objective.
double ms_per_run(const sim::CompiledArena& arena, const control::PfsmFactory& controllers, int robots, int runs) {
  auto objective = missions::make_objective(arena.arena().mission.objective, arena.arena());
  sim::RunSettings settings = sim::settings_for(arena.arena());
  settings.robots = robots;
  std::vector<double> times;
  for (int seed = 1; seed <= runs; ++seed) {
    const auto start = Clock::now();
    sim::run(arena, controllers, objective.objective.get(), static_cast<std::uint64_t>(seed), settings);
    times.push_back(seconds_since(start) * 1000);
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

double runs_per_second_all_cores(const sim::CompiledArena& arena, const control::PfsmFactory& controllers, int runs_per_thread) {
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  const auto start = Clock::now();
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      auto objective = missions::make_objective("AAC", arena.arena());
      const sim::RunSettings settings = sim::settings_for(arena.arena());
      for (int k = 0; k < runs_per_thread; ++k)
        sim::run(arena, controllers, objective.objective.get(), 1000 * t + static_cast<std::uint64_t>(k), settings);
    });
  }
  for (auto& thread : pool) thread.join();
  return threads * runs_per_thread / seconds_since(start);
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<bool> quick_flag = bench::quick_option(argc, argv, "sim_bench");
  if (!quick_flag) return 2;
  const bool quick = *quick_flag;
  const int runs = quick ? 5 : 30;
  const sim::CompiledArena arena(bench::calibration_arena("aac"));

  const double base = bench::baseline_ms();
  std::printf("baseline workload: %.1f ms (the unit of the ratios below)\n\n", base);
  std::printf("AAC, 20 robots, 120 s (1200 ticks), one core, median of %d runs\n", runs);
  std::printf("%-26s %10s %10s\n", "controller", "ms/run", "ratio");
  for (const bench::HandWritten& c : bench::kHandWritten) {
    const double ms = ms_per_run(arena, factory(c.fsm), 20, runs);
    std::printf("%-26s %10.2f %10.3f\n", c.label, ms, ms / base);
  }

  const auto explore = factory(bench::kHandWritten[0].fsm);
  std::printf("\nall %u cores, explore: %.0f runs/s\n", std::max(1u, std::thread::hardware_concurrency()),
              runs_per_second_all_cores(arena, explore, quick ? 5 : 20));

  std::printf("\nscaling with the robot count (explore, one core)\n%-8s %10s %10s %14s\n", "robots", "ms/run", "ratio",
              "ms/robot/run");
  for (int robots : {5, 10, 20, 40, 80}) {
    const double ms = ms_per_run(arena, explore, robots, quick ? 3 : 10);
    std::printf("%-8d %10.2f %10.3f %14.3f\n", robots, ms, ms / base, ms / robots);
  }

  // Foraging's 250-s run (its objective's items, its flow's trips counted every tick) against
  // AAC's 180-s run, each preset at its own length.
  const sim::CompiledArena aac(*make_preset("aac")), foraging(*make_preset("foraging"));
  const double aac_ms = ms_per_run(aac, explore, 20, runs), foraging_ms = ms_per_run(foraging, explore, 20, runs);
  std::printf("\npresets at their own length (explore, one core, median of %d runs)\n%-22s %10s %10s %16s\n", runs, "mission", "ms/run",
              "ratio", "per tick vs AAC");
  std::printf("%-22s %10.2f %10.3f %16.3f\n", "AAC, 180 s", aac_ms, aac_ms / base, 1.0);
  std::printf("%-22s %10.2f %10.3f %16.3f\n", "Foraging, 250 s", foraging_ms, foraging_ms / base, (foraging_ms / 2500) / (aac_ms / 1800));
  return EXIT_SUCCESS;
}
