#include <doctest/doctest.h>

#include "core/control/fsm_config.hpp"
#include "core/random/rng.hpp"

using namespace sms;
using namespace sms::control;

namespace {

FsmConfigError error_of(const std::string& text) {
  const auto r = parse_fsm_config(text);
  REQUIRE_MESSAGE(r.error, "accepted: " << text);
  CHECK_FALSE(r.pfsm);
  return *r.error;
}

}  // namespace

TEST_CASE("the calibration controllers parse and write back unchanged") {
  for (const char* text : {
           "--nstates 1 --s0 0 --rwm0 50",
           "--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1",
           "--nstates 1 --s0 2",
           "--nstates 1 --s0 4 --att0 3",
           "--nstates 1 --s0 5 --rep0 3",
           "--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 4 --p0x0 3 --w0x0 5 --s1 0 --rwm1 20 --n1 1 --n1x0 0 --c1x0 3 "
           "--p1x0 2 --w1x0 10",
           "--nstates 4 --s0 4 --att0 3.81 --n0 2 --n0x0 2 --c0x0 5 --p0x0 0.25 --n0x1 0 --c0x1 2 --p0x1 0.73 --s1 3 --n1 1 "
           "--n1x0 1 --c1x0 1 --p1x0 0.1 --s2 5 --rep2 1.05 --n2 1 --n2x0 0 --c2x0 0 --p2x0 0.5 --s3 1 --n3 1 --n3x0 2 "
           "--c3x0 3 --p3x0 10 --w3x0 19.99",
       }) {
    const auto r = parse_fsm_config(text);
    REQUIRE_MESSAGE(r.pfsm, text << ": " << (r.error ? describe(*r.error) : ""));
    CHECK(write_fsm_config(*r.pfsm) == text);
  }
}

TEST_CASE("the spec's example, parsed field by field") {
  const auto r = parse_fsm_config(
      "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1.0 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 "
      "--n1x1 0 --c1x1 1 --p1x1 1");
  REQUIRE(r.pfsm);
  const PfsmDescription& p = *r.pfsm;
  REQUIRE(p.states.size() == 2);
  CHECK(p.states[0].behaviour == Behaviour::Attraction);
  CHECK(p.states[0].parameter == 5.0);
  REQUIRE(p.states[0].transitions.size() == 1);
  CHECK(destination_state(0, p.states[0].transitions[0].destination_index) == 1);
  CHECK(p.states[0].transitions[0].condition == Condition::BlackFloor);
  CHECK(p.states[0].transitions[0].p == 1.0);
  CHECK(p.states[1].behaviour == Behaviour::Stop);
  CHECK_FALSE(p.states[1].parameter);
  REQUIRE(p.states[1].transitions.size() == 2);
  CHECK(destination_state(1, p.states[1].transitions[1].destination_index) == 0);
  CHECK(p.states[1].transitions[0].condition == Condition::FixedProbability);
  CHECK(p.states[1].transitions[0].p == 0.25);
  CHECK(p.states[1].transitions[1].condition == Condition::GreyFloor);
  // Whitespace is free and "1.0" is written "1".
  CHECK(parse_fsm_config("  --nstates 1\t--s0   1 \n").pfsm);
}

TEST_CASE("destination indices skip the state itself") {
  CHECK(destination_state(0, 0) == 1);
  CHECK(destination_state(1, 0) == 0);
  CHECK(destination_state(1, 1) == 2);
  CHECK(destination_state(3, 2) == 2);
  CHECK(destination_state(2, 2) == 3);
}

