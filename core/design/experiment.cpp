#include "core/design/experiment.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "core/design/demonstration_cho.hpp"
#include "core/design/held_out.hpp"
#include "core/design/objective_design.hpp"
#include "core/missions/catalog.hpp"
#include "core/stats/summary.hpp"

namespace sms::design {

namespace {

// A final design's score: its mean over the design's own held-out seeds.
double evaluate(exec::Evaluator& evaluator, exec::ControllerKind kind, const std::string& controller, int runs, std::uint64_t seed) {
  return score_held_out(evaluator, kind, controller, runs, 0x6000000000000000ULL + seed * 1000).mean;
}

struct Task {
  int design;
  std::string method;
};

// Runs a design is expected to take, its final scoring included (an incremental design may
// end sooner).
int nominal_runs(const std::string& method, const ExperimentSettings& s) {
  const DemoChoSettings demo;
  if (is_demo_cho_method(method)) return s.iterations * (s.budget + demo.feature_runs) + demo.feature_runs + s.evaluation_runs;
  return s.budget + s.evaluation_runs;
}

// Turns one design's progress into the experiment's: the runs of the designs before it are
// added, the nominal plans of the designs after it too.
class RunCounter final : public DesignObserver, public DemoChoObserver {
 public:
  explicit RunCounter(ExperimentProgress* progress) : progress_(progress) {}
  void start_design(int runs_before, int planned_after) {
    before_ = runs_before;
    after_ = planned_after;
  }
  void on_progress(int used, int planned) override {
    if (progress_) progress_->on_runs(before_ + used, before_ + std::max(used, planned) + after_);
  }
  void on_event(const DemoChoEvent&) override {}

 private:
  ExperimentProgress* progress_;
  int before_ = 0, after_ = 0;
};

// Keeps the running Demonstration-Cho design in the experiment's result, iteration by
// iteration, and counts only the runs made in this call (a resumed design's earlier runs
// would read as a burst of speed).
class DemoChoTracker final : public DemoChoObserver {
 public:
  DemoChoTracker(RunCounter& counter, ExperimentProgress* progress, ExperimentResult& result, const exec::RunCache* runs)
      : counter_(counter), progress_(progress), result_(result), runs_(runs), earlier_runs_(result.in_progress->so_far.runs_used) {}
  void on_progress(int used, int planned) override { counter_.on_progress(used - earlier_runs_, planned - earlier_runs_); }
  void on_event(const DemoChoEvent& event) override {
    add_event(result_.in_progress->so_far, event);
    if (progress_) progress_->on_iteration(result_, runs_);
  }

 private:
  RunCounter& counter_;
  ExperimentProgress* progress_;
  ExperimentResult& result_;
  const exec::RunCache* runs_;
  int earlier_runs_;
};

class Protocol {
 public:
  Protocol(const Arena& arena, exec::Evaluator& evaluator, const ExperimentSettings& s, ExperimentProgress* progress,
           const missions::ObjectiveInfo& info)
      : arena_(arena), evaluator_(evaluator), s_(s), progress_(progress), info_(info), counter_(progress) {}

  // Runs the design of `task` (a Demonstration-Cho one from `in_progress` when it is that
  // design), keeping it in result.in_progress while it runs; returns its runs in this call
  // (final scoring included) through `runs`.
  DesignOutcome run(const Task& task, ExperimentResult& result, const DesignInProgress* in_progress, exec::RunCache* in_progress_runs,
                    int& runs) {
    const std::uint64_t seed = experiment_design_seed(s_.seed, task.design);
    DesignOutcome outcome{task.method, task.design, seed, {}, 0, {}, {}, 0, {}};
    exec::ControllerKind kind = exec::ControllerKind::Pfsm;
    if (is_demo_cho_method(task.method)) {
      const DemoChoSettings demo = demo_cho_settings(task.method, seed);
      // One stopped before its first event has nothing to go on from: it starts anew.
      const bool resumed = in_progress && in_progress->method == task.method && in_progress->design == task.design &&
                           in_progress->seed == seed && !in_progress->so_far.events.empty();
      result.in_progress = resumed ? *in_progress : DesignInProgress{task.design, seed, {}, task.method};
      // A design started here keeps its runs in a cache of its own, of the scope the caller's has.
      exec::RunCache own(in_progress_runs ? in_progress_runs->scope() : exec::RunScope{});
      exec::RunCache* cache = resumed && in_progress_runs ? in_progress_runs : &own;
      const bool incremental = demo.protocol == DemoChoProtocol::Incremental;
      DemoChoTracker tracker(counter_, progress_, result, incremental ? cache : nullptr);
      const DemoChoResult d =
          demonstration_cho(arena_, evaluator_, demo, &tracker, resumed ? &in_progress->so_far : nullptr, incremental ? cache : nullptr);
      if (d.stopped) throw exec::Cancelled();
      result.in_progress.reset();
      outcome.controller = d.best_design;
      for (const auto& e : d.events) {
        outcome.t_curve.push_back(e.t);
        outcome.simulations.push_back(e.runs_used);
        outcome.iteration_designs.push_back(e.design);
      }
      outcome.runs = d.runs_used;
      runs = d.runs_used - (resumed ? in_progress->so_far.runs_used : 0);
    } else {
      const DesignSettings objective{s_.budget, seed, info_.direction, s_.race_test};
      const DesignResult r = task.method == "chocolate" ? design_chocolate(evaluator_, objective, &counter_)
                                                        : design_evostick(evaluator_, objective, &counter_);
      if (r.stopped) throw exec::Cancelled();
      outcome.controller = r.best.controller;
      kind = r.kind;
      runs = r.budget_used;
      outcome.runs = r.budget_used;
    }
    outcome.score = evaluate(evaluator_, kind, outcome.controller, s_.evaluation_runs, seed);
    runs += s_.evaluation_runs;
    return outcome;
  }

