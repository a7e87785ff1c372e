// How a job's design runs (job_runs.hpp): JobManager::run_here and run_launched, and the
// stop hook that makes either stoppable.
#include "studio/server/job_runs.hpp"

#include <chrono>

#include "core/control/pfsm_simplify.hpp"
#include "core/design/held_out.hpp"
#include "core/exec/pseudo_reality_evaluator.hpp"
#include "core/exec/thread_pool_evaluator.hpp"
#include "core/formats/arena_json.hpp"
#include "core/formats/design_json.hpp"
#include "core/formats/json_fields.hpp"
#include "core/formats/number_text.hpp"
#include "core/formats/reality_model_json.hpp"
#include "core/formats/text_digest.hpp"
#include "core/missions/catalog.hpp"
#include "studio/server/experiment_job.hpp"
#include "studio/server/job_events.hpp"
#include "studio/server/job_manager.hpp"
#include "studio/server/job_settings.hpp"
#include "studio/server/launched_design.hpp"
#include "studio/store/run_cache_store.hpp"

namespace sms::server {

namespace {

using Clock = std::chrono::steady_clock;

// The context of a design's result, with the held-out score when the job asks for one and the
// design ran to its end. A stop during the scoring leaves the result without it.
DesignContext finish_context(const Arena& arena, const JobSettings& s, double seconds, exec::Evaluator& pool, exec::ControllerKind kind,
                             const std::string& controller, bool& stopped) {
  const std::string arena_json = write_arena_json(arena);
  return {arena.mission.name,
          arena.mission.objective,
          s.seed,
          seconds,
          design::score_finished_design(pool, kind, controller, s.evaluate, s.evaluate_seed, stopped),
          text_digest(arena_json),
          kind == exec::ControllerKind::Pfsm ? control::simplified_fsm_config(controller, arena) : std::nullopt,
          arena_json,
          robust_model_json(s, arena)};
}

// `pool` runs in the design model: the held-out scores'; the design's own runs go through
// `design_pool`, the same or (robust) each in its pseudo-reality. `earlier`: the events of the job
// this one goes on from, and the runs it had made; `runs_file`, where this job saves its runs
// (empty: nowhere).
DesignEnd run_in_process(const Arena& arena, const JobSettings& s, exec::Evaluator& design_pool, exec::Evaluator& pool, JobObserver& observer,
                         const design::DemoChoResult* earlier, exec::RunCache* earlier_runs, const std::filesystem::path& runs_file) {
  const missions::ObjectiveInfo* info = missions::find_objective(arena.mission.objective);
  const auto start = Clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  if (s.method == "demo-cho") {
    const design::DemoChoSettings d = demo_cho_settings(arena, s);
    exec::RunCache runs = earlier_runs ? std::move(*earlier_runs) : exec::RunCache(run_scope(arena, s));
    if (earlier) {
      design::check_resumable(arena, design_pool, d, *earlier, &runs);
      // The new job's history is the whole t-curve: the earlier job's events come first.
      for (const design::DemoChoEvent& e : earlier->events) observer.on_event(e);
    }
    std::optional<store::RunCacheFile> file;
    std::string ignored;
    if (d.protocol == design::DemoChoProtocol::Incremental && !runs_file.empty() && file.emplace(runs_file).start(runs, ignored))
      observer.keep_runs(&runs, &*file);
    const design::DemoChoResult r = design::demonstration_cho(arena, design_pool, d, &observer, earlier, &runs);
    observer.keep_runs(nullptr, nullptr);
    bool stopped = r.stopped;
    const DesignContext context = finish_context(arena, s, seconds(), pool, exec::ControllerKind::Pfsm, r.best_design, stopped);
    return {write_demo_cho_json(r, d, context), stopped};
  }
  const design::DesignSettings d{s.budget, s.seed, info->direction, *design::race_test_named(s.test_type)};
  const design::DesignResult r =
      s.method == "chocolate" ? design::design_chocolate(design_pool, d, &observer) : design::design_evostick(design_pool, d, &observer);
  bool stopped = r.stopped;
  const DesignContext context = finish_context(arena, s, seconds(), pool, r.kind, r.best.controller, stopped);
  return {write_design_json(r, context), stopped};
}

// `LAUNCH... studio design - --json-lines ...`: the arena goes in on stdin (mpirun hands it
// to rank 0, wherever that runs), events and the result come back as JSON lines.
std::vector<std::string> launch_words(const JobOptions& options, const JobSettings& s) {
  std::vector<std::string> argv = options.launch;
  for (const std::string& word : {options.studio_binary, std::string("design"), std::string("-"), std::string("--json-lines"),
                                  std::string("--method"), s.method, std::string("--budget"), std::to_string(s.budget),
                                  std::string("--seed"), std::to_string(s.seed)})
    argv.push_back(word);
  if (s.method == "demo-cho") {
    for (const std::string& word : {std::string("--iterations"), std::to_string(s.iterations), std::string("--features"), s.features,
                                    std::string("--features-over"), s.features_over, std::string("--protocol"), s.protocol})
      argv.push_back(word);
    if (s.protocol == "incremental") {
      for (const std::string& word : {std::string("--patience"), std::to_string(s.patience), std::string("--restarts"), std::to_string(s.restarts)})
        argv.push_back(word);
      if (s.epsilon) {
        argv.push_back("--epsilon");
        argv.push_back(format_number(*s.epsilon));
      }
    }
  }
  if (s.method != "evostick") {
    argv.push_back("--test-type");
    argv.push_back(s.test_type);
  }
  if (s.robust) argv.push_back("--robust");
  if (s.evaluate > 0) {
    for (const std::string& word : {std::string("--evaluate"), std::to_string(s.evaluate), std::string("--evaluate-seed"),
                                    std::to_string(s.evaluate_seed)})
      argv.push_back(word);
  }
  if (options.threads_per_job > 0) {
    argv.push_back("--threads");
    argv.push_back(std::to_string(options.threads_per_job));
  }
  return argv;
}

std::string describe_end(const LaunchedDesign::Ended& end) {
  std::string how = end.signal ? "was killed by signal " + std::to_string(end.signal) : "exited with status " + std::to_string(end.exit_code);
  return "the launched design " + how + (end.stderr_tail.empty() ? "" : ": " + end.stderr_tail);
}

// One line of a launched design's stdout; anything that is not one of its JSON objects
// (mpirun's own words, a malformed line) is passed over.
void take_line(std::string_view line, JobObserver& observer, std::optional<std::string>& result) {
  const Json message = Json::parse(line, nullptr, false);
  if (message.is_discarded() || !message.is_object()) return;
  const std::string type = json_fields::string_or(message, "type");
  if (type == "progress" && message.contains("runs") && message["runs"].is_object()) {
    const Json& runs = message["runs"];
    observer.on_progress(static_cast<int>(json_fields::integer_or(runs, "used", 0)), static_cast<int>(json_fields::integer_or(runs, "planned", 0)));
  } else if (type == "event" && message.contains("event")) {
    observer.record(message["event"].dump());
  } else if (type == "result" && message.contains("result")) {
    result = message["result"].dump(1);
  }
}

}  // namespace

// Makes a running design stoppable by cancel() and shutdown() for as long as it lives: declared
// after the design's pool or process, it is gone before them, however the design ends.
class JobManager::StopHook {
 public:
  StopHook(JobManager& jobs, std::int64_t id, std::function<void()> stop) : jobs_(jobs), id_(id) {
    std::lock_guard lock(jobs_.mutex_);
    Running& running = jobs_.running_[id_];
    running.stop = stop;
    if (jobs_.stopping_ || running.cancel_requested) stop();
  }
  ~StopHook() {
    std::lock_guard lock(jobs_.mutex_);
    jobs_.running_[id_].stop = nullptr;
  }
  StopHook(const StopHook&) = delete;
  StopHook& operator=(const StopHook&) = delete;

