#pragma once
// Where the robots start and end, against the reference stack (calibration/argos-poses.tsv):
// per-run counts of robots in SCA's shelter, on AAC's black disc and in rings
// around the centre, at the start and at the end of the four controllers' runs, and the
// distribution of the robots' distances from the centre at the end.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/vec2.hpp"
#include "core/stats/two_sample.hpp"

namespace sms::sim {

// One mission and controller of the table: the start and final positions of every run, by seed.
struct PoseRuns {
  std::string mission;  // AAC or SCA
  std::string fsm;      // the table's label: a, b, e or stop
  std::map<int, std::vector<Vec2>> start, final;  // seed -> robots (in the table's order)
};

struct PoseTable {
  std::vector<PoseRuns> runs;  // in the table's order of (mission, fsm)
  std::string error;           // "line N: ..." when the text is not a valid table
};

PoseTable parse_pose_table(std::string_view text);

// The controller the table's label stands for (its README): a, b, e, stop.
std::string pose_table_controller(const std::string& fsm);

// A per-run count compared: "shelter at the start", "black disc at the end", "ring 0.4-0.8 m at the end", ...
struct PoseFigure {
  std::string mission, fsm, what;
  bool distribution = false;         // the distances: judged by the rank-sum test alone
  stats::TwoSampleComparison counts;  // reference (a) against ours (b): per run, or per robot for the distances
  // Counts: the means within 3 standard errors of their difference; distances: no rejection at 1%.
  bool within() const;
};

struct PoseCalibration {
  std::vector<PoseFigure> figures;
  // Per mission and controller, the robots' distances from the centre at the end, pooled over
  // the runs: the rank-sum test at the 1% level.
  std::vector<PoseFigure> distances;
};

// The figures of `reference` against `ours` (the same missions and controllers, any seeds).
PoseCalibration compare_poses(const std::vector<PoseRuns>& reference, const std::vector<PoseRuns>& ours);

// The length of the reference's runs (the calibration README: the Chocolate settings, not the
// presets' 180 s for AAC).
constexpr double kPoseTableLengthS = 120;

// Runs the table's controllers on the mission presets, for kPoseTableLengthS (seeds
// first_seed ..), keeping each run's start and end: the studio's side of the comparison.
// Throws std::runtime_error for a mission without a preset.
std::vector<PoseRuns> run_pose_experiments(const std::vector<PoseRuns>& reference, int seeds, std::uint64_t first_seed);

}  // namespace sms::sim
