// Random mutations of valid inputs must give errors or valid results -- never a crash, a hang
// or an arena that does not survive its own round trip.
#include <doctest/doctest.h>

#include "core/arena/presets.hpp"
#include "core/arena/validation.hpp"
#include "core/formats/arena_argos.hpp"
#include "core/formats/arena_json.hpp"
#include "core/control/fsm_config.hpp"
#include "core/random/rng.hpp"
#include "test_support.hpp"
#include "tests/support/mutate_text.hpp"

using namespace sms;

namespace {

const char* const kReplacements[] = {"-1", "0", "1e308", "-1e308", "1e400", "-2e999", "1e-320", "\"x\"", "null", "[]", "{}", "true",
                                     "99999999999999999999", "-0", "3.5", "\"black\"", "NaN", "\"", "<", ">", "&amp;", ","};

std::string mutate(const std::string& text, Rng& rng) { return test::mutate_text(text, rng, kReplacements, "{}[],:\"<>/=-.0123456789e"); }

void check_json_mutant(const std::string& text) {
  const ArenaReadResult r = read_arena_json(text);
  REQUIRE(r.arena.has_value() != has_errors(r.problems));
  if (!r.arena) return;
  validate(*r.arena);
  const ArenaReadResult again = read_arena_json(write_arena_json(*r.arena));
  REQUIRE(again.arena);
  CHECK(*again.arena == *r.arena);
}

void check_argos_mutant(const std::string& text) {
  const ArgosReadResult r = read_arena_argos(text);
  REQUIRE(r.arena.has_value() != has_errors(r.problems));
  if (!r.arena) return;
  if (has_errors(validate(*r.arena))) return;
  const ArgosReadResult again = read_arena_argos(write_arena_argos(*r.arena));
  REQUIRE(again.arena);
  CHECK(*again.arena == *r.arena);
}

}  // namespace

TEST_CASE("mutated JSON arenas never crash the reader") {
  Rng rng(2024);
  for (const char* key : {"aac", "sac", "homing"}) {
    const std::string text = write_arena_json(*make_preset(key));
    for (int i = 0; i < 150; ++i) check_json_mutant(mutate(text, rng));
  }
}

TEST_CASE("mutated .argos files never crash the importer") {
  Rng rng(2025);
  for (const char* key : {"aac", "sca", "cfa"}) {
    const std::string text = write_arena_argos(*make_preset(key));
    for (int i = 0; i < 150; ++i) check_argos_mutant(mutate(text, rng));
  }
  const std::string foreign = test::read_file(test::source_dir() / "tests/data/argos/rectangle_with_extras.argos");
  for (int i = 0; i < 100; ++i) check_argos_mutant(mutate(foreign, rng));
}

TEST_CASE("mutated fsm-config strings are accepted only when they round-trip") {
  Rng rng(2026);
  const std::string base =
      "--nstates 4 --s0 4 --att0 3.81 --n0 2 --n0x0 2 --c0x0 5 --p0x0 0.25 --n0x1 0 --c0x1 2 --p0x1 0.73 --s1 3 --n1 1 "
      "--n1x0 1 --c1x0 1 --p1x0 0.1 --s2 5 --rep2 1.05 --n2 1 --n2x0 0 --c2x0 0 --p2x0 0.5 --s3 1 --n3 1 --n3x0 2 "
      "--c3x0 3 --p3x0 10 --w3x0 19.99";
  int accepted = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto r = parse_fsm_config(mutate(base, rng));
    REQUIRE(r.pfsm.has_value() != r.error.has_value());
    if (!r.pfsm) continue;
    ++accepted;
    const auto again = parse_fsm_config(write_fsm_config(*r.pfsm));
    REQUIRE(again.pfsm);
    CHECK(*again.pfsm == *r.pfsm);
  }
  CHECK(accepted < 1000);  // the mutations do break most strings
}
