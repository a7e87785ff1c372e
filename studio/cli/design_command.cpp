#include "studio/cli/design_command.hpp"

#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>

#include "core/design/chocolate_grammar.hpp"
#include "core/design/objective_design.hpp"
#include "core/formats/irace_parameters.hpp"
#include "core/formats/design_json.hpp"
#include "core/formats/number_text.hpp"
#include "core/missions/catalog.hpp"
#include "studio/cli/arena_files.hpp"
#include "studio/cli/commands.hpp"
#include "studio/cli/evaluator_choice.hpp"
#include "studio/cli/progress_display.hpp"

namespace sms::cli {

namespace {

struct DesignOptions {
  std::string method = "chocolate", arena, output, objective, features = "final";
  int budget = 10000;
  int iterations = 50;
  std::uint64_t seed = 0;
  EvaluatorOptions evaluation;
  double length_s = 0;
};

// Ctrl-C (or SIGUSR1, which mpirun forwards to its ranks) asks the running evaluator to
// stop; the design then ends with what it has.
std::atomic<exec::Evaluator*> g_running{nullptr};
extern "C" void on_interrupt(int) {
  if (exec::Evaluator* e = g_running.load()) e->request_stop();
}

class StopOnSignals {
 public:
  explicit StopOnSignals(exec::Evaluator& evaluator) {
    g_running.store(&evaluator);
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGUSR1, on_interrupt);
  }
  ~StopOnSignals() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGUSR1, SIG_DFL);
    g_running.store(nullptr);
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;
};

// The evaluator for the command, or nullptr after reporting why there is none.
std::unique_ptr<exec::Evaluator> evaluator_or_report(const DesignOptions& o, const exec::SimulationTarget& target, int& exit_code) {
  try {
    return make_evaluator(target, o.evaluation);
  } catch (const std::exception& e) {
    std::cerr << "studio: " << o.arena << ": " << e.what() << "\n";
    exit_code = kExitBadInput;
    return nullptr;
  }
}

// Demonstration-Cho's events as lines (after the bar's line on a terminal).
class DemoChoProgress final : public design::DemoChoObserver {
 public:
  explicit DemoChoProgress(ProgressDisplay& bar) : bar_(bar) {}
  void on_progress(int used, int planned) override { bar_.on_progress(used, planned); }
  void on_event(const design::DemoChoEvent& e) override {
    std::fprintf(stderr, "%siteration %d: t = %s, best t = %s%s, %d runs%s\n", bar_.terminal() ? "\r" : "", e.iteration,
                 format_rounded(e.t, 4).c_str(),
                 format_rounded(e.best_t, 4).c_str(),
                 e.best_true_score ? (", best design's score " + format_rounded(*e.best_true_score, 2)).c_str() : "", e.runs_used,
                 bar_.terminal() ? "\033[K" : "");
    std::fflush(stderr);
  }

 private:
  ProgressDisplay& bar_;
};

void demo_cho(const DesignOptions& o, const Arena& arena, exec::Evaluator& pool, int& exit_code) {
  design::DemoChoSettings settings;
  settings.iterations = o.iterations;
  settings.budget_per_iteration = o.budget;
  settings.features = *design::feature_kind_named(o.features);  // CLI11 checked the name
  settings.seed = o.seed;
  if (const auto* info = missions::find_objective(arena.mission.objective)) settings.objective_direction = info->direction;
  ProgressDisplay bar(stderr);
  DemoChoProgress progress(bar);
  const auto start = std::chrono::steady_clock::now();
  design::DemoChoResult result;
  try {
    result = design::demonstration_cho(arena, pool, settings, &progress);
  } catch (const std::invalid_argument& e) {
    bar.finish();
    std::cerr << "studio: " << o.arena << ": " << e.what() << "\n";
    exit_code = kExitBadInput;
    return;
  } catch (const std::exception& e) {
    bar.finish();
    std::cerr << "studio: the design failed: " << e.what() << "\n";
    exit_code = kExitFailure;
    return;
  }
  bar.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const DesignContext context{arena.mission.name, arena.mission.objective, o.seed, seconds};
  if (!write_or_report(o.output, write_demo_cho_json(result, settings, context), exit_code)) return;
  if (!result.best_design.empty())
    std::cout << "fsm-config: " << result.best_design << "\nbest t " << format_rounded(result.best_t, 4) << " after "
              << result.events.size() << " iterations, " << result.runs_used << " runs in " << format_rounded(seconds, 1) << " s\n";
  if (result.stopped) {
    std::cerr << "studio: stopped; the partial result is in " << o.output << "\n";
    exit_code = 130;
    return;
  }
  std::cout << "wrote " << o.output << "\n";
}

