#include "core/sim/calibration.hpp"

#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/arena/presets.hpp"
#include "core/control/pfsm.hpp"
#include "core/control/fsm_config.hpp"
#include "core/formats/number_text.hpp"
#include "core/formats/tab_separated.hpp"
#include "core/missions/catalog.hpp"
#include "core/sim/run.hpp"

namespace sms::sim {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

double standard_error_of_difference(const stats::Summary& a, const stats::Summary& b) {
  const auto term = [](const stats::Summary& s) { return s.n > 0 ? s.sd * s.sd / static_cast<double>(s.n) : 0.0; };
  return std::sqrt(term(a) + term(b));
}

}  // namespace

CalibrationTable parse_calibration_table(std::string_view text) {
  CalibrationTable table;
  std::istringstream in{std::string(text)};
  std::string line;
  int number = 0;
  const std::vector<std::string> header{"mission", "controller", "fsm_config", "robots", "length_s", "seeds",
                                        "mean",    "sd",         "median",     "min",    "max"};
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto cells = split_tabs(line);
    if (number == 1) {
      if (cells != header) table.error = "line 1: the header must be the 11 tab-separated columns mission .. max";
      if (!table.error.empty()) return table;
      continue;
    }
    if (cells.size() != header.size()) {
      table.error = "line " + std::to_string(number) + ": " + std::to_string(cells.size()) + " columns, 11 expected";
      return table;
    }
    CalibrationRow row;
    row.mission = cells[0];
    row.controller = cells[1];
    row.fsm_config = cells[2];
    const auto robots = parse_integer(cells[3]);
    const auto length = parse_number(cells[4]);
    const auto seeds = parse_integer(cells[5]);
    std::optional<double> numbers[5];
    for (int k = 0; k < 5; ++k) numbers[k] = parse_number(cells[static_cast<std::size_t>(6 + k)]);
    if (!robots || !length || !seeds || *seeds < 2 || !numbers[0] || !numbers[1] || !numbers[2] || !numbers[3] || !numbers[4]) {
      table.error = "line " + std::to_string(number) + ": robots, length_s, seeds (>= 2) and the five statistics must be numbers";
      return table;
    }
    row.robots = static_cast<int>(*robots);
    row.length_s = *length;
    row.seeds = static_cast<int>(*seeds);
    row.reference = {static_cast<std::size_t>(*seeds), *numbers[0], *numbers[1], *numbers[2], *numbers[3], *numbers[4]};
    table.rows.push_back(std::move(row));
  }
  if (table.rows.empty() && table.error.empty()) table.error = "the table has no rows";
  return table;
}

CalibrationResult calibrate(const CalibrationRow& row, int seeds, std::uint64_t first_seed, int physics_substeps) {
  auto arena = make_preset(lower(row.mission));
  if (!arena) throw std::runtime_error("no preset for mission '" + row.mission + "'");
  const auto parsed = parse_fsm_config(row.fsm_config);
  if (parsed.error) throw std::runtime_error("fsm-config of " + row.mission + "/" + row.controller + ": " + describe(*parsed.error));
  arena->mission.robots = row.robots;
  arena->mission.length_s = row.length_s;
  const CompiledArena compiled(*arena);
  const control::PfsmFactory controllers(*parsed.pfsm);
  auto objective = missions::make_objective(arena->mission.objective, compiled.arena());
  if (!objective.objective) throw std::runtime_error(objective.error);
  RunSettings settings = settings_for(compiled.arena());
  settings.physics_substeps = physics_substeps;
  std::vector<double> scores;
  for (int k = 0; k < seeds; ++k) {
    const RunResult r = run(compiled, controllers, objective.objective.get(), first_seed + static_cast<std::uint64_t>(k), settings);
    scores.push_back(r.score->score);
  }
  CalibrationResult result{row, stats::summarise(std::move(scores))};
  // A score counting robots tick by tick ranges over robots x ticks; another's (Foraging's items) has no such floor.
  const auto* info = missions::find_objective(arena->mission.objective);
  const double range = info && info->counts_robot_ticks ? static_cast<double>(row.robots) * settings.ticks : 0.0;
  result.tolerance = std::max(3 * standard_error_of_difference(row.reference, result.ours), 0.05 * range);
  result.within = std::abs(result.ours.mean - row.reference.mean) <= result.tolerance;
  return result;
}

std::vector<std::pair<std::size_t, std::size_t>> ranking_disagreements(const std::vector<CalibrationResult>& results) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t a = 0; a < results.size(); ++a) {
    for (std::size_t b = a + 1; b < results.size(); ++b) {
      const auto& ra = results[a];
      const auto& rb = results[b];
      if (ra.row.mission != rb.row.mission) continue;
      const double gap = ra.row.reference.mean - rb.row.reference.mean;
      if (std::abs(gap) <= 3 * standard_error_of_difference(ra.row.reference, rb.row.reference)) continue;
      if (gap * (ra.ours.mean - rb.ours.mean) <= 0) out.emplace_back(a, b);
    }
  }
  return out;
}

}  // namespace sms::sim
