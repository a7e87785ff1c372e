#pragma once
// Calibration against the reference ARGoS3 + AutoMoDe stack: the rows of
// calibration/argos-reference.tsv, our runs of the same experiments, and the acceptance rule
// of docs/fidelity.md.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/stats/summary.hpp"

namespace sms::sim {

struct CalibrationRow {
  std::string mission;     // a preset key's upper-case name: AAC, SCA, ...
  std::string controller;  // a short label
  std::string fsm_config;
  int robots = 20;
  double length_s = 120;
  int seeds = 30;
  stats::Summary reference;
};

struct CalibrationTable {
  std::vector<CalibrationRow> rows;
  std::string error;  // "line N: ..." when the text is not a valid table
};

CalibrationTable parse_calibration_table(std::string_view text);

struct CalibrationResult {
  CalibrationRow row;
  stats::Summary ours;
  double tolerance = 0;  // max(3 standard errors of the difference, 5% of the score range)
  bool within = false;
};

// Runs the row's experiment on `seeds` seeds from `first_seed`; throws std::runtime_error
// when the mission or the fsm-config is unknown or invalid.
CalibrationResult calibrate(const CalibrationRow& row, int seeds, std::uint64_t first_seed, int physics_substeps);

// Pairs of rows of the same mission whose reference means differ clearly (by more than three
// standard errors of the difference) but whose order is reversed in our results.
std::vector<std::pair<std::size_t, std::size_t>> ranking_disagreements(const std::vector<CalibrationResult>& results);

}  // namespace sms::sim
