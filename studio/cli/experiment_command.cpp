#include "studio/cli/experiment_command.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "core/exec/simulation_target.hpp"
#include "core/arena/presets.hpp"
#include "core/design/experiment.hpp"
#include "core/formats/experiment_files.hpp"
#include "core/formats/arena_json.hpp"
#include "core/formats/number_text.hpp"
#include "core/formats/text_digest.hpp"
#include "core/missions/catalog.hpp"
#include "studio/cli/arena_files.hpp"
#include "studio/cli/commands.hpp"
#include "studio/cli/evaluator_choice.hpp"
#include "studio/cli/experiment_assessment.hpp"
#include "studio/cli/experiment_report.hpp"
#include "studio/cli/reality_model_file.hpp"
#include "studio/cli/resume_mismatch.hpp"
#include "studio/cli/stop_on_signals.hpp"
#include "studio/store/run_cache_store.hpp"

namespace sms::cli {

namespace fs = std::filesystem;

namespace {

struct ExperimentOptions {
  std::string mission, output;
  design::ExperimentSettings settings;
  EvaluatorOptions evaluation;
  std::string test_type = "F-test", features = "final", features_over;  // features_over empty: each protocol's
  std::vector<std::string> methods = design::all_experiment_methods();
  double length_s = 0;
  bool resume = false;
  ExperimentAssessOptions assess;
};

// The runs of the incremental Demonstration-Cho design the experiment is in the middle of.
fs::path in_progress_runs(const ExperimentOptions& o) { return fs::path(o.output) / "in-progress.runs"; }

std::string epsilon_text(const std::optional<double>& epsilon) { return epsilon ? format_number(*epsilon) : "(the demonstrations')"; }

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

// Why the experiment saved in `file` cannot be continued with these settings; empty if it can.
std::string experiment_mismatch(const ExperimentFile& file, const design::ExperimentSettings& s, const ExperimentHeader& header) {
  const design::ExperimentSettings& was = file.settings;
  if (!file.retired.empty()) return design::resume_refusal(file.retired);
  const auto resumable = [](const design::ExperimentSettings& e, const std::string& digest) {
    return ResumableSettings{digest, e.budget, e.seed, e.features, e.incremental_features_over, e.race_test};
  };
  if (const std::string why = resume_mismatch(resumable(was, file.header.arena_digest), resumable(s, header.arena_digest)); !why.empty())
    return why;
  if (was.thesis_features_over != s.thesis_features_over)
    return setting_differs("--features-over (demo-cho-thesis)", std::string(design::feature_timing_name(was.thesis_features_over)),
                           std::string(design::feature_timing_name(s.thesis_features_over)));
  if (was.iterations != s.iterations) return setting_differs("--iterations", std::to_string(was.iterations), std::to_string(s.iterations));
  if (was.evaluation_runs != s.evaluation_runs)
    return setting_differs("--evaluation-runs", std::to_string(was.evaluation_runs), std::to_string(s.evaluation_runs));
  if (was.patience != s.patience) return setting_differs("--patience", std::to_string(was.patience), std::to_string(s.patience));
  if (was.restarts != s.restarts) return setting_differs("--restarts", std::to_string(was.restarts), std::to_string(s.restarts));
  if (was.epsilon != s.epsilon) return setting_differs("--epsilon", epsilon_text(was.epsilon), epsilon_text(s.epsilon));
  for (const auto& d : file.result.designs)
    if (std::find(s.methods.begin(), s.methods.end(), d.method) == s.methods.end())
      return "it holds " + d.method + " designs, which --methods " + design::method_list(s.methods) +
             " would drop (list the methods it has: " + design::method_list(was.methods) + ")";
  if (const auto& running = file.result.in_progress;
      running && std::find(s.methods.begin(), s.methods.end(), running->method) == s.methods.end())
    return "it is in the middle of a " + running->method + " design, which --methods " + design::method_list(s.methods) + " leaves out";
  for (const auto& d : file.result.designs)
    if (d.design > s.designs)
      return "it holds design " + std::to_string(d.design) + " of each method, which --designs " + std::to_string(s.designs) +
             " would drop (give at least --designs " + std::to_string(was.designs) + ")";
  return "";
}

// An experiment.json, or nullopt after saying why it cannot be read.
std::optional<ExperimentFile> read_experiment_or_report(const fs::path& path, int& exit_code) {
  std::string error;
  const auto text = read_text_file(path, error);
  auto file = text ? read_experiment_json(*text, error) : std::nullopt;
  if (!file) {
    std::cerr << "studio: " << (text ? path.string() + ": " : "") << error << "\n";
    exit_code = text ? kExitBadInput : kExitIo;
  }
  return file;
}

// The designs an earlier run left in the output directory (and the Demonstration-Cho design it
// was in the middle of), or nullopt after reporting why this run must not go on there. Without --resume an existing experiment is never overwritten.
std::optional<design::ExperimentResult> earlier_designs(const ExperimentOptions& o, const ExperimentHeader& header, int& exit_code) {
  const fs::path saved = fs::path(o.output) / "experiment.json";
  if (!fs::exists(saved)) {
    if (o.resume) std::cerr << "studio: " << o.output << " holds no experiment yet; starting one\n";
    return design::ExperimentResult{};
  }
  const auto file = read_experiment_or_report(saved, exit_code);
  if (!file) return std::nullopt;
  if (!o.resume) {
    std::cerr << "studio: " << o.output << " already holds an experiment (" << file->result.designs.size()
              << " designs); --resume goes on with it, or choose another directory\n";
    exit_code = kExitBadInput;
    return std::nullopt;
  }
  if (const std::string why = experiment_mismatch(*file, o.settings, header); !why.empty()) {
    std::cerr << "studio: cannot resume the experiment in " << o.output << ": " << why << "\n";
    exit_code = kExitBadInput;
    return std::nullopt;
  }
  const auto& running = file->result.in_progress;
  std::cerr << "studio: resuming " << o.output << ": " << file->result.designs.size() << (file->result.designs.size() == 1 ? " design" : " designs")
            << " done"
            << (running && !running->so_far.events.empty()
                    ? ", and Demonstration-Cho design " + std::to_string(running->design) + " (" + running->method + ") after its iteration " +
                          std::to_string(running->so_far.events.back().iteration)
                    : "")
            << "\n";
  return file->result;
}

// The runs the incremental design in progress had made, cut where its last iteration recorded;
// nullopt after saying why they cannot be read (none needed: an empty cache).
std::optional<exec::RunCache> in_progress_cache(const ExperimentOptions& o, const design::ExperimentResult& earlier, const exec::RunScope& scope,
                                                int& exit_code) {
  const auto& running = earlier.in_progress;
  if (!running || running->method != "demo-cho" || running->so_far.events.empty()) return exec::RunCache(scope);
  std::string error;
  auto cache = store::read_run_cache_file(in_progress_runs(o), static_cast<std::size_t>(running->so_far.events.back().cache_runs), scope, error);
  if (!cache)
    std::cerr << "studio: cannot resume Demonstration-Cho design " << running->design << " of " << o.output << ": " << error
              << " (the incremental protocol needs the runs it had made)\n";
  if (!cache) exit_code = kExitBadInput;
  return cache;
}

// Writes the four files; false after reporting a failure.
bool save(const fs::path& dir, const design::ExperimentResult& result, const design::ExperimentSettings& settings,
          const ExperimentHeader& header, int& exit_code) {
  return write_or_report(dir / "scores.csv", write_experiment_scores_csv(result), exit_code) &&
         write_or_report(dir / "t_curves.csv", write_experiment_t_curves_csv(result), exit_code) &&
         write_or_report(dir / "summary.csv", write_experiment_summary_csv(result), exit_code) &&
         write_or_report(dir / "experiment.json", write_experiment_json(result, settings, header), exit_code);
}

// Checks what run_experiment would check, before a directory is made and hours are spent.
bool runnable_or_report(const ExperimentOptions& o, const Arena& arena, int& exit_code) {
  if (missions::find_objective(arena.mission.objective) && !arena.demonstrations.empty()) return true;
  std::cerr << "studio: " << o.mission << ": "
            << (arena.demonstrations.empty() ? "the arena has no demonstration for Demonstration-Cho"
                                             : "the experiment scores designs on the mission's objective, and the arena names none")
            << "\n";
  exit_code = kExitBadInput;
  return false;
}

// Saves the experiment after every design and every Demonstration-Cho iteration: the running
// incremental design's runs first, then the files that count them; each design's wall time
// goes to timings.csv.
class Saving final : public ExperimentSaver {
 public:
  Saving(const ExperimentOptions& o, const ExperimentHeader& header, exec::Evaluator& pool, int& exit_code)
      : o_(o), header_(header), pool_(pool), exit_code_(exit_code), runs_(in_progress_runs(o)) {}

