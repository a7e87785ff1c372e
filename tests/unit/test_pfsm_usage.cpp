#include <doctest/doctest.h>

#include "core/arena/presets.hpp"
#include "core/exec/pfsm_usage_runs.hpp"
#include "test_support.hpp"

using namespace sms;

TEST_CASE("usage: every robot-tick is counted once, in the state that ran it, and transitions alternate as the PFSM goes") {
  Arena arena = *make_preset("aac");
  arena.mission.length_s = 30;
  // Explore until black, stop, go back to exploring with probability 0.05; state 2 is never entered.
  const auto machine = test::parsed_pfsm("--nstates 3 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 1 --n1x0 0 --c1x0 5 --p1x0 0.05 --s2 2");
  const control::PfsmUsage usage = exec::measure_pfsm_usage(arena, machine, 3, 1);
  CHECK(usage.runs == 3);
  CHECK(usage.robot_ticks == 3 * 20 * 300);
  CHECK(usage.ticks_in_state[0] + usage.ticks_in_state[1] + usage.ticks_in_state[2] == usage.robot_ticks);
  CHECK(usage.share(0) + usage.share(1) + usage.share(2) == doctest::Approx(1));
  CHECK(usage.ticks_in_state[2] == 0);
  CHECK(usage.ticks_in_state[1] > 0);  // robots reach the black disc
  // Each robot goes 0 -> 1 -> 0 -> ...: the two transitions' firings differ by at most one per robot and run.
  const auto to_stop = usage.firings[0][0], back = usage.firings[1][0];
  CHECK(to_stop >= back);
  CHECK(to_stop - back <= 3 * 20);
  CHECK(usage.firings_per_run(0, 0) == doctest::Approx(static_cast<double>(to_stop) / 3));
  // The same seeds, the same counts.
  const control::PfsmUsage again = exec::measure_pfsm_usage(arena, machine, 3, 1);
  CHECK(again.ticks_in_state == usage.ticks_in_state);
  CHECK(again.firings == usage.firings);
}

TEST_CASE("usage: sums over runs add up, and a one-state controller spends every tick in it") {
  Arena arena = *make_preset("aac");
  arena.mission.length_s = 10;
  const auto machine = test::parsed_pfsm("--nstates 1 --s0 0 --rwm0 50");
  control::PfsmUsage total = exec::measure_pfsm_usage(arena, machine, 1, 1);
  total.add(exec::measure_pfsm_usage(arena, machine, 1, 2));
  CHECK(total.runs == 2);
  CHECK(total.share(0) == 1);
  CHECK(total.ticks_in_state[0] == 2 * 20 * 100);
}
