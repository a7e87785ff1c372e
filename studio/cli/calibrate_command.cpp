#include "studio/cli/calibrate_command.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

#include "core/formats/number_text.hpp"
#include "core/sim/calibration.hpp"
#include "core/sim/pose_calibration.hpp"
#include "core/sim/run.hpp"
#include "studio/cli/arena_files.hpp"
#include "studio/cli/commands.hpp"

namespace sms::cli {

namespace {

struct CalibrateOptions {
  std::string table;
  int seeds = 0;  // 0: the table's own count
  std::uint64_t first_seed = 1;
  int substeps = sim::RunSettings{}.physics_substeps;
  std::string mission;
  std::string poses;  // the reference's start and final poses (argos-poses.tsv): compared too
};

std::string cell(double v) { return format_rounded(v, 1); }

void calibrate_all(const CalibrateOptions& o, int& exit_code) {
  std::string error;
  const auto text = read_text_file(o.table, error);
  if (!text) {
    std::cerr << "studio: " << error << "\n";
    exit_code = kExitIo;
    return;
  }
  const auto table = sim::parse_calibration_table(*text);
  if (!table.error.empty()) {
    std::cerr << "studio: " << o.table << ": " << table.error << "\n";
    exit_code = kExitBadInput;
    return;
  }
  std::vector<sim::CalibrationResult> results;
  std::cout << "mission\tcontroller\tref_mean\tour_mean\tref_sd\tour_sd\tref_median\tour_median\ttolerance\tverdict\n";
  for (const auto& row : table.rows) {
    if (!o.mission.empty() && row.mission != o.mission) continue;
    try {
      results.push_back(sim::calibrate(row, o.seeds > 0 ? o.seeds : row.seeds, o.first_seed, o.substeps));
    } catch (const std::exception& e) {
      std::cerr << "studio: " << o.table << ": " << e.what() << "\n";
      exit_code = kExitBadInput;
      return;
    }
    const auto& r = results.back();
    std::cout << row.mission << "\t" << row.controller << "\t" << cell(row.reference.mean) << "\t" << cell(r.ours.mean) << "\t"
              << cell(row.reference.sd) << "\t" << cell(r.ours.sd) << "\t" << cell(row.reference.median) << "\t"
              << cell(r.ours.median) << "\t" << cell(r.tolerance) << "\t" << (r.within ? "ok" : "OUTSIDE") << std::endl;
  }
  int outside = 0;
  for (const auto& r : results) outside += r.within ? 0 : 1;
  const auto reversed = sim::ranking_disagreements(results);
  for (const auto& [a, b] : reversed)
    std::cout << "ranking: " << results[a].row.mission << " " << results[a].row.controller << " vs " << results[b].row.controller
              << " is reversed\n";
  std::cout << results.size() << " rows, " << outside << " outside the tolerance, " << reversed.size() << " ranking reversals\n";
  if (outside > 0 || !reversed.empty()) exit_code = kExitBadInput;
}

void print_figure(const sim::PoseFigure& f) {
  const auto& c = f.counts;
  std::cout << f.mission << "\t" << f.fsm << "\t" << f.what << "\t" << format_rounded(c.a.mean, 3) << "\t" << format_rounded(c.b.mean, 3) << "\t"
            << (f.distribution ? "p " + format_rounded(c.rank_sum_p, 4) : format_rounded(c.standard_error, 3)) << "\t"
            << (f.within() ? "ok" : "OUTSIDE") << std::endl;
}

// Where the robots start and end, run for run, against the reference's poses.
void calibrate_poses(const CalibrateOptions& o, int& exit_code) {
  std::string error;
  const auto text = read_text_file(o.poses, error);
  if (!text) {
    std::cerr << "studio: " << error << "\n";
    exit_code = kExitIo;
    return;
  }
  auto table = sim::parse_pose_table(*text);
  if (!table.error.empty()) {
    std::cerr << "studio: " << o.poses << ": " << table.error << "\n";
    exit_code = kExitBadInput;
    return;
  }
  std::erase_if(table.runs, [&](const sim::PoseRuns& r) { return !o.mission.empty() && r.mission != o.mission; });
  const int seeds = o.seeds > 0 ? o.seeds : static_cast<int>(table.runs.empty() ? 0 : table.runs.front().start.size());
  std::vector<sim::PoseRuns> ours;
  try {
    ours = sim::run_pose_experiments(table.runs, seeds, o.first_seed);
  } catch (const std::exception& e) {
    std::cerr << "studio: " << o.poses << ": " << e.what() << "\n";
    exit_code = kExitBadInput;
    return;
  }
  const sim::PoseCalibration poses = sim::compare_poses(table.runs, ours);
  std::cout << "mission\tfsm\tfigure\tref_mean\tour_mean\tse_or_p\tverdict\n";
  int outside = 0;
  for (const auto* list : {&poses.figures, &poses.distances})
    for (const sim::PoseFigure& f : *list) {
      print_figure(f);
      outside += f.within() ? 0 : 1;
    }
  std::cout << poses.figures.size() + poses.distances.size() << " pose figures, " << outside
            << " outside (counts: 3 standard errors; distances: the rank-sum test at 1%)\n";
  if (outside > 0) exit_code = kExitBadInput;
}

}  // namespace

void add_calibrate(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("calibrate", "Run the reference calibration table and compare our scores with ARGoS3 + AutoMoDe's");
  auto o = std::make_shared<CalibrateOptions>();
  cmd->add_option("TABLE", o->table,
                  "The reference table (tests/data/calibration/argos-reference.tsv, AAC and SCA; argos-foraging.tsv, Foraging)")
      ->required();
  cmd->add_option("--seeds", o->seeds, "Seeds per row (default: as many as the reference used)")->check(CLI::Range(2, 100000));
  cmd->add_option("--first-seed", o->first_seed, "The first seed of every row")->capture_default_str();
  cmd->add_option("--substeps", o->substeps, "Physics steps per control step")->check(CLI::Range(1, 20))->capture_default_str();
  cmd->add_option("--mission", o->mission, "Only the rows of this mission (AAC, SCA, ...)");
  cmd->add_option("--poses", o->poses,
                  "The reference's start and final poses (tests/data/calibration/argos-poses.tsv): also compare where the robots "
                  "start and end in the reference's 120-s runs on the presets (as many seeds as the table has runs, or --seeds, from --first-seed), per run (robots in SCA's shelter, on AAC's black disc, in rings around the centre; 3 standard "
                  "errors) and the robots' distances from the centre at the end (rank-sum test at 1%)");
  cmd->callback([o, &exit_code] {
    calibrate_all(*o, exit_code);
    if (!o->poses.empty()) calibrate_poses(*o, exit_code);
  });
}

}  // namespace sms::cli