  void design_done(const design::ExperimentResult& so_far, double seconds) override {
    const design::DesignOutcome& d = so_far.designs.back();
    append_timing(d.method + "," + std::to_string(d.design) + "," + format_rounded(seconds, 1) + "\n");
    save(so_far);
    std::error_code ignored;
    fs::remove(runs_.path(), ignored);  // no design is in progress: its runs are not needed again
    running_design_ = 0;
  }
  void iteration_done(const design::ExperimentResult& so_far, const exec::RunCache* runs) override {
    if (runs && ok_) {
      std::string error;
      const int design = so_far.in_progress->design;
      if (!(design == running_design_ ? runs_.append(*runs, error) : runs_.start(*runs, error))) {
        std::cerr << "studio: " << error << "\n";
        exit_code_ = kExitIo;
        stop();
        return;
      }
      running_design_ = design;
    }
    save(so_far);
  }
  bool ok() const { return ok_; }

 private:
  void save(const design::ExperimentResult& so_far) {
    if (ok_ && !cli::save(o_.output, so_far, o_.settings, header_, exit_code_)) stop();
  }
  void stop() {
    ok_ = false;
    pool_.request_stop();
  }
  void append_timing(const std::string& line) {
    const fs::path path = fs::path(o_.output) / "timings.csv";
    const bool fresh = !fs::exists(path);
    std::ofstream out(path, std::ios::app);
    if (fresh) out << "method,design,seconds\n";
    out << line;
  }

