#include "studio/cli/design_command.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "core/exec/pseudo_reality_evaluator.hpp"
#include "core/exec/simulation_target.hpp"
#include "core/formats/reality_model_json.hpp"
#include "core/control/pfsm_simplify.hpp"
#include "core/design/chocolate_grammar.hpp"
#include "core/design/held_out.hpp"
#include "core/design/objective_design.hpp"
#include "core/formats/irace_parameters.hpp"
#include "core/formats/arena_json.hpp"
#include "core/formats/design_json.hpp"
#include "core/formats/text_digest.hpp"
#include "core/formats/number_text.hpp"
#include "core/missions/catalog.hpp"
#include "studio/cli/arena_files.hpp"
#include "studio/cli/commands.hpp"
#include "studio/cli/demo_cho_checkpoint.hpp"
#include "studio/cli/evaluator_choice.hpp"
#include "studio/cli/portfolio_report.hpp"
#include "studio/cli/reality_model_file.hpp"
#include "studio/cli/design_report.hpp"
#include "studio/cli/resume_mismatch.hpp"
#include "studio/cli/stop_on_signals.hpp"
#include "studio/store/run_cache_store.hpp"

namespace sms::cli {

namespace {

struct DesignOptions {
  std::string method = "chocolate", arena, output, objective, features = "final", features_over, test_type = "F-test";
  int budget = 10000;
  int iterations = 50;
  std::uint64_t seed = 0;
  int evaluate = 0;  // held-out runs of the final controller (0: none)
  std::uint64_t evaluate_seed = 100000;
  EvaluatorOptions evaluation;
  double length_s = 0;
  int robots = 0;  // 0: the arena's
  bool json_lines = false;
  std::string resume;  // demo-cho: the result file of the design to go on with
  // demo-cho's protocol, and the incremental protocol's settings.
  std::string protocol = "incremental";
  std::optional<double> epsilon;
  int patience = design::DemoChoSettings{}.patience;
  int restarts = design::DemoChoSettings{}.restarts;
  bool no_cache = false;
  std::string cache;  // the run cache file (default: beside -o)
  bool robust = false;
  std::string reality_model;  // --robust: the model file (empty: the studio's)
  int portfolio = 0;          // demo-cho: the most different good designs to report (0: none)
};

// What a design runs its experiments on: in the design model, or with --robust each in the
// pseudo-reality its seed draws. Held-out scores are always the design model's.
struct DesignPools {
  exec::Evaluator& design;
  exec::Evaluator& design_model;
  std::string robust_model_json;  // empty: not robust
  std::string reality_digest() const { return robust_model_json.empty() ? std::string() : text_digest(robust_model_json); }
};

// Where the incremental design keeps its run cache: --cache, or beside the result file.
std::filesystem::path cache_path(const DesignOptions& o, const std::string& result) {
  return o.cache.empty() ? store::run_cache_path_for(result) : std::filesystem::path(o.cache);
}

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

// Writes the result (to -o and, with --json-lines, to stdout), says what came out, and sets
// the exit code: 130 for a design stopped by a signal, as shells do.
void conclude(const DesignOptions& o, DesignReport& report, const std::string& result_json, bool stopped,
              const std::string& summary, int& exit_code) {
  if (!o.output.empty() && !write_or_report(o.output, result_json, exit_code)) {
    report.finish(nullptr);
    return;
  }
  report.finish(&result_json);
  if (!summary.empty()) report.human() << summary;
  const std::string where = o.output.empty() ? "the result on stdout" : o.output;
  if (stopped) {
    std::cerr << "studio: stopped; the partial result is in " << where << "\n";
    exit_code = 130;
    return;
  }
  if (!o.output.empty()) report.human() << "wrote " << o.output << "\n";
}

// Runs one design method, turning its errors into messages and exit codes; false on error.
template <typename Design>
bool run_reporting_errors(const DesignOptions& o, DesignReport& report, int& exit_code, Design&& design) {
  try {
    design();
    return true;
  } catch (const design::CannotResume& e) {
    report.finish(nullptr);
    std::cerr << "studio: " << o.resume << ": " << e.what() << "\n";
    exit_code = kExitBadInput;
  } catch (const std::invalid_argument& e) {
    report.finish(nullptr);
    std::cerr << "studio: " << o.arena << ": " << e.what() << "\n";
    exit_code = kExitBadInput;
  } catch (const std::exception& e) {
    report.finish(nullptr);
    std::cerr << "studio: the design failed: " << e.what() << "\n";
    exit_code = kExitFailure;
  }
  return false;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// With --evaluate, scores the final controller of a design that ran to its end on the
// held-out seeds into context.held_out, and returns its summary line. A stop during the
// scoring sets `stopped` and leaves the (complete) design without it.
std::string add_held_out_score(const DesignOptions& o, exec::Evaluator& pool, exec::ControllerKind kind, const std::string& controller,
                               DesignContext& context, bool& stopped) {
  const bool design_stopped = stopped;
  context.held_out = design::score_finished_design(pool, kind, controller, o.evaluate, o.evaluate_seed, stopped);
  if (stopped && !design_stopped)
    std::cerr << "studio: stopped while scoring on the held-out seeds; the design is complete, without held_out\n";
  if (!context.held_out) return "";
  const design::HeldOutScore& h = *context.held_out;
  return "held-out score " + format_rounded(h.mean, 2) + " (sd " + format_rounded(h.sd, 2) + ") over " + std::to_string(h.runs) +
         " runs, seeds " + std::to_string(h.first_seed) + ".." + std::to_string(h.first_seed + static_cast<std::uint64_t>(h.runs) - 1) +
         "\n";
}

// How a design ended, for people: "ran its 10 iterations", "converged (t <= 0.12)".
std::string end_text(const design::DemoChoResult& r) {
  switch (r.end) {
    case design::DemoChoEnd::Iterations: return "ran the iterations asked for";
    case design::DemoChoEnd::Matched: return "matched the demonstrations (t = 0)";
    case design::DemoChoEnd::Converged: return "converged (t <= epsilon = " + format_rounded(r.epsilon, 4) + ")";
    case design::DemoChoEnd::NoProgress: return "ended: t fell no further for --patience iterations (after its --restarts)";
    case design::DemoChoEnd::Budget: return "spent its --iterations x --budget simulations";
    case design::DemoChoEnd::Stopped: return "was stopped";
  }
  return "";
}

// Why a design made so (robust in `then`'s reality model, or not: empty) cannot go on as `now`.
std::string robust_mismatch(const std::string& then, const std::string& now) {
  if (then == now) return "";
  if (then.empty()) return "it was designed in the design model, without --robust";
  if (now.empty()) return "it was designed with --robust (give --robust, and --reality-model if it had one)";
  return "it was designed with --robust in another reality model (reality digest " + text_digest(then) + ", not " + text_digest(now) + ")";
}

// Why the Demonstration-Cho design in `file` cannot go on under these settings; empty if it can.
std::string demo_cho_mismatch(const DemoChoFile& file, const design::DemoChoSettings& s, const DesignContext& now) {
  const design::DemoChoSettings& was = file.settings;
  const std::string& arena_digest = now.arena_digest;
  if (!file.retired.empty()) return design::resume_refusal(file.retired);
  const auto resumable = [](const design::DemoChoSettings& d, const std::string& digest) {
    return ResumableSettings{digest, d.budget_per_iteration, d.seed, d.features, d.features_over, d.race_test};
  };
  // The protocol first: it brings its own default of the others (--features-over).
  if (was.protocol != s.protocol)
    return setting_differs("--protocol", std::string(design::demo_cho_protocol_name(was.protocol)),
                           std::string(design::demo_cho_protocol_name(s.protocol)));
  if (const std::string why = resume_mismatch(resumable(was, file.context.arena_digest), resumable(s, arena_digest)); !why.empty())
    return why;
  if (const std::string why = robust_mismatch(file.context.robust_model_json, now.robust_model_json); !why.empty()) return why;
  if (was.feature_runs != s.feature_runs || was.evaluation_runs != s.evaluation_runs)
    return "it averaged " + std::to_string(was.feature_runs) + " runs into a design's features and scored the best on " +
           std::to_string(was.evaluation_runs) + ", not " + std::to_string(s.feature_runs) + " and " + std::to_string(s.evaluation_runs);
  if (!file.result.events.empty() && file.result.events.back().iteration > s.iterations)
    return "it has run " + std::to_string(file.result.events.back().iteration) + " iterations already (give --iterations " +
           std::to_string(file.result.events.back().iteration) + " or more)";
  return "";
}

// The runs the incremental design in `file` had made: its cache cut where its last iteration
// recorded, or nullopt after saying why there is none.
std::optional<exec::RunCache> earlier_cache_or_report(const DesignOptions& o, const DemoChoFile& file, const exec::RunScope& scope,
                                                      int& exit_code) {
  const std::filesystem::path path = cache_path(o, o.resume);
  const std::size_t runs = file.result.events.empty() ? 0 : static_cast<std::size_t>(file.result.events.back().cache_runs);
  std::string error;
  auto cache = store::read_run_cache_file(path, runs, scope, error);
  if (!cache) {
    std::cerr << "studio: cannot resume the design in " << o.resume << ": " << error
              << " (the incremental protocol needs the runs it had made; --cache names the file if it moved)\n";
    exit_code = kExitBadInput;
  }
  return cache;
}

// Why a design that ended so has nothing left to do, and what would extend it.
std::string complete_reason(design::DemoChoEnd end) {
  switch (end) {
    case design::DemoChoEnd::Matched: return " (t = 0: its designs match the demonstrations)";
    case design::DemoChoEnd::Converged: return " (t is within --epsilon of the demonstrations; a smaller --epsilon goes on)";
    case design::DemoChoEnd::NoProgress: return " (t fell no further for --patience iterations; a larger --patience or --restarts goes on)";
    case design::DemoChoEnd::Budget: return " (its --iterations x --budget simulations are spent; a larger --iterations goes on)";
    default: return "; a larger --iterations extends it";
  }
}

// The design --resume names, checked against this command, or nullopt after saying why not.
// For the incremental protocol, `cache` receives its runs.
std::optional<DemoChoFile> earlier_design_or_report(const DesignOptions& o, const Arena& arena, exec::Evaluator& pool,
                                                    const design::DemoChoSettings& s, const DesignContext& context,
                                                    exec::RunCache& cache, int& exit_code) {
  std::string error;
  const auto text = read_text_file(o.resume, error);
  auto file = text ? read_demo_cho_json(*text, error) : std::nullopt;
  if (!file) {
    std::cerr << "studio: " << (text ? o.resume + ": " : "") << error << "\n";
    exit_code = text ? kExitBadInput : kExitIo;
    return std::nullopt;
  }
  if (const std::string why = demo_cho_mismatch(*file, s, context); !why.empty()) {
    std::cerr << "studio: cannot resume the design in " << o.resume << ": " << why << "\n";
    exit_code = kExitBadInput;
    return std::nullopt;
  }
  if (s.protocol == design::DemoChoProtocol::Incremental) {
    auto runs = earlier_cache_or_report(o, *file, cache.scope(), exit_code);
    if (!runs) return std::nullopt;
    cache = std::move(*runs);
  }
  try {
    design::check_resumable(arena, pool, s, file->result, &cache);
  } catch (const std::invalid_argument& e) {
    std::cerr << "studio: " << o.resume << ": " << e.what() << "\n";
    exit_code = kExitBadInput;
    return std::nullopt;
  }
  const auto& events = file->result.events;
  const int done = events.empty() ? 0 : events.back().iteration;
  const auto end = design::demo_cho_end_after(file->result, s, design::demo_cho_epsilon(arena, s));
  if (end)
    std::cerr << "studio: " << o.resume << " is complete after " << done << " iterations" << complete_reason(*end) << "\n";
  else
    std::cerr << "studio: resuming " << o.resume << " after iteration " << done << " of " << s.iterations << " ("
              << file->result.runs_used << " runs so far)\n";
  return file;
}

design::DemoChoSettings demo_cho_settings(const DesignOptions& o, const Arena& arena) {
  design::DemoChoSettings settings;
  settings.iterations = o.iterations;
  settings.budget_per_iteration = o.budget;
  settings.features = *design::feature_kind_named(o.features);  // CLI11 checked the names
  settings.features_over = *design::feature_timing_named(o.features_over);
  settings.seed = o.seed;
  settings.race_test = *design::race_test_named(o.test_type);
  settings.protocol = *design::demo_cho_protocol_named(o.protocol);
  settings.epsilon = o.epsilon;
  settings.patience = o.patience;
  settings.restarts = o.restarts;
  settings.serve_cached_runs = !o.no_cache;
  if (const auto* info = missions::find_objective(arena.mission.objective)) settings.objective_direction = info->direction;
  return settings;
}

// The file the incremental design saves its runs to, started with the runs it goes on from;
// nullopt when there is none (the thesis's loop, or no file to save beside) or after saying
// why it cannot be written.
std::optional<store::RunCacheFile> cache_file_or_report(const DesignOptions& o, const design::DemoChoSettings& s,
                                                        const exec::RunCache& cache, bool& failed, int& exit_code) {
  failed = false;
  if (s.protocol != design::DemoChoProtocol::Incremental || (o.output.empty() && o.cache.empty())) return std::nullopt;
  store::RunCacheFile file(cache_path(o, o.output));
  std::string error;
  if (!file.start(cache, error)) {
    std::cerr << "studio: " << error << "\n";
    exit_code = kExitIo;
    failed = true;
    return std::nullopt;
  }
  return file;
}

void demo_cho(const DesignOptions& o, const Arena& arena, const DesignPools& pools, int& exit_code) {
  exec::Evaluator& pool = pools.design;
  const design::DemoChoSettings settings = demo_cho_settings(o, arena);
  const std::string arena_json = write_arena_json(arena);
  DesignContext context{arena.mission.name, arena.mission.objective, o.seed, 0, std::nullopt, text_digest(arena_json)};
  context.arena_json = arena_json;
  context.robust_model_json = pools.robust_model_json;
  exec::RunCache cache(
      exec::run_scope(arena, context.arena_digest, design::position_samples(settings.features_over), pools.reality_digest()));
  std::optional<DemoChoFile> earlier;
  if (!o.resume.empty()) {
    earlier = earlier_design_or_report(o, arena, pool, settings, context, cache, exit_code);
    if (!earlier) return;
    context.seconds = earlier->context.seconds;
  }
  bool failed = false;
  auto cache_file = cache_file_or_report(o, settings, cache, failed, exit_code);
  if (failed) return;
  DesignReport report(o.json_lines, exec::ControllerKind::Pfsm);
  design::DemoChoResult so_far = earlier ? earlier->result : design::DemoChoResult{};
  so_far.epsilon = design::demo_cho_epsilon(arena, settings);
  DemoChoCheckpoint checkpoint(report, o.output, settings, context, so_far, &cache, cache_file ? &*cache_file : nullptr);
  const auto start = std::chrono::steady_clock::now();
  design::DemoChoResult result;
  if (!run_reporting_errors(o, report, exit_code, [&] {
        result = design::demonstration_cho(arena, pool, settings, &checkpoint, earlier ? &earlier->result : nullptr, &cache);
      }))
    return;
  const double seconds = seconds_since(start);
  context.seconds += seconds;
  // Iteration 0 is the random PFSM_0: N iterations make N + 1 events.
  const int iterations = result.events.empty() ? 0 : result.events.back().iteration;
  std::string summary = result.best_design.empty()
                            ? ""
                            : "fsm-config: " + result.best_design + "\nbest t " + format_rounded(result.best_t, 4) + " after " +
                                  std::to_string(iterations) + (iterations == 1 ? " iteration, " : " iterations, ") +
                                  std::to_string(result.runs_used) + " runs in " + format_rounded(context.seconds, 1) + " s" +
                                  (result.stopped ? "" : "; it " + end_text(result)) + "\n";
  bool stopped = result.stopped;
  summary += add_held_out_score(o, pools.design_model, exec::ControllerKind::Pfsm, result.best_design, context, stopped);
  context.simplified_best = control::simplified_fsm_config(result.best_design, arena);
  if (o.portfolio > 0 && !result.events.empty()) {
    std::ostringstream table;
    auto entries = report_portfolio(result, arena, {o.portfolio, 10, 10, 1}, o.arena, table, exit_code);
    if (!entries) return;
    context.portfolio = std::move(*entries);
    summary += "the " + std::to_string(context.portfolio.size()) + " most different good designs (--portfolio):\n" + table.str();
  }
  conclude(o, report, write_demo_cho_json(result, settings, context), stopped, summary, exit_code);
}

void objective_design(const DesignOptions& o, const Arena& arena, const missions::ObjectiveInfo& info, const DesignPools& pools,
                      int& exit_code) {
  exec::Evaluator& pool = pools.design;
  const design::DesignSettings settings{o.budget, o.seed, info.direction, *design::race_test_named(o.test_type)};
  const bool chocolate = o.method == "chocolate";
  DesignReport report(o.json_lines, chocolate ? exec::ControllerKind::Pfsm : exec::ControllerKind::Evostick);
  const auto start = std::chrono::steady_clock::now();
  design::DesignResult result;
  if (!run_reporting_errors(o, report, exit_code, [&] {
        result = chocolate ? design::design_chocolate(pool, settings, &report) : design::design_evostick(pool, settings, &report);
      }))
    return;
  const double seconds = seconds_since(start);
  const std::string arena_json = write_arena_json(arena);
  DesignContext context{arena.mission.name, arena.mission.objective, o.seed, seconds, std::nullopt, text_digest(arena_json)};
  context.arena_json = arena_json;
  context.robust_model_json = pools.robust_model_json;
  std::string summary;
  if (result.best.controller.empty())
    std::cerr << "studio: stopped before any controller was assessed; the result holds no design\n";
  else
    summary = (chocolate ? "fsm-config: " : "weights: ") + result.best.controller + "\nestimated score " +
              format_rounded(result.best.mean_score, 2) + " over " + std::to_string(result.best.runs) + " runs; " +
              std::to_string(result.budget_used) + " of " + std::to_string(result.budget) + " runs in " +
              format_rounded(seconds, 1) + " s\n";
  bool stopped = result.stopped;
  summary += add_held_out_score(o, pools.design_model, result.kind, result.best.controller, context, stopped);
  if (chocolate) context.simplified_best = control::simplified_fsm_config(result.best.controller, arena);
  conclude(o, report, write_design_json(result, context), stopped, summary, exit_code);
}

void design(DesignOptions o, int& exit_code) {
  if (o.output.empty() && !o.json_lines) {
    std::cerr << "studio: design needs -o FILE, or --json-lines to have the result on stdout\n";
    exit_code = kExitBadInput;
    return;
  }
  if (o.evaluate > 0 && o.evaluate_seed > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(o.evaluate - 1)) {
    std::cerr << "studio: --evaluate-seed " << o.evaluate_seed << " leaves no room for " << o.evaluate << " consecutive seeds\n";
    exit_code = kExitUsage;
    return;
  }
  // A resumed design's result carries the arena it ran on.
  if (o.arena.empty()) o.arena = o.resume;
  if (o.arena.empty()) {
    std::cerr << "studio: design needs an ARENA (or --resume RESULT, which records its arena)\n";
    exit_code = kExitUsage;
    return;
  }
  auto arena = load_or_report(o.arena, exit_code);
  if (!arena) return;
  if (!o.objective.empty()) arena->mission.objective = o.objective;
  if (o.length_s > 0) arena->mission.length_s = o.length_s;
  if (o.robots > 0) arena->mission.robots = o.robots;
  if (!valid_or_report(o.arena, *arena, exit_code)) return;
  if (o.features_over.empty())
    o.features_over = design::feature_timing_name(
        design::default_features_over(*design::demo_cho_protocol_named(o.protocol), arena->mission.demonstrations_hold));
  const missions::ObjectiveInfo* info = missions::find_objective(arena->mission.objective);
  const bool demo = o.method == "demo-cho";
  if (!demo && !o.resume.empty()) {
    std::cerr << "studio: --resume goes on with a Demonstration-Cho design; a " << o.method << " design starts over\n";
    exit_code = kExitUsage;
    return;
  }
  if (demo && arena->demonstrations.empty()) {
    std::cerr << "studio: " << o.arena << ": the arena has no demonstration; Demonstration-Cho learns from them\n";
    exit_code = kExitBadInput;
    return;
  }
  if (!info && (!demo || o.evaluate > 0)) {
    std::cerr << "studio: " << o.arena << ": "
              << (arena->mission.objective.empty() ? "the arena names no objective" : "unknown objective '" + arena->mission.objective + "'")
              << (demo ? "; --evaluate scores the design on it" : "") << " (choose one with --objective)\n";
    exit_code = kExitBadInput;
    return;
  }
  exec::SimulationTarget target{*arena, info ? arena->mission.objective : "", sim::settings_for(*arena)};
  if (demo) target.settings.position_samples = design::position_samples(*design::feature_timing_named(o.features_over));
  std::string robust_model_json;
  if (o.robust) {
    auto model = load_reality_model_or_report(o.reality_model, *arena, exit_code);
    if (!model) return;
    robust_model_json = write_reality_model_json(*model);
    target.reality_model = std::move(model);
  }
  const auto pool = evaluator_or_report(o, target, exit_code);
  if (!pool) return;
  StopOnSignals stop(*pool);
  exec::PseudoRealityEvaluator robust_pool(*pool);
  const DesignPools pools{o.robust ? static_cast<exec::Evaluator&>(robust_pool) : *pool, *pool, robust_model_json};
  if (demo)
    demo_cho(o, *arena, pools, exit_code);
  else
    objective_design(o, *arena, *info, pools, exit_code);
  if (distributed(*pool)) std::cerr << "studio: the runs went to " << describe(*pool) << "\n";
}

}  // namespace

void add_design(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("design",
                                 "Design a controller: for the arena's objective (AutoMoDe-Chocolate, EvoStick) "
                                 "or from its demonstrations (Demonstration-Cho)");
  auto o = std::make_shared<DesignOptions>();
  cmd->add_option("ARENA", o->arena,
                  "The arena (.json, .argos, - for stdin, or a design result: the arena it records); with --resume, "
                  "default: the resumed result's");
  cmd->add_option("--method", o->method, "chocolate (Objective-Cho), evostick (Objective-Evo) or demo-cho (Demonstration-Cho)")
      ->check(CLI::IsMember({"chocolate", "evostick", "demo-cho"}))
      ->capture_default_str();
  cmd->add_option("--iterations", o->iterations, "demo-cho: iterations N")->check(CLI::Range(1, 10000))->capture_default_str();
  cmd->add_option("--features", o->features,
                  "demo-cho: final (thesis eq. 6.4-6.6), patches (6.2-6.3) or hungarian (6.1)")
      ->check(CLI::IsMember(design::feature_kind_names()))
      ->capture_default_str();
  cmd->add_option("--features-over", o->features_over,
                  "demo-cho: a run's features are its final state's (end, the thesis's), their mean over the run (run) or over "
                  "its second half (late); default: end for --protocol thesis; for incremental, run, or late when the "
                  "arena's demonstrations hold at-the-end")
      ->check(CLI::IsMember(design::feature_timing_names()));
  cmd->add_option("--test-type", o->test_type,
                  "chocolate, demo-cho: irace's race test: F-test (F-race, as AutoMoDe) or a t-test (what is best on average)")
      ->check(CLI::IsMember(design::race_test_names()))
      ->capture_default_str();
  cmd->add_option("--budget", o->budget, "Simulation runs the design may use (demo-cho: per iteration; incremental: runs the cache answers cost none)")->check(CLI::Range(10, 10000000))->capture_default_str();
  cmd->add_option("--seed", o->seed, "The design's seed")->capture_default_str();
  cmd->add_option("-o,--output", o->output, "The result file (JSON) to write (required unless --json-lines)");
  cmd->add_flag("--json-lines", o->json_lines,
                "Write progress, each iteration's event and finally the result to stdout, one JSON object per line");
  cmd->add_option("--objective", o->objective, "The objective (default: the arena's)");
  cmd->add_option("--length", o->length_s, "Run length in seconds (default: the arena's)")->check(CLI::Range(0.1, 86400.0));
  cmd->add_option("--robots", o->robots, "Number of robots (default: the arena's; demo-cho: the demonstrations' count)")->check(CLI::Range(1, 1000));
  cmd->add_option("--evaluate", o->evaluate,
                  "Score the final controller on N runs the design never saw (irace's own estimate is optimistic)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--evaluate-seed", o->evaluate_seed,
                  "The first of --evaluate's consecutive seeds (as studio simulate --seed S --runs N)")
      ->capture_default_str();
  cmd->add_option("--protocol", o->protocol,
                  "demo-cho: incremental (one run cache, one search over the iterations, an end once t stops falling) or "
                  "thesis (the thesis's loop: every iteration from nothing); docs/design.md, \"Two protocols\"")
      ->check(CLI::IsMember(design::demo_cho_protocol_names()))
      ->capture_default_str();
  cmd->add_option("--epsilon", o->epsilon,
                  "demo-cho incremental: end when t <= epsilon; a design closer to the demonstrations than the lowest-t one by more than "
                  "epsilon is the best (default: the demonstrations' standard error)")
      ->check(CLI::Range(0.0, 1e9));
  cmd->add_option("--patience", o->patience, "demo-cho incremental: end after this many iterations with no lower t (0: never)")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  cmd->add_option("--restarts", o->restarts,
                  "demo-cho incremental: where --patience would end the design, start a new line this many times: a race "
                  "from uniform samples, which later iterations continue (docs/design.md, \"Restarts\")")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  cmd->add_flag("--no-cache", o->no_cache,
                "demo-cho incremental, for tests: simulate every run the cache would answer, and check it is the same");
  cmd->add_option("--cache", o->cache,
                  "demo-cho incremental: the run cache file, saved after every iteration and read by --resume "
                  "(default: the result file with the extension .runs)");
  cmd->add_option("--resume", o->resume,
                  "demo-cho: go on with the design in this result file, on the arena it records, with the same --budget, "
                  "--seed, --features, --features-over, --test-type and --protocol (and its run cache, --cache); a larger "
                  "--iterations, --patience or --restarts extends a finished one; -o may name the same file");
  cmd->add_option("--portfolio", o->portfolio,
                  "demo-cho: then report the K most different good designs, told apart by their features, each with its medians in "
                  "the design model and in 10 pseudo-realities (as studio portfolio), and record them in the result")
      ->check(CLI::Range(0, 100));
  cmd->add_flag("--robust", o->robust,
                "Design for the reality gap: each run in the pseudo-reality its seed draws from the reality model, so an "
                "instance is a seed and a pseudo-reality (docs/reality.md); --evaluate still scores in the design model");
  cmd->add_option("--reality-model", o->reality_model,
                  "With --robust: the reality model file (docs/reality.md; default: the arena's \"reality_model\", else the studio's, "
                  "assets/reality/e-puck.json)")
      ->check(CLI::ExistingFile);
  add_evaluator_options(*cmd, o->evaluation);
  cmd->callback([o, &exit_code] {
    if (o->portfolio > 0 && o->method != "demo-cho") {
      std::cerr << "studio: --portfolio is Demonstration-Cho's (its iterations' designs are told apart by their features)\n";
      exit_code = kExitUsage;
      return;
    }
    if (!o->reality_model.empty() && !o->robust) {
      std::cerr << "studio: --reality-model is for --robust designs (studio assess --model assesses in one)\n";
      exit_code = kExitUsage;
      return;
    }
    design(*o, exit_code);
  });

  auto* parameters = app.add_subcommand("irace-parameters",
                                        "Print the AutoMoDe-Chocolate design space as an irace R package parameter file");
  parameters->callback([] { std::cout << write_irace_parameters(design::chocolate_space()); });
}

}  // namespace sms::cli