void design(const DesignOptions& o, int& exit_code) {
  auto arena = load_or_report(o.arena, exit_code);
  if (!arena) return;
  if (!o.objective.empty()) arena->mission.objective = o.objective;
  if (o.length_s > 0) arena->mission.length_s = o.length_s;
  if (!valid_or_report(o.arena, *arena, exit_code)) return;
  const missions::ObjectiveInfo* info = missions::find_objective(arena->mission.objective);
  if (o.method == "demo-cho") {
    if (arena->demonstrations.empty()) {
      std::cerr << "studio: " << o.arena << ": the arena has no demonstration; Demonstration-Cho learns from them\n";
      exit_code = kExitBadInput;
      return;
    }
    exec::SimulationTarget target{*arena, info ? arena->mission.objective : "", sim::settings_for(*arena)};
    const auto pool = evaluator_or_report(o, target, exit_code);
    if (!pool) return;
    StopOnSignals stop(*pool);
    demo_cho(o, *arena, *pool, exit_code);
    return;
  }
  if (!info) {
    std::cerr << "studio: " << o.arena << ": "
              << (arena->mission.objective.empty() ? "the arena names no objective" : "unknown objective '" + arena->mission.objective + "'")
              << " (choose one with --objective)\n";
    exit_code = kExitBadInput;
    return;
  }
  exec::SimulationTarget target{*arena, arena->mission.objective, sim::settings_for(*arena)};
  const auto pool = evaluator_or_report(o, target, exit_code);
  if (!pool) return;
  design::DesignSettings settings{o.budget, o.seed, info->direction};
  ProgressDisplay progress(stderr);
  const auto start = std::chrono::steady_clock::now();
  design::DesignResult result;
  try {
    StopOnSignals stop(*pool);
    result = o.method == "chocolate" ? design::design_chocolate(*pool, settings, &progress)
                                     : design::design_evostick(*pool, settings, &progress);
  } catch (const std::invalid_argument& e) {
    progress.finish();
    std::cerr << "studio: the design failed: " << e.what() << "\n";
    exit_code = kExitBadInput;
    return;
  } catch (const std::exception& e) {
    progress.finish();
    std::cerr << "studio: the design failed: " << e.what() << "\n";
    exit_code = kExitFailure;
    return;
  }
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const DesignContext context{arena->mission.name, arena->mission.objective, o.seed, seconds};
  if (!write_or_report(o.output, write_design_json(result, context), exit_code)) return;
  if (result.best.controller.empty()) {
    std::cerr << "studio: stopped before any controller was assessed; " << o.output << " holds no design\n";
  } else {
    std::cout << (o.method == "chocolate" ? "fsm-config: " : "weights: ") << result.best.controller << "\n"
              << "estimated score " << format_rounded(result.best.mean_score, 2) << " over " << result.best.runs << " runs; "
              << result.budget_used << " of " << result.budget << " runs in " << format_rounded(seconds, 1) << " s\n";
  }
  if (result.stopped) {
    std::cerr << "studio: stopped; the partial result is in " << o.output << "\n";
    exit_code = 130;  // the convention for a run ended by Ctrl-C
    return;
  }
  std::cout << "wrote " << o.output << "\n";
}

}  // namespace

void add_design(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("design",
                                 "Design a controller: for the arena's objective (AutoMoDe-Chocolate, EvoStick) "
                                 "or from its demonstrations (Demonstration-Cho)");
  auto o = std::make_shared<DesignOptions>();
  cmd->add_option("ARENA", o->arena, "The arena (.json or .argos)")->required();
  cmd->add_option("--method", o->method, "chocolate (Objective-Cho), evostick (Objective-Evo) or demo-cho (Demonstration-Cho)")
      ->check(CLI::IsMember({"chocolate", "evostick", "demo-cho"}))
      ->capture_default_str();
  cmd->add_option("--iterations", o->iterations, "demo-cho: iterations N")->check(CLI::Range(1, 10000))->capture_default_str();
  cmd->add_option("--features", o->features, "demo-cho: final (thesis eq. 6.4-6.6), patches (6.2-6.3) or hungarian (6.1)")
      ->check(CLI::IsMember({"final", "patches", "hungarian"}))
      ->capture_default_str();
  cmd->add_option("--budget", o->budget, "Simulation runs the design may use (demo-cho: per iteration)")->check(CLI::Range(10, 10000000))->capture_default_str();
  cmd->add_option("--seed", o->seed, "The design's seed")->capture_default_str();
  cmd->add_option("-o,--output", o->output, "The result file (JSON) to write")->required();
  cmd->add_option("--objective", o->objective, "The objective (default: the arena's)");
  cmd->add_option("--length", o->length_s, "Run length in seconds (default: the arena's)")->check(CLI::Range(0.1, 86400.0));
  add_evaluator_options(*cmd, o->evaluation);
  cmd->callback([o, &exit_code] { design(*o, exit_code); });

  auto* parameters = app.add_subcommand("irace-parameters",
                                        "Print the AutoMoDe-Chocolate design space as an irace R package parameter file");
  parameters->callback([] { std::cout << write_irace_parameters(design::chocolate_space()); });
}

}  // namespace sms::cli