  const ExperimentOptions& o_;
  const ExperimentHeader& header_;
  exec::Evaluator& pool_;
  int& exit_code_;
  store::RunCacheFile runs_;
  int running_design_ = 0;
  bool ok_ = true;
};

// Runs the designs still to run, saving all of them after each; the result, or nullopt after
// reporting a failure (the designs done before it are saved).
std::optional<design::ExperimentResult> run_saving(const ExperimentOptions& o, const Arena& arena, const ExperimentHeader& header,
                                                   const design::ExperimentResult& earlier, int& exit_code) {
  try {
    // The run cache is the incremental design's; the evaluator keeps what every method needs.
    const int samples = design::position_samples(o.settings.incremental_features_over);
    auto cache = in_progress_cache(o, earlier, exec::run_scope(arena, header.arena_digest, samples), exit_code);
    if (!cache) return std::nullopt;
    sim::RunSettings run = sim::settings_for(arena);
    run.position_samples = design::experiment_position_samples(o.settings);
    const auto pool = make_evaluator({arena, arena.mission.objective, run}, o.evaluation);
    StopOnSignals stop(*pool);
    Saving saving(o, header, *pool, exit_code);
    ExperimentReport report(stderr, &saving);
    const auto* running = earlier.in_progress ? &*earlier.in_progress : nullptr;
    design::ExperimentResult result = design::run_experiment(arena, *pool, o.settings, &report, earlier.designs, running, &*cache);
    const bool saved = saving.ok();
    report.finish();
    if (distributed(*pool)) std::cerr << "studio: the runs went to " << describe(*pool) << "\n";
    if (!saved) return std::nullopt;
    if (result.stopped && !save(o.output, result, o.settings, header, exit_code)) return std::nullopt;
    return result;
  } catch (const design::CannotResume& e) {
    std::cerr << "studio: " << (fs::path(o.output) / "experiment.json").string() << ": the design in progress: " << e.what() << "\n";
    exit_code = kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "studio: " << o.mission << ": " << e.what() << "\n";
    exit_code = kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "studio: the experiment failed: " << e.what() << " (the designs done before are in " << o.output
              << "; --resume goes on from them)\n";
    exit_code = kExitFailure;
  }
  return std::nullopt;
}

void experiment(ExperimentOptions o, int& exit_code) {
  auto arena = mission_arena(o.mission, exit_code);
  if (!arena) return;
  if (o.features_over.empty())
    o.settings.incremental_features_over =
        design::default_features_over(design::DemoChoProtocol::Incremental, arena->mission.demonstrations_hold);
  if (o.length_s > 0) arena->mission.length_s = o.length_s;
  if (!valid_or_report(o.mission, *arena, exit_code) || !runnable_or_report(o, *arena, exit_code)) return;
  const ExperimentHeader header{arena->mission.name, arena->mission.objective, text_digest(write_arena_json(*arena))};
  // A reality model that does not read is refused before the designs, not after them.
  if (o.assess.realities > 0 && !load_reality_model_or_report(o.assess.reality_model, *arena, exit_code)) return;
  const auto earlier = earlier_designs(o, header, exit_code);
  if (!earlier) return;
  std::error_code ec;
  fs::create_directories(o.output, ec);
  if (ec) {
    std::cerr << "studio: cannot create " << o.output << ": " << ec.message() << "\n";
    exit_code = kExitIo;
    return;
  }
  const auto result = run_saving(o, *arena, header, *earlier, exit_code);
  if (!result) return;
  const std::size_t total = o.settings.methods.size() * static_cast<std::size_t>(o.settings.designs);
  if (result->stopped) {
    std::cerr << "studio: stopped after " << result->designs.size() << " of " << total << " designs; they are in " << o.output
              << ", and the same command with --resume runs the rest\n";
    exit_code = 130;
    return;
  }
  // Saved after each design in the order they came; now in the protocol's.
  if (!save(o.output, *result, o.settings, header, exit_code)) return;
  std::cout << summary_table(*result) << "wrote " << result->designs.size() << " designs to " << o.output
            << " (scores.csv, summary.csv, t_curves.csv, experiment.json; wall times in timings.csv)\n";
  if (o.assess.realities > 0) {
    ExperimentAssessOptions assess = o.assess;
    assess.threads = o.evaluation.threads;
    assess_experiment(assess, *arena, *result, o.output, exit_code);
  }
}

// "; Demonstration-Cho design 3 is at its iteration 12 (--resume goes on from there)", or "".
std::string in_progress_text(const design::ExperimentResult& result) {
  const auto& running = result.in_progress;
  if (!running || running->so_far.events.empty()) return "";
  return "; Demonstration-Cho design " + std::to_string(running->design) + " (" + running->method + ") is at its iteration " +
         std::to_string(running->so_far.events.back().iteration) + " (--resume goes on from there)";
}

struct SummaryOptions {
  std::string input, arena;
  bool csv = false;
  int rescore_runs = 0;  // 0: the experiment's own scores
  std::uint64_t rescore_seed = 100000;
  double length_s = 0;  // the run length the experiment had, when not its arena's
  EvaluatorOptions evaluation;
};

// The arena the experiment ran on: --arena, or the preset of its name as it was then.
std::optional<Arena> experiment_arena(const SummaryOptions& o, const ExperimentHeader& header, int& exit_code) {
  const std::string& named = o.arena.empty() ? header.arena : o.arena;
  std::optional<Arena> arena = o.arena.empty() ? preset_as_recorded(header.arena, header.arena_digest) : mission_arena(o.arena, exit_code);
  if (arena && o.length_s > 0) arena->mission.length_s = o.length_s;
  if (!arena) {
    if (o.arena.empty()) {
      std::cerr << "studio: " << o.input << ": it ran on the arena '" << header.arena
                << "', which is no preset as it was then: give it with --arena (and --length if the experiment had one)\n";
      exit_code = kExitBadInput;
    }
    return std::nullopt;
  }
  if (!header.arena_digest.empty() && text_digest(write_arena_json(*arena)) != header.arena_digest) {
    std::cerr << "studio: " << named << " is not the arena the experiment in " << o.input << " ran on (another fingerprint; --length if the experiment had one)\n";
    exit_code = kExitBadInput;
    return std::nullopt;
  }
  if (!valid_or_report(named, *arena, exit_code)) return std::nullopt;
  return arena;
}

// Every design scored again on the same --rescore runs, each listed with its own score.
std::optional<design::ExperimentResult> rescore(const SummaryOptions& o, const ExperimentFile& file, int& exit_code) {
  const auto arena = experiment_arena(o, file.header, exit_code);
  if (!arena) return std::nullopt;
  try {
    const auto pool = make_evaluator({*arena, arena->mission.objective, sim::settings_for(*arena)}, o.evaluation);
    StopOnSignals stop(*pool);
    design::ExperimentResult again = design::rescored(file.result, *pool, o.rescore_runs, o.rescore_seed);
    if (!o.csv)
      for (std::size_t i = 0; i < again.designs.size(); ++i)
        std::cout << again.designs[i].method << " " << again.designs[i].design << ": " << format_rounded(again.designs[i].score, 2)
                  << " (the experiment's " << format_rounded(file.result.designs[i].score, 2) << ")\n";
    return again;
  } catch (const exec::Cancelled&) {
    std::cerr << "studio: stopped\n";
    exit_code = 130;
  } catch (const std::exception& e) {
    std::cerr << "studio: " << o.input << ": the designs could not be run: " << e.what() << "\n";
    exit_code = kExitFailure;
  }
  return std::nullopt;
}

// `studio summary EXPERIMENT`: the table of an experiment's scores per method (with
// --rescore, of its designs scored again on the same runs).
void summary(const SummaryOptions& o, int& exit_code) {
  const fs::path path = fs::is_directory(o.input) ? fs::path(o.input) / "experiment.json" : fs::path(o.input);
  const auto file = read_experiment_or_report(path, exit_code);
  if (!file) return;
  if (file->result.designs.empty()) {
    std::cerr << "studio: " << path.string() << ": the experiment has no designs yet" << in_progress_text(file->result) << "\n";
    exit_code = kExitBadInput;
    return;
  }
  std::optional<design::ExperimentResult> again;
  if (o.rescore_runs > 0 && !(again = rescore(o, *file, exit_code))) return;
  const design::ExperimentResult& scored = again ? *again : file->result;
  if (o.csv) {
    std::cout << write_experiment_summary_csv(scored);
    return;
  }
  const auto& s = file->settings;
  std::cout << file->header.arena << " (" << file->header.objective << "): " << file->result.designs.size() << " of "
            << s.methods.size() * static_cast<std::size_t>(s.designs)
            << " designs, " << s.iterations << " iterations, budget " << s.budget << ", " << s.evaluation_runs
            << (s.evaluation_runs == 1 ? " evaluation run" : " evaluation runs") << " each, seed " << s.seed
            << (s.race_test == design::RaceTest::Friedman ? "" : ", irace's " + std::string(design::race_test_name(s.race_test)) + " race")
            << (file->result.stopped ? " (stopped)" : "") << in_progress_text(file->result) << "\n";
  if (again)
    std::cout << "scores: each design's mean over " << o.rescore_runs << " runs, seeds " << o.rescore_seed << ".."
              << o.rescore_seed + static_cast<std::uint64_t>(o.rescore_runs) - 1 << ", the same for every design\n";
  std::cout << summary_table(scored);
}

}  // namespace

void add_experiment(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("experiment",
                                 "Run the thesis's protocol: K designs per method (demo-cho with the incremental protocol, "
                                 "demo-cho-thesis with the thesis's loop, chocolate, evostick), each scored on the mission's objective");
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
  cmd->add_option("--methods", o->methods,
                  "The methods to run, comma-separated (each runs its designs with the seeds it has in the full experiment, so "
                  "a method run alone matches the others' designs of another experiment; --resume may add methods)")
      ->delimiter(',')
      ->check(CLI::IsMember(design::all_experiment_methods()))
      ->capture_default_str();
  cmd->add_option("--test-type", o->test_type,
                  "irace's race test in Objective-Cho and Demonstration-Cho: F-test (AutoMoDe's), t-test, "
                  "t-test-bonferroni or t-test-holm")
      ->check(CLI::IsMember(design::race_test_names()))
      ->capture_default_str();
  cmd->add_option("--length", o->length_s, "Run length in seconds (default: the mission's)")->check(CLI::Range(0.1, 86400.0));
  cmd->add_option("--features", o->features, "both demo-cho methods: the feature kind (as studio design --features)")
      ->check(CLI::IsMember(design::feature_kind_names()))
      ->capture_default_str();
  cmd->add_option("--features-over", o->features_over,
                  "both demo-cho methods: end (the final state's features), run (their mean over the run) or late (over its "
                  "second half; as studio design --features-over); default: end for demo-cho-thesis, and for demo-cho "
                  "run, or late when the mission's demonstrations hold at-the-end")
      ->check(CLI::IsMember(design::feature_timing_names()));
  cmd->add_option("--epsilon", o->settings.epsilon, "demo-cho: end when t <= epsilon (default: the demonstrations' standard error)")
      ->check(CLI::Range(0.0, 1e9));
  cmd->add_option("--patience", o->settings.patience, "demo-cho: end after this many iterations with no lower t (0: never)")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  cmd->add_option("--restarts", o->settings.restarts,
                  "demo-cho: where --patience would end a design, start over this many times with a fresh race (as "
                  "studio design --restarts)")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  add_evaluator_options(*cmd, o->evaluation);
  cmd->add_option("-o,--output", o->output,
                  "The directory to write scores.csv, summary.csv, t_curves.csv and experiment.json to (after every design)")
      ->required();
  cmd->add_flag("--resume", o->resume,
                "Go on with the experiment already in the output directory: its designs are kept, a Demonstration-Cho "
                "design it was in goes on after its last iteration, the rest are run (the same settings are required; "
                "the result equals an uninterrupted run's)");
  cmd->add_option("--assess", o->assess.realities,
                  "Then score every design in the design model and in K pseudo-realities (as studio assess): assessment.json, "
                  "and boxplot-reality.png with each method in both side by side (docs/reality.md); with --resume, of a "
                  "finished experiment too")
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--assess-runs", o->assess.runs, "--assess: runs in the design model and in each pseudo-reality")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--assess-seed", o->assess.seed, "--assess: the runs' first seed, and the pseudo-realities' draw")->capture_default_str();
  cmd->add_option("--reality-model", o->assess.reality_model, "--assess: the reality model file (default: the arena's, else the studio's)")
      ->check(CLI::ExistingFile);
  cmd->callback([o, &exit_code] {
    o->settings.race_test = *design::race_test_named(o->test_type);  // CLI11 checked the names
    o->settings.features = *design::feature_kind_named(o->features);
    if (!o->features_over.empty())
      o->settings.incremental_features_over = o->settings.thesis_features_over = *design::feature_timing_named(o->features_over);
    if (const std::string why = design::experiment_methods_problem(o->methods); !why.empty()) {
      std::cerr << "studio: --methods: " << why << "\n";
      exit_code = kExitBadInput;
      return;
    }
    o->settings.methods = o->methods;
    experiment(*o, exit_code);
  });

