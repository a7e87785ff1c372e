#include <doctest/doctest.h>

#include "core/arena/presets.hpp"
#include "core/control/fsm_config.hpp"
#include "core/control/pfsm_simplify.hpp"
#include "core/exec/simulation_target.hpp"
#include "core/stats/two_sample.hpp"
#include "test_support.hpp"

using namespace sms;

namespace {

std::string simplified(const std::string& text, const control::FloorColours& floor) {
  return write_fsm_config(control::simplify(test::parsed_pfsm(text), floor).pfsm);
}

const control::FloorColours kAllColours{true, true, true};

}  // namespace

TEST_CASE("simplify: states no transition reaches from the initial state go, and the rest are renumbered") {
  // 0 -> 2 -> 0; state 1 (stop) is never entered.
  const std::string text = "--nstates 3 --s0 0 --rwm0 50 --n0 1 --n0x0 1 --c0x0 5 --p0x0 0.5 --s1 1 --n1 1 --n1x0 0 --c1x0 5 --p1x0 1 "
                           "--s2 2 --n2 1 --n2x0 0 --c2x0 5 --p2x0 0.25";
  const auto s = control::simplify(test::parsed_pfsm(text), kAllColours);
  CHECK(write_fsm_config(s.pfsm) == "--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.5 --s1 2 --n1 1 --n1x0 0 --c1x0 5 --p1x0 0.25");
  REQUIRE(s.removed.size() == 1);
  CHECK(s.removed[0].state == 1);
  CHECK(s.removed[0].transition == -1);
  CHECK(s.same_random_draws);  // state 1 read no sensor the others do not
  CHECK(parse_fsm_config(write_fsm_config(s.pfsm)).pfsm);  // valid --fsm-config
  // Pictures name each state as runs number it: the simplified state 1 is the original 2.
  CHECK(s.original_states == std::vector<int>{0, 2});
}

TEST_CASE("simplify: floor conditions for colours the arena never shows go, and grey (the floor between patches) stays") {
  const std::string text = "--nstates 2 --s0 0 --rwm0 50 --n0 3 --n0x0 0 --c0x0 0 --p0x0 0.7 --n0x1 0 --c0x1 1 --p0x1 0.7 "
                           "--n0x2 0 --c0x2 2 --p0x2 0.7 --s1 1";
  CHECK(simplified(text, {false, true, false}) == "--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 1 --p0x0 0.7 --s1 1");
  CHECK(simplified(text, {true, true, false}) ==
        "--nstates 2 --s0 0 --rwm0 50 --n0 2 --n0x0 0 --c0x0 0 --p0x0 0.7 --n0x1 0 --c0x1 1 --p0x1 0.7 --s1 1");
  CHECK(simplified(text, kAllColours) == text);
  // An arena's colours: AAC has a black and a white disc; CFA three black ones; an arena with
  // no patch is grey only.
  const auto aac = control::floor_colours_of(*make_preset("aac"));
  CHECK((aac.black && aac.white && aac.grey));
  const auto cfa = control::floor_colours_of(*make_preset("cfa"));
  CHECK((cfa.black && !cfa.white && cfa.grey));
  const auto plain = control::floor_colours_of(Arena{});
  CHECK((!plain.black && !plain.white && plain.grey));
}

TEST_CASE("simplify: a probability of 0 cannot fire, and neighbour-count conditions are kept whatever their parameters") {
  const std::string text = "--nstates 2 --s0 0 --rwm0 50 --n0 3 --n0x0 0 --c0x0 5 --p0x0 0 --n0x1 0 --c0x1 0 --p0x1 0 "
                           "--n0x2 0 --c0x2 3 --p0x2 1 --w0x2 0 --s1 1";
  const auto s = control::simplify(test::parsed_pfsm(text), kAllColours);
  CHECK(write_fsm_config(s.pfsm) == "--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 3 --p0x0 1 --w0x0 0 --s1 1");
  CHECK(s.removed.size() == 2);
  CHECK_FALSE(s.same_random_draws);  // state 0 shuffles fewer transitions each tick
}