 private:
  JobManager& jobs_;
  std::int64_t id_;
};

DesignEnd JobManager::run_launched(std::int64_t id, const Arena& arena, const JobSettings& s, JobObserver& observer) {
  LaunchedDesign child(launch_words(options_, s), write_arena_json(arena));
  const StopHook hook(*this, id, [&child] { child.request_stop(); });
  std::optional<std::string> result;
  const LaunchedDesign::Ended end = child.run([&](std::string_view line) { take_line(line, observer, result); });
  const bool stopped = end.exit_code == 130;
  if ((end.exit_code != 0 && !stopped) || !result)
    throw std::runtime_error(result ? describe_end(end) : describe_end(end) + " (and gave no result)");
  return {*result, stopped};
}

DesignEnd JobManager::run_here(std::int64_t id, const Arena& arena, const JobSettings& s, JobObserver& observer, Earlier* earlier) {
  const missions::ObjectiveInfo* info = missions::find_objective(arena.mission.objective);
  exec::SimulationTarget target{arena, info ? arena.mission.objective : "", sim::settings_for(arena)};
  target.settings.position_samples = position_samples(s);
  if (s.robust) target.reality_model = reality_model_of(arena);
  exec::ThreadPoolEvaluator pool(target, options_.threads_per_job);
  exec::PseudoRealityEvaluator robust_pool(pool);
  const StopHook hook(*this, id, [&pool] { pool.request_stop(); });
  if (s.method == "experiment") return run_experiment_job(arena, s, pool, observer, earlier ? earlier->designs : std::vector<design::DesignOutcome>{});
  return run_in_process(arena, s, s.robust ? static_cast<exec::Evaluator&>(robust_pool) : pool, pool, observer,
                        earlier ? &earlier->result : nullptr, earlier && earlier->runs ? &*earlier->runs : nullptr, run_cache_path(id));
}

}  // namespace sms::server
