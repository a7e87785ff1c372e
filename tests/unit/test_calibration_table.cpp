#include <doctest/doctest.h>

#include "core/sim/calibration.hpp"
#include "test_support.hpp"

using namespace sms;
using namespace sms::sim;

TEST_CASE("the reference calibration table is read row by row") {
  const auto table = parse_calibration_table(test::read_file(test::source_dir() / "tests/data/calibration/argos-reference.tsv"));
  REQUIRE(table.error.empty());
  REQUIRE(table.rows.size() == 12);
  CHECK(table.rows[0].mission == "AAC");
  CHECK(table.rows[0].controller == "explore");
  CHECK(table.rows[0].fsm_config == "--nstates 1 --s0 0 --rwm0 50");
  CHECK(table.rows[0].length_s == 120);
  CHECK(table.rows[0].reference.mean == doctest::Approx(1466.27));
  CHECK(table.rows[11].mission == "SCA");
}

TEST_CASE("a malformed calibration table names the line") {
  CHECK(parse_calibration_table("a\tb\n").error.find("line 1") == 0);
  const std::string header = "mission\tcontroller\tfsm_config\trobots\tlength_s\tseeds\tmean\tsd\tmedian\tmin\tmax\n";
  CHECK(parse_calibration_table(header + "AAC\tx\t--nstates 1 --s0 1\t20\t120\t30\t1\t2\t3\n").error.find("line 2: 9 columns") == 0);
  CHECK(parse_calibration_table(header + "AAC\tx\t--nstates 1 --s0 1\t20\tlong\t30\t1\t2\t3\t4\t5\n").error.find("line 2:") == 0);
  CHECK(parse_calibration_table(header).error == "the table has no rows");
}

TEST_CASE("ranking disagreements count only clear reference gaps") {
  CalibrationResult a, b, c;
  a.row.mission = b.row.mission = c.row.mission = "AAC";
  a.row.reference = {30, 1000, 100};
  b.row.reference = {30, 2000, 100};
  c.row.reference = {30, 1010, 100};  // within noise of a
  a.ours = {30, 1200, 100};
  b.ours = {30, 1100, 100};  // reversed against a: a clear gap in the reference
  c.ours = {30, 900, 100};   // reversed against a, but the reference gap is noise
  const auto reversed = ranking_disagreements({a, b, c});
  REQUIRE(reversed.size() == 1);
  CHECK(reversed[0] == std::pair<std::size_t, std::size_t>{0, 1});
}