  auto* table = app.add_subcommand("summary", "An experiment's scores per method: designs, median and its notch, hinges, min, max");
  auto s = std::make_shared<SummaryOptions>();
  table->add_option("EXPERIMENT", s->input, "The directory studio experiment wrote (or its experiment.json)")->required();
  table->add_flag("--csv", s->csv, "Print summary.csv's columns instead of a table");
  auto* rescore = table->add_option("--rescore", s->rescore_runs,
                    "Score every design again on N runs, the same seeds for every design (the experiment's own scoring gives "
                    "each design its own few), and summarise those scores; the experiment is not changed")
      ->check(CLI::Range(1, 100000));
  table->add_option("--rescore-seed", s->rescore_seed, "The first of --rescore's seeds (consecutive, as studio simulate --seed S --runs N)")
      ->capture_default_str()
      ->needs(rescore);
  table->add_option("--arena", s->arena,
                    "--rescore: the arena the experiment ran on, a preset or a file (default: the preset of its name, as it was "
                    "when the experiment ran)")
      ->needs(rescore);
  table->add_option("--length", s->length_s, "--rescore: the run length the experiment had, when it was given one with --length")
      ->check(CLI::Range(0.1, 86400.0))
      ->needs(rescore);
  add_evaluator_options(*table, s->evaluation);
  table->callback([s, &exit_code] { summary(*s, exit_code); });
}

}  // namespace sms::cli