TEST_CASE("simplify: states that only transitions that cannot fire led to go next, and destinations follow the renumbering") {
  // 0 -(black)-> 1 -> 3, 0 -(fixed)-> 2 -> 3 -> 0 : on a grey-only floor state 1 is cut off.
  const std::string text = "--nstates 4 --s0 0 --rwm0 50 --n0 2 --n0x0 0 --c0x0 0 --p0x0 0.9 --n0x1 1 --c0x1 5 --p0x1 0.1 "
                           "--s1 1 --n1 1 --n1x0 2 --c1x0 5 --p1x0 0.5 "
                           "--s2 2 --n2 1 --n2x0 2 --c2x0 5 --p2x0 0.3 "
                           "--s3 3 --n3 1 --n3x0 0 --c3x0 5 --p3x0 0.2";
  const auto s = control::simplify(test::parsed_pfsm(text), {false, true, false});
  CHECK(write_fsm_config(s.pfsm) == "--nstates 3 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.1 "
                                    "--s1 2 --n1 1 --n1x0 1 --c1x0 5 --p1x0 0.3 "
                                    "--s2 3 --n2 1 --n2x0 0 --c2x0 5 --p2x0 0.2");
  REQUIRE(s.removed.size() == 2);
  CHECK(s.removed[0].state == 0);
  CHECK(s.removed[0].transition == 0);
  CHECK(s.removed[1].state == 1);
  CHECK(s.removed[1].transition == -1);
}

TEST_CASE("simplify: a PFSM with nothing to remove comes back as it was") {
  const std::string text = "--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1";
  const auto s = control::simplify(test::parsed_pfsm(text), kAllColours);
  CHECK(write_fsm_config(s.pfsm) == text);
  CHECK(s.removed.empty());
  CHECK(s.same_random_draws);
}

TEST_CASE("simplify: when the random draws are the same, the runs are bit for bit the same") {
  const Arena arena = *make_preset("aac");
  const std::string original = "--nstates 3 --s0 0 --rwm0 20 --n0 1 --n0x0 1 --c0x0 0 --p0x0 0.8 --s1 1 --n1 1 --n1x0 1 --c1x0 5 --p1x0 0.05 "
                               "--s2 0 --rwm2 5 --n2 1 --n2x0 0 --c2x0 5 --p2x0 1";
  const auto s = control::simplify(test::parsed_pfsm(original), arena);
  REQUIRE(s.removed.size() == 1);
  REQUIRE(s.same_random_draws);
  exec::TargetWorker worker(exec::SimulationTarget{arena, arena.mission.objective, sim::settings_for(arena)});
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    const exec::Outcome a = worker.run({exec::ControllerKind::Pfsm, original, seed});
    const exec::Outcome b = worker.run({exec::ControllerKind::Pfsm, write_fsm_config(s.pfsm), seed});
    CHECK(a.score == b.score);
    CHECK(a.final_positions == b.final_positions);
  }
}

TEST_CASE("two samples: identical, alike and different") {
  const std::vector<double> a{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  CHECK(stats::compare_samples(a, a).identical);
  CHECK(stats::compare_samples(a, a).alike());
  std::vector<double> shifted;
  for (double v : a) shifted.push_back(v + 0.5);
  CHECK(stats::compare_samples(a, shifted).alike());
  std::vector<double> far;
  for (double v : a) far.push_back(v + 20);
  const auto c = stats::compare_samples(a, far);
  CHECK_FALSE(c.alike());
  CHECK(c.rank_sum_p < 0.001);
  // All ties: no evidence of a difference, and no division by zero.
  CHECK(stats::rank_sum_p_value({3, 3, 3}, {3, 3}) == 1);
  // A textbook case: U = 0 for 5 against 5 fully separated, exact two-sided p = 0.0079; the normal
  // approximation with continuity correction gives 0.012.
  CHECK(stats::rank_sum_p_value({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10}) == doctest::Approx(0.0122).epsilon(0.02));
}

TEST_CASE("the simplified text a result keeps beside its design: only when something goes, never for weights") {
  const Arena aac = *make_preset("aac");
  const std::string text = "--nstates 3 --s0 0 --rwm0 50 --n0 1 --n0x0 1 --c0x0 5 --p0x0 0.5 --s1 1 --n1 1 --n1x0 0 --c1x0 5 --p1x0 1 "
                           "--s2 2 --n2 1 --n2x0 0 --c2x0 5 --p2x0 0.25";
  CHECK(control::simplified_fsm_config(text, aac) ==
        "--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.5 --s1 2 --n1 1 --n1x0 0 --c1x0 5 --p1x0 0.25");
  CHECK_FALSE(control::simplified_fsm_config("--nstates 1 --s0 0 --rwm0 50", aac));
  CHECK_FALSE(control::simplified_fsm_config("0.5 0.5 0.5", aac));
}
