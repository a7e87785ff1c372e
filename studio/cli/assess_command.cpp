#include "studio/cli/assess_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <memory>
#include <thread>

#include "core/arena/moments.hpp"
#include "core/formats/assessment_json.hpp"
#include "core/formats/number_text.hpp"
#include "core/missions/objective.hpp"
#include "core/stats/summary.hpp"
#include "studio/cli/arena_files.hpp"
#include "studio/cli/commands.hpp"
#include "studio/cli/controller_choice.hpp"
#include "studio/cli/reality_model_file.hpp"
#include "studio/render/offscreen_renderer.hpp"
#include "studio/render/pictures.hpp"
#include "studio/render/png_codec.hpp"

namespace sms::cli {

namespace {

struct AssessOptions {
  ControllerChoice controller;
  std::string model, plot;
  int realities = 10, runs = 10, threads = 0;
  std::uint64_t seed = 1;
  double length_s = 0;
  bool json = false;
};

std::string summary_line(const std::vector<double>& scores) {
  std::vector<double> sorted = scores;
  std::sort(sorted.begin(), sorted.end());
  const auto s = stats::summarise(scores);
  const std::size_t n = sorted.size();
  const double median = n % 2 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
  return "median " + format_rounded(median, 2) + ", mean " + format_rounded(s.mean, 2) + " (SD " + format_rounded(s.sd, 2) + ")";
}

void print_report(const AssessOptions& o, const sim::Assessment& a) {
  std::cout << "design model: " << o.runs << " runs (seeds " << o.seed << " - " << o.seed + static_cast<std::uint64_t>(o.runs) - 1
            << "): " << summary_line(a.design) << "\n";
  std::cout << "pseudo-realities: " << o.realities << " x " << o.runs << " runs, the same seeds: " << summary_line(a.pseudo_pooled()) << "\n";
  const double base = a.design_median();
  std::cout << "drop: " << format_rounded(a.drop(), 2)
            << (base != 0 ? " (" + format_rounded(100 * a.drop() / std::abs(base), 1) + "% of the design model's median)" : std::string())
            << "\n";
  std::vector<double> means;
  for (const auto& p : a.pseudo) means.push_back(stats::summarise(p.scores).mean);
  if (!means.empty()) {
    const auto spread = stats::summarise(means);
    std::cout << "spread: the pseudo-realities' means run from " << format_rounded(*std::min_element(means.begin(), means.end()), 2)
              << " to " << format_rounded(*std::max_element(means.begin(), means.end()), 2) << " (SD " << format_rounded(spread.sd, 2)
              << ")\n";
  }
  std::cout << "reality";
  for (int k = 0; k < sim::kRealityParameters; ++k) std::cout << "\t" << sim::reality_parameter_name(static_cast<sim::RealityParameter>(k));
  std::cout << "\tmean score\n";
  for (std::size_t r = 0; r < a.pseudo.size(); ++r) {
    std::cout << r + 1;
    for (int k = 0; k < sim::kRealityParameters; ++k)
      std::cout << "\t" << format_rounded(sim::reality_value(a.pseudo[r].reality, static_cast<sim::RealityParameter>(k)), 3);
    std::cout << "\t" << format_rounded(means[r], 2) << "\n";
  }
}

void plot(const AssessOptions& o, const std::string& mission, const sim::Assessment& a, int& exit_code) {
  std::string png;
  try {
    const render::DrawFunction draw =
        render::box_picture({{"design model", a.design, {}, ""}, {"pseudo-realities", a.pseudo_pooled(), {}, ""}},
                            mission + ": the design model against " + std::to_string(o.realities) + " pseudo-realities", "score");
    render::OffscreenRenderer renderer;
    png = render::encode_png(renderer.render(640, 480, draw));
  } catch (const render::RenderError& e) {
    std::cerr << "studio: " << e.what() << "\n";
    exit_code = kExitBadInput;
    return;
  }
  if (write_or_report(o.plot, png, exit_code) && !o.json) std::cout << "wrote " << o.plot << "\n";
}

void assess(AssessOptions o, int& exit_code) {
  take_result_controller(o.controller);
  auto controllers = make_controllers(o.controller, exit_code);
  if (!controllers) return;
  const std::string& file = o.controller.arena;
  auto arena = load_or_report(file, exit_code);
  if (!arena) return;
  const auto model = load_reality_model_or_report(o.model, *arena, exit_code);
  if (!model) return;
  if (o.length_s > 0) arena->mission.length_s = o.length_s;
  drop_moments(*arena);
  if (!valid_or_report(file, *arena, exit_code)) return;
  const sim::CompiledArena compiled(std::move(*arena));
  if (const auto objective = missions::make_objective(compiled.arena().mission.objective, compiled.arena()); !objective.objective) {
    std::cerr << "studio: " << file << ": " << objective.error << "\n";
    exit_code = kExitBadInput;
    return;
  }
  sim::AssessmentSettings settings{o.realities, o.runs, o.seed,
                                   o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))};
  sim::Assessment a;
  try {
    a = sim::assess(compiled, *controllers, *model, sim::settings_for(compiled.arena()), settings);
  } catch (const sim::PlacementError& e) {
    std::cerr << "studio: " << file << ": " << e.what() << "\n";
    exit_code = kExitBadInput;
    return;
  }
  const std::string& mission = compiled.arena().mission.name;
  if (o.json) {
    const std::string controller = o.controller.fsm_config.empty() ? o.controller.weights : o.controller.fsm_config;
    std::cout << write_assessment_json({mission, compiled.arena().mission.objective, controller, o.realities, o.runs, o.seed}, a);
  } else {
    print_report(o, a);
  }
  if (!o.plot.empty()) plot(o, mission, a, exit_code);
}

}  // namespace

void add_assess(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "assess", "Score a controller in the design model and in pseudo-realities (docs/reality.md): the drop it may show on real robots");
  auto o = std::make_shared<AssessOptions>();
  add_controller_options(*cmd, o->controller);
  cmd->add_option("--realities", o->realities, "Pseudo-realities to draw (K)")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--runs", o->runs, "Runs in the design model and in each pseudo-reality (N), seeds SEED .. SEED+N-1 in each")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "The runs' first seed; the pseudo-realities are drawn from it too")->capture_default_str();
  cmd->add_option("--model", o->model,
                  "A reality model file (default: the arena's \"reality_model\", else the studio's, as assets/reality/e-puck.json holds "
                  "it): per parameter, the range a "
                  "pseudo-reality draws it from");
  cmd->add_option("--length", o->length_s, "Length in seconds (default: the arena's)")->check(CLI::Range(0.1, 86400.0));
  cmd->add_option("--threads", o->threads, "Threads (default: one per core)")->check(CLI::Range(1, 256));
  cmd->add_option("--plot", o->plot, "Draw the design model's and the pseudo-realities' scores as two notched box plots to this PNG");
  cmd->add_flag("--json", o->json, "Print every score and every pseudo-reality's parameters as JSON");
  cmd->callback([o, &exit_code] { assess(*o, exit_code); });
}

}  // namespace sms::cli