  RunCounter& counter() { return counter_; }

 private:
  DemoChoSettings demo_cho_settings(const std::string& method, std::uint64_t seed) const {
    DemoChoSettings demo;
    demo.iterations = s_.iterations;
    demo.budget_per_iteration = s_.budget;
    demo.features = s_.features;
    demo.features_over = features_over_of(s_, method);
    demo.race_test = s_.race_test;
    demo.seed = seed;
    demo.protocol = method == "demo-cho-thesis" ? DemoChoProtocol::Thesis : DemoChoProtocol::Incremental;
    demo.epsilon = s_.epsilon;
    demo.patience = s_.patience;
    demo.restarts = s_.restarts;
    return demo;
  }

  const Arena& arena_;
  exec::Evaluator& evaluator_;
  const ExperimentSettings& s_;
  ExperimentProgress* progress_;
  const missions::ObjectiveInfo& info_;
  RunCounter counter_;
};

// By design number, then by method in kExperimentMethods' order.
void put_in_protocol_order(std::vector<DesignOutcome>& designs) {
  const auto method_rank = [](const std::string& method) {
    return std::find_if(std::begin(kExperimentMethods), std::end(kExperimentMethods), [&](const char* m) { return method == m; }) -
           std::begin(kExperimentMethods);
  };
  std::stable_sort(designs.begin(), designs.end(), [&](const DesignOutcome& a, const DesignOutcome& b) {
    return a.design != b.design ? a.design < b.design : method_rank(a.method) < method_rank(b.method);
  });
}

const DesignOutcome* find_earlier(const std::vector<DesignOutcome>& earlier, const Task& task, std::uint64_t seed) {
  for (const DesignOutcome& d : earlier)
    if (d.method == task.method && d.design == task.design && d.seed == seed) return &d;
  return nullptr;
}

}  // namespace

ExperimentResult rescored(const ExperimentResult& result, exec::Evaluator& evaluator, int runs, std::uint64_t first_seed) {
  ExperimentResult again = result;
  for (DesignOutcome& d : again.designs) {
    const auto kind = d.method == "evostick" ? exec::ControllerKind::Evostick : exec::ControllerKind::Pfsm;
    d.score = score_held_out(evaluator, kind, d.controller, runs, first_seed).mean;
  }
  return again;
}

std::vector<std::pair<std::string, std::vector<double>>> scores_by_method(const ExperimentResult& result) {
  std::vector<std::pair<std::string, std::vector<double>>> out;
  for (const char* method : kExperimentMethods) {
    std::vector<double> scores;
    for (const DesignOutcome& d : result.designs)
      if (d.method == method) scores.push_back(d.score);
    if (!scores.empty()) out.emplace_back(method, std::move(scores));
  }
  return out;
}

std::optional<double> median_runs(const ExperimentResult& result, const std::string& method) {
  std::vector<double> runs;
  for (const DesignOutcome& d : result.designs)
    if (d.method == method && d.runs > 0) runs.push_back(d.runs);
  if (runs.empty()) return std::nullopt;
  return stats::summarise(runs).median;
}

std::uint64_t experiment_design_seed(std::uint64_t seed, int design) { return seed * 1000 + static_cast<std::uint64_t>(design); }

std::string method_title(const std::string& method) {
  if (method == "demo-cho") return "Demonstration-Cho";
  if (method == "demo-cho-thesis") return "Demonstration-Cho (thesis)";
  if (method == "chocolate") return "Objective-Cho";
  if (method == "evostick") return "Objective-Evo";
  return method;
}

bool is_demo_cho_method(const std::string& method) { return method == "demo-cho" || method == "demo-cho-thesis"; }

FeatureTiming features_over_of(const ExperimentSettings& s, const std::string& method) {
  return method == "demo-cho-thesis" ? s.thesis_features_over : s.incremental_features_over;
}

int experiment_position_samples(const ExperimentSettings& s) {
  int samples = 1;
  for (const std::string& method : s.methods)
    if (is_demo_cho_method(method)) samples = std::max(samples, position_samples(features_over_of(s, method)));
  return samples;
}

std::vector<std::string> all_experiment_methods() { return {std::begin(kExperimentMethods), std::end(kExperimentMethods)}; }

bool is_experiment_method(const std::string& method) {
  return std::find(std::begin(kExperimentMethods), std::end(kExperimentMethods), method) != std::end(kExperimentMethods);
}

std::string experiment_methods_problem(const std::vector<std::string>& methods) {
  if (methods.empty()) return "no method given (choose from " + method_list(all_experiment_methods()) + ")";
  for (std::size_t i = 0; i < methods.size(); ++i) {
    if (!is_experiment_method(methods[i]))
      return "'" + methods[i] + "' is not an experiment method (" + method_list(all_experiment_methods()) + ")";
    if (std::find(methods.begin(), methods.begin() + static_cast<std::ptrdiff_t>(i), methods[i]) != methods.begin() + static_cast<std::ptrdiff_t>(i))
      return "'" + methods[i] + "' is given twice";
  }
  return "";
}

std::string method_list(const std::vector<std::string>& methods) {
  std::string out;
  for (const std::string& m : methods) out += (out.empty() ? "" : ", ") + m;
  return out;
}

ExperimentResult run_experiment(const Arena& arena, exec::Evaluator& evaluator, const ExperimentSettings& s,
                                ExperimentProgress* progress, const std::vector<DesignOutcome>& earlier,
                                const DesignInProgress* in_progress, exec::RunCache* in_progress_runs) {
  const missions::ObjectiveInfo* info = missions::find_objective(arena.mission.objective);
  if (!info) throw std::invalid_argument("the experiment scores designs on the mission's objective, and the arena names none");
  if (arena.demonstrations.empty()) throw std::invalid_argument("the arena has no demonstration for Demonstration-Cho");
  if (const std::string why = experiment_methods_problem(s.methods); !why.empty()) throw std::invalid_argument("the experiment's methods: " + why);
  std::vector<Task> tasks;
  for (int k = 1; k <= s.designs; ++k)
    for (const char* method : kExperimentMethods)
      if (std::find(s.methods.begin(), s.methods.end(), method) != s.methods.end()) tasks.push_back({k, method});
  // What remains to run, at nominal plans: the progress's denominator.
  int planned_after = 0;
  for (const Task& t : tasks)
    if (!find_earlier(earlier, t, experiment_design_seed(s.seed, t.design))) planned_after += nominal_runs(t.method, s);

  // The earlier designs come first, so that what is saved after each new design (or iteration)
  // holds all of them, also those the protocol's order has not reached: a resumed experiment cut
  // short again loses none. The result is put in the protocol's order at the end.
  ExperimentResult result;
  for (const Task& task : tasks)
    if (const DesignOutcome* done = find_earlier(earlier, task, experiment_design_seed(s.seed, task.design))) result.designs.push_back(*done);
  Protocol protocol(arena, evaluator, s, progress, *info);
  const int total = static_cast<int>(tasks.size());
  int runs_before = 0;
  try {
    for (const Task& task : tasks) {
      if (find_earlier(earlier, task, experiment_design_seed(s.seed, task.design))) continue;
      planned_after -= nominal_runs(task.method, s);
      protocol.counter().start_design(runs_before, planned_after + s.evaluation_runs);  // its own scoring comes after
      int runs = 0;
      DesignOutcome done = protocol.run(task, result, in_progress, in_progress_runs, runs);
      result.designs.push_back(std::move(done));
      runs_before += runs;
      if (progress) {
        progress->on_runs(runs_before, runs_before + planned_after);
        progress->on_design(result, total);
      }
    }
  } catch (const exec::Cancelled&) {
    result.stopped = true;
  }
  put_in_protocol_order(result.designs);
  return result;
}

}  // namespace sms::design
