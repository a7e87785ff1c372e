#include "studio/cli/experiment_command.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "core/arena/presets.hpp"
#include "core/design/experiment.hpp"
#include "core/formats/experiment_files.hpp"
#include "core/formats/number_text.hpp"
#include "core/missions/catalog.hpp"
#include "studio/cli/arena_files.hpp"
#include "studio/cli/commands.hpp"
#include "studio/cli/evaluator_choice.hpp"

namespace sms::cli {

namespace fs = std::filesystem;

namespace {

struct ExperimentOptions {
  std::string mission, output;
  design::ExperimentSettings settings;
  EvaluatorOptions evaluation;
  double length_s = 0;
};

class Lines final : public design::ExperimentProgress {
 public:
  void on_design(const design::DesignOutcome& o, int done, int total) override {
    std::fprintf(stderr, "%d/%d: %s design %d scores %s\n", done, total, o.method.c_str(), o.design, format_rounded(o.score, 2).c_str());
    std::fflush(stderr);
  }
};

// A preset key (aac, homing, ...) or an arena file.
std::optional<Arena> mission_arena(const std::string& mission, int& exit_code) {
  if (auto preset = make_preset(mission)) return preset;
  if (!fs::exists(mission)) {
    std::cerr << "studio: '" << mission << "' is neither a preset (studio presets lists them) nor a file\n";
    exit_code = kExitBadInput;
    return std::nullopt;
  }
  return load_or_report(mission, exit_code);
}

void experiment(const ExperimentOptions& o, int& exit_code) {
  auto arena = mission_arena(o.mission, exit_code);
  if (!arena) return;
  if (o.length_s > 0) arena->mission.length_s = o.length_s;
  if (!valid_or_report(o.mission, *arena, exit_code)) return;
  // The checks run_experiment would make, before a directory is made and hours are spent.
  if (!missions::find_objective(arena->mission.objective) || arena->demonstrations.empty()) {
    std::cerr << "studio: " << o.mission << ": "
              << (arena->demonstrations.empty() ? "the arena has no demonstration for Demonstration-Cho"
                                                : "the experiment scores designs on the mission's objective, and the arena names none")
              << "\n";
    exit_code = kExitBadInput;
    return;
  }
  std::error_code ec;
  fs::create_directories(o.output, ec);
  if (ec) {
    std::cerr << "studio: cannot create " << o.output << ": " << ec.message() << "\n";
    exit_code = kExitIo;
    return;
  }
  design::ExperimentResult result;
  try {
    const auto pool = make_evaluator({*arena, arena->mission.objective, sim::settings_for(*arena)}, o.evaluation);
    Lines lines;
    result = design::run_experiment(*arena, *pool, o.settings, &lines);
    if (distributed(*pool)) std::cerr << "studio: the runs went to " << describe(*pool) << "\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << "studio: " << o.mission << ": " << e.what() << "\n";
    exit_code = kExitBadInput;
    return;
  } catch (const std::exception& e) {
    std::cerr << "studio: the experiment failed: " << e.what() << "\n";
    exit_code = kExitFailure;
    return;
  }
  const fs::path dir(o.output);
  if (!write_or_report(dir / "scores.csv", write_experiment_scores_csv(result), exit_code)) return;
  if (!write_or_report(dir / "t_curves.csv", write_experiment_t_curves_csv(result), exit_code)) return;
  if (!write_or_report(dir / "experiment.json",
                       write_experiment_json(result, o.settings, arena->mission.name, arena->mission.objective), exit_code))
    return;
  std::cout << "wrote " << result.designs.size() << " designs to " << o.output << " (scores.csv, t_curves.csv, experiment.json)\n";
}

}  // namespace

void add_experiment(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("experiment",
                                 "Run the thesis's protocol: K designs per method (demo-cho, chocolate, evostick), "
                                 "each scored on the mission's objective");
  auto o = std::make_shared<ExperimentOptions>();
  cmd->add_option("MISSION", o->mission, "A preset (aac, homing, sac, cfa, ...) or an arena file")->required();
  cmd->add_option("--designs", o->settings.designs, "Designs per method (the thesis: 10)")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--iterations", o->settings.iterations, "Demonstration-Cho's iterations (the thesis: 50)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--budget", o->settings.budget, "Runs per design, per iteration for Demonstration-Cho (the thesis: 10,000)")
      ->check(CLI::Range(10, 10000000))
      ->capture_default_str();
  cmd->add_option("--evaluation-runs", o->settings.evaluation_runs, "Runs scoring each final design (the thesis: 1)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--seed", o->settings.seed, "The experiment's seed")->capture_default_str();
  cmd->add_option("--length", o->length_s, "Run length in seconds (default: the mission's)")->check(CLI::Range(0.1, 86400.0));
  add_evaluator_options(*cmd, o->evaluation);
  cmd->add_option("-o,--output", o->output, "The directory to write scores.csv, t_curves.csv and experiment.json to")->required();
  cmd->callback([o, &exit_code] { experiment(*o, exit_code); });
}

}  // namespace sms::cli