TEST_CASE("malformed strings are rejected with the offending token") {
  CHECK(error_of("").message.find("empty") != std::string::npos);
  CHECK(error_of("--s0 1").token == "--s0");
  CHECK(error_of("--nstates 5 --s0 1").token == "5");
  CHECK(error_of("--nstates two").token == "two");
  CHECK(error_of("--nstates 1 --s0 7").token == "7");
  CHECK(error_of("--nstates 1 --s0").token == "--s0");  // no value
  CHECK(error_of("--nstates 1 --s0 1 --foo 3").token == "--foo");
  CHECK(error_of("--nstates 1 --s0 1 --s0 1").token == "--s0");
  CHECK(error_of("--nstates 1 --s1 1").token == "--s1");
  // Found by libFuzzer: a transition field without its transition number, before any --nXxY.
  CHECK(error_of("--nstates 4 --s0 3 --n0 3 --wx0").token == "--wx0");
  CHECK(error_of("--nstates 1 --s0 1 --nstates 1").token == "--nstates");
  CHECK(error_of("--nstates 1 --s0 0").message.find("needs --rwm0") != std::string::npos);
  CHECK(error_of("--nstates 1 --s0 0 --rwm0 0").token == "0");
  CHECK(error_of("--nstates 1 --s0 0 --rwm0 12.5").token == "12.5");
  CHECK(error_of("--nstates 1 --s0 1 --rwm0 5").token == "--rwm0");
  CHECK(error_of("--nstates 1 --s0 4 --att0 6").token == "6");
  CHECK(error_of("--nstates 1 --s0 5 --rep0 2 --rep0 3").token == "--rep0");
  // The reference would silently drop a token standing in another state's block.
  const auto misplaced = error_of("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 1 --s1 0 --rwm1 5 --rwm0 9");
  CHECK(misplaced.token == "--rwm0");
  CHECK(misplaced.message.find("misplaced") != std::string::npos);
  CHECK(error_of("--nstates 1 --s0 1 --n0 1").token == "--n0");  // one state: nowhere to go
  CHECK(error_of("--nstates 2 --s0 1 --n0 1 --n0x0 1 --c0x0 5 --p0x0 0.5 --s1 1").token == "1");  // destination > N-2
  CHECK(error_of("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 1.5 --s1 1").token == "1.5");
  CHECK(error_of("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 3 --p0x0 0.5 --w0x0 1 --s1 1").token == "0.5");  // xi
  CHECK(error_of("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.5 --w0x0 2 --s1 1").token == "--w0x0");
  CHECK(error_of("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 3 --p0x0 2 --s1 1").message.find("--w0x0") != std::string::npos);
  CHECK(error_of("--nstates 2 --s0 1 --n0 1 --n0x0 0 --p0x0 0.5 --s1 1").message.find("--c0x0") != std::string::npos);
  CHECK(error_of("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --s1 1").message.find("--p0x0") != std::string::npos);
  CHECK(error_of("--nstates 2 --s0 1 --n0 2 --n0x0 0 --c0x0 5 --p0x0 0.5 --s1 1").message.find("declares 2") != std::string::npos);
  CHECK(error_of("--nstates 2 --s0 1 --n0x0 0 --c0x0 5 --p0x0 0.5 --s1 1").token == "--n0x0");
  CHECK(error_of("--nstates 2 --s0 1 --n0 1 --n0x1 0 --s1 1").token == "--n0x1");
  CHECK(error_of("--nstates 2 --s0 1 --n0 1 --c0x0 5 --n0x0 0 --p0x0 0.5 --s1 1").token == "--c0x0");
  CHECK(error_of("--nstates 2 --s0 1").message.find("1 states are described") != std::string::npos);
  CHECK(error_of("--nstates 1 --s0 1 --c0x0 5").token == "--c0x0");
  CHECK(error_of("--nstates 1 --s0 1 extra").token == "extra");
  CHECK(describe(error_of("--nstates 1 --s0 9")).find("token 4 '9'") != std::string::npos);
}

TEST_CASE("random machines of the Chocolate grammar round-trip") {
  Rng rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    PfsmDescription p;
    const int n = 1 + static_cast<int>(rng.below(4));
    for (int i = 0; i < n; ++i) {
      StateDescription s;
      s.behaviour = static_cast<Behaviour>(rng.below(6));
      if (s.behaviour == Behaviour::Exploration) s.parameter = 1 + static_cast<double>(rng.below(100));
      if (s.behaviour == Behaviour::Attraction || s.behaviour == Behaviour::Repulsion)
        s.parameter = std::round(rng.uniform(1, 5) * 100) / 100;
      if (n > 1) {
        const int k = 1 + static_cast<int>(rng.below(4));
        for (int j = 0; j < k; ++j) {
          TransitionDescription t;
          t.destination_index = static_cast<int>(rng.below(static_cast<std::uint64_t>(n - 1)));
          t.condition = static_cast<Condition>(rng.below(6));
          if (uses_neighbour_count(t.condition)) {
            t.p = 1 + static_cast<double>(rng.below(10));
            t.w = std::round(rng.uniform(0, 20) * 100) / 100;
          } else {
            t.p = std::round(rng.uniform(0, 1) * 100) / 100;
          }
          s.transitions.push_back(t);
        }
      }
      p.states.push_back(s);
    }
    const std::string text = write_fsm_config(p);
    const auto back = parse_fsm_config(text);
    REQUIRE_MESSAGE(back.pfsm, text << ": " << describe(*back.error));
    CHECK(*back.pfsm == p);
    CHECK(write_fsm_config(*back.pfsm) == text);
  }
}
