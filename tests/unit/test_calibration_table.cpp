#include <doctest/doctest.h>

#include "core/sim/calibration.hpp"
#include "core/sim/pose_calibration.hpp"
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

TEST_CASE("the reference's poses are read run by run, and a malformed table names the line") {
  const auto table = parse_pose_table(test::read_file(test::source_dir() / "tests/data/calibration/argos-poses.tsv"));
  REQUIRE_MESSAGE(table.error.empty(), table.error);
  REQUIRE(table.runs.size() == 8);  // AAC and SCA, four controllers each
  for (const PoseRuns& r : table.runs) {
    CAPTURE(r.mission + "/" + r.fsm);
    CHECK(!pose_table_controller(r.fsm).empty());
    REQUIRE(r.start.size() == 100);
    CHECK(r.start.begin()->second.size() == 20);
    if (r.fsm == "stop") CHECK(r.start == r.final);  // a robot that never moves ends where it started
  }
  const std::string header = "mission\tfsm\tseed\trobot\tx0\ty0\tyaw0\tx\ty\tyaw\tscore\n";
  CHECK(parse_pose_table("mission\tfsm\n").error.find("line 1: the header") == 0);
  CHECK(parse_pose_table(header + "SCA\tstop\t1\tepuck1\t0\t0\t0\t0\t0\n").error == "line 2: 9 columns, 11 expected");
  CHECK(parse_pose_table(header + "SCA\tstop\t1\tepuck1\tnorth\t0\t0\t0\t0\t0\t5\n").error == "line 2: seed, x0, y0, x and y must be numbers");
  CHECK(parse_pose_table(header).error == "the table has no rows");
  // Compared with itself, every figure is within.
  const PoseCalibration same = compare_poses(table.runs, table.runs);
  CHECK(same.figures.size() == 64);
  CHECK(same.distances.size() == 8);
  for (const auto* list : {&same.figures, &same.distances})
    for (const PoseFigure& f : *list) CHECK(f.within());
}
