// Demonstration-Cho's loop (demonstration_cho.hpp): the iterations of irace on the learned
// reward, the max-margin step after each, and the replay of a saved design a resume goes on from.
#include "core/design/demonstration_cho.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/design/chocolate_grammar.hpp"
#include "core/design/demo_cho_best.hpp"
#include "core/design/irace.hpp"
#include "core/control/fsm_config.hpp"
#include "core/exec/caching_evaluator.hpp"
#include "core/random/rng.hpp"

namespace sms::design {

namespace {

// The streams of the incremental protocol's seeds, apart from the design's own generator.
constexpr std::uint64_t kInstanceStream = 0x1257a9ce5eedULL;
constexpr std::uint64_t kFeatureStream = 0xfea70e5eedULL;
// The incremental irace may find experiments that cost nothing; it also ends after this many
// evaluations per simulation of its budget.
constexpr int kEvaluationsPerSimulation = 10;

std::optional<Configuration> configuration_of(const std::string& fsm_config) {
  const FsmConfigParse parse = parse_fsm_config(fsm_config);
  if (!parse.pfsm) return std::nullopt;
  return from_pfsm(*parse.pfsm);
}

class Loop {
 public:
  Loop(const Arena& arena, exec::Evaluator& evaluator, const DemoChoSettings& settings, DemoChoObserver* observer, exec::RunCache* cache)
      : arena_(arena), evaluator_(evaluator), s_(settings), observer_(observer), rng_(settings.seed), features_(arena, settings.features, settings.features_over) {
    if (arena.demonstrations.empty()) throw std::invalid_argument("the arena has no demonstration: place robots and save one first");
    for (std::size_t k = 0; k < arena.demonstrations.size(); ++k) {
      const auto& d = arena.demonstrations[k];
      if (!(d.robots.empty() && !d.flows.empty()) && static_cast<int>(d.robots.size()) != arena.mission.robots)
        throw std::invalid_argument("demonstration " + std::to_string(k + 1) + " ('" + d.name + "') places " +
                                    std::to_string(d.robots.size()) + " robots but the mission uses " +
                                    std::to_string(arena.mission.robots) + ": every demonstration must place them all (or none, and demonstrate a flow)");
    }
    expert_ = mean_features(demonstration_features(arena, settings.features));
    planned_ = s_.iterations * iteration_plan() + s_.feature_runs;
    if (incremental()) start_incremental(cache);
    best_ = BestDesignRule(incremental(), epsilon_);
  }

  // `check_only`: stop as soon as `earlier` is taken back (the incremental protocol replays it).
  DemoChoResult run(const DemoChoResult* earlier, bool check_only = false) {
    DemoChoResult result;
    result.epsilon = epsilon_;
    try {
      const std::string first = to_fsm_config(uniform_configuration(chocolate_space(), rng_));
      MaxMargin margin;
      if (earlier && !incremental()) {
        margin = restore(*earlier, first, result);
      } else {
        if (earlier) start_replay(*earlier, first);
        margin = add_design(0, first, result);
      }
      int i = result.events.back().iteration;
      std::optional<DemoChoEnd> end;
      while (!(check_only && !replay_) && !(end = ending(i, margin))) {
        const std::string next = improve(margin.w, i);
        margin = add_design(++i, next, result);
      }
      if (replay_)
        refuse("with these settings it would have ended after iteration " + std::to_string(i) + " (" +
               std::string(demo_cho_end_name(*end)) + "), and it went on");
      if (end) result.end = *end;
      // irace may end short of its budget, and the design may end early: the plan shrinks to what was used.
      if (observer_ && !check_only) observer_->on_progress(used_, used_);
    } catch (const exec::Cancelled&) {
      result.stopped = true;
      result.end = DemoChoEnd::Stopped;
    } catch (const exec::ReplayDiverged& e) {
      refuse(std::string("its run cache does not hold the runs it made: ") + e.what());
    }
    result.runs_used = used_;
    return result;
  }

  void check(const DemoChoResult& earlier) {
    if (incremental()) {
      run(&earlier, true);
      return;
    }
    DemoChoResult scratch;
    restore(earlier, to_fsm_config(uniform_configuration(chocolate_space(), rng_)), scratch);
  }

 private:
  bool incremental() const { return s_.protocol == DemoChoProtocol::Incremental; }
  // The simulations an iteration is planned to take: the budget, and for the thesis's loop the
  // design's feature runs on top (the scoring of a new best design is added when it happens).
  int iteration_plan() const { return s_.budget_per_iteration + (incremental() ? 0 : s_.feature_runs); }

  void start_incremental(exec::RunCache* cache) {
    cache_ = cache ? cache : &own_cache_;
    if (cache_->scope().robots != 0 &&
        (cache_->scope().robots != arena_.mission.robots || cache_->scope().length_s != arena_.mission.length_s))
      throw std::invalid_argument("the run cache holds runs of " + std::to_string(cache_->scope().robots) + " robots for " +
                                  std::to_string(cache_->scope().length_s) + " s, not of this mission");
    if (cache_->scope().robots != 0 && cache_->scope().position_samples != position_samples(s_.features_over))
      throw std::invalid_argument("the run cache keeps " + std::to_string(cache_->scope().position_samples) +
                                  " moments of each run, and features " + std::string(feature_timing_name(s_.features_over)) +
                                  " need " + std::to_string(position_samples(s_.features_over)));
    caching_.emplace(evaluator_, *cache_, s_.serve_cached_runs);
    epsilon_ = demo_cho_epsilon(arena_, s_);
    instance_rng_ = Rng(s_.seed ^ kInstanceStream);
    Rng features(s_.seed ^ kFeatureStream);
    for (int r = 0; r < s_.feature_runs; ++r) feature_seeds_.push_back(features.next() >> 1);
  }

  // Why the design ends after iteration i with this margin, or nothing while it goes on.
  // A restart makes the next race a fresh one (restart_next_).
  std::optional<DemoChoEnd> ending(int i, const MaxMargin& margin) {
    const int made = restarts_made_;
    const std::optional<DemoChoEnd> end = end_or_restart(s_, epsilon_, i, margin.t, last_progress_, restarts_made_, spent_);
    restart_next_ = !end && restarts_made_ > made;
    if (restart_next_) line_start_ = i;
    return end;
  }

  // A design of a new line against an earlier line's lowest-t design lowers t only by more
  // than epsilon: a fresh race's design that is only within the demonstrations' uncertainty of
  // a best design a long race refined is not told from it by t (a CFA design at 0.2316 against
  // 0.2403 scored 62.9 against 226.2, docs/design.md, "Restarts").
  bool cross_line(int i) const { return restarts_made_ > 0 && i > line_start_ && best_.lowest_t() <= line_start_; }

  // PFSM_i is measured: its t and its own distance join the best-design rule; true when it
  // changes the best design.
  bool judge(int i, double t, DemoChoResult& result) {
    best_.add(t, (expert_ - generated_.back()).norm(), cross_line(i));
    const int best = best_.best();
    if (best == best_iteration_) return false;
    best_iteration_ = best;
    result.best_design = generated_designs_[static_cast<std::size_t>(best)];
    result.best_t = best_.t_of(best);
    return true;
  }

  // PFSM_i joins the designs: its features, the new margin, the best design so far, the event.
  MaxMargin add_design(int i, const std::string& design, DemoChoResult& result) {
    generated_.push_back(expected_features(design));
    generated_designs_.push_back(design);
    MaxMargin margin = max_margin(expert_, generated_);
    DemoChoEvent event;
    event.iteration = i;
    event.t = margin.t;
    event.w_norm = margin.w.norm();
    event.design = design;
    note_progress(i, margin.t, result.best_design.empty());
    if (judge(i, margin.t, result) && s_.objective_direction) result.best_true_score = true_score(result.best_design);
    event.best_design = result.best_design;
    event.best_t = result.best_t;
    event.best_true_score = result.best_true_score;
    event.runs_used = used_;
    event.features.assign(generated_.back().begin(), generated_.back().end());
    event.simulations = iteration_counts_.simulations;
    event.cache_hits = iteration_counts_.hits;
    spent_ += iteration_counts_.simulations;
    iteration_counts_ = {};
    if (incremental()) event.cache_runs = static_cast<int>(cache_->horizon());
    if (replay_) {
      result.events.push_back(replayed(event));
    } else {
      result.events.push_back(event);
      if (observer_) observer_->on_event(event);
    }
    return margin;
  }

  // ---------------------------------------------------------------- resuming

  // What either way of going on needs of a saved design: a first design this seed draws, and
  // no more iterations than asked for.
  void check_start(const DemoChoResult& earlier, const std::string& first) const {
    if (earlier.events.empty()) refuse("it has no iteration to go on from");
    if (earlier.events.front().design != first)
      refuse("its first design is not the one seed " + std::to_string(s_.seed) + " draws (it was made with another seed)");
    if (earlier.events.back().iteration > s_.iterations)
      refuse("it has " + std::to_string(earlier.events.back().iteration) + " iterations, more than the " +
             std::to_string(s_.iterations) + " asked for");
  }

  // The incremental protocol goes on from a saved design by making it again from its start:
  // every run it made is in its cache, so this simulates nothing, and it rebuilds what the
  // iterations carry to the next (irace's elites and their models) exactly. Each event must come
  // out as recorded.
  void start_replay(const DemoChoResult& earlier, const std::string& first) {
    check_start(earlier, first);
    if (static_cast<int>(cache_->size()) != earlier.events.back().cache_runs)
      refuse("its run cache holds " + std::to_string(cache_->size()) + " runs where its last iteration recorded " +
             std::to_string(earlier.events.back().cache_runs) + " (the cache saved beside the result is missing or belongs to another design)");
    replay_ = &earlier;
    cache_->rewind();
  }

  // What either way of going on needs of a saved event k: its place, and a feature vector of
  // this arena's size.
  void check_recorded_event(std::size_t k, const DemoChoEvent& e) const {
    if (e.iteration != static_cast<int>(k)) refuse("its event " + std::to_string(k) + " is iteration " + std::to_string(e.iteration));
    if (e.features.size() != static_cast<std::size_t>(expert_.size()))
      refuse("iteration " + std::to_string(k) + " has " + std::to_string(e.features.size()) +
             " features where this arena's demonstrations have " + std::to_string(expert_.size()) +
             (e.features.empty() ? " (written by a studio that did not record them)" : ""));
  }

  // The event the replay made, checked against the one recorded; the recorded one is kept (its
  // runs_used also counts the runs of irace runs cut short before).
  DemoChoEvent replayed(const DemoChoEvent& made) {
    const std::size_t k = static_cast<std::size_t>(made.iteration);
    const DemoChoEvent& recorded = replay_->events[k];
    check_recorded_event(k, recorded);
    if (recorded.design != made.design || recorded.features != made.features || recorded.t != made.t ||
        recorded.best_design != made.best_design)
      refuse("iteration " + std::to_string(k) + " does not follow from the seed, this arena's demonstrations and the run cache (it was made on another arena, "
             "with other settings, or the cache is another design's)");
    if (k + 1 == replay_->events.size()) {
      if (cache_->replaying()) refuse("its run cache holds runs after its last iteration's (" + std::to_string(cache_->size() - cache_->horizon()) + ")");
      used_ = replay_->runs_used;
      planned_ = used_ + (s_.iterations - made.iteration) * iteration_plan();
      replay_ = nullptr;
      if (observer_) observer_->on_progress(used_, planned_);
    }
    return recorded;
  }

  // The thesis's loop takes back the designs of an earlier run as if this run had made them:
  // their features, the random draws that made them, the best so far. Each margin is worked out again, so events that
  // another arena, seed or feature kind made are refused. Returns the last margin.
  MaxMargin restore(const DemoChoResult& earlier, const std::string& first, DemoChoResult& result) {
    check_start(earlier, first);
    MaxMargin margin;
    for (std::size_t k = 0; k < earlier.events.size(); ++k) {
      margin = take_back(k, earlier.events[k], result);
      if (k + 1 < earlier.events.size())
        if (const auto end = ending(static_cast<int>(k), margin))
          refuse("with these settings it would have ended after iteration " + std::to_string(k) + " (" +
                 std::string(demo_cho_end_name(*end)) + "), and it went on");
    }
    used_ = earlier.runs_used;
    planned_ = used_ + (s_.iterations - earlier.events.back().iteration) * iteration_plan();
    if (observer_) observer_->on_progress(used_, planned_);
    return margin;
  }

  // Event k of an earlier run, checked against what this run would have made of it.
  MaxMargin take_back(std::size_t k, const DemoChoEvent& e, DemoChoResult& result) {
    const std::string which = "iteration " + std::to_string(k);
    check_recorded_event(k, e);
    for (int r = 0; r < s_.feature_runs; ++r) rng_.next();  // the seeds of the design's feature runs
    generated_.push_back(Eigen::Map<const Eigen::VectorXd>(e.features.data(), expert_.size()));
    generated_designs_.push_back(e.design);
    MaxMargin margin = max_margin(expert_, generated_);
    if (std::abs(margin.t - e.t) > 1e-9 * std::max(1.0, std::abs(e.t)))
      refuse(which + "'s t (" + std::to_string(e.t) + ") does not follow from its features and this arena's demonstrations (" +
             std::to_string(margin.t) + "): it was made on another arena or with other features");
    note_progress(static_cast<int>(k), margin.t, result.best_design.empty());
    if (judge(static_cast<int>(k), margin.t, result)) result.best_true_score = e.best_true_score;
    if (e.best_design != result.best_design) refuse(which + "'s best design is not the lowest-t design so far");
    result.events.push_back(e);
    return margin;
  }

  // Iteration i's t: progress when it is the first, or lower than the last progress's.
  void note_progress(int i, double t, bool first) {
    if (first || lower_t(t, progress_t_)) last_progress_ = i, progress_t_ = t;
  }

  [[noreturn]] static void refuse(const std::string& why) { throw CannotResume("cannot resume the design: " + why); }

  Eigen::VectorXd features_of(const exec::Outcome& o) const { return features_(o); }

  Eigen::VectorXd expected_features(const std::string& design) {
    std::vector<exec::Experiment> batch;
    for (int r = 0; r < s_.feature_runs; ++r)
      batch.push_back({exec::ControllerKind::Pfsm, design, incremental() ? feature_seeds_[static_cast<std::size_t>(r)] : rng_.next() >> 1});
    std::vector<Eigen::VectorXd> runs;
    for (const auto& o : evaluate(batch)) runs.push_back(features_of(o));
    return mean_features(runs);
  }

  double true_score(const std::string& design) {
    // Scoring on the objective is not part of the design's plan (it happens only when the best
    // design changes): the plan grows by its runs, so progress never passes 100%.
    planned_ += s_.evaluation_runs;
    std::vector<exec::Experiment> batch;
    for (int r = 0; r < s_.evaluation_runs; ++r) batch.push_back({exec::ControllerKind::Pfsm, design, 0x7000000000000000ULL + static_cast<std::uint64_t>(r)});
    double sum = 0;
    for (const auto& o : evaluate(batch)) sum += o.score;
    return sum / s_.evaluation_runs;
  }

  static std::vector<exec::Experiment> experiments(const std::vector<CostQuery>& queries) {
    std::vector<exec::Experiment> batch;
    for (const CostQuery& q : queries) batch.push_back({exec::ControllerKind::Pfsm, to_fsm_config(*q.configuration), q.instance_seed});
    return batch;
  }

  // irace on the reward w . phi(final state): its cost is the reward negated.
  std::string improve(const Eigen::VectorXd& w, int iteration) {
    const BatchCost cost = [&](const std::vector<CostQuery>& queries) {
      std::vector<double> costs;
      for (const auto& o : evaluate(experiments(queries))) costs.push_back(-w.dot(features_of(o)));
      return costs;
    };
    IraceSettings irace;
    irace.budget = s_.budget_per_iteration;
    irace.seed = s_.seed * 1000003ULL + static_cast<std::uint64_t>(iteration) + 1;
    irace.test = s_.race_test;
    if (incremental()) {
      irace.budget = irace_budget();
      irace.price = [this](const std::vector<CostQuery>& queries) { return caching_->price(experiments(queries)); };
      irace.instance_seed = [this](std::size_t k) { return instance_seed(k); };
      // A new line's race samples uniformly alone; every other race goes on from the last one.
      if (!restart_next_) irace.start = continued_race();
      restart_next_ = false;
      if (!irace.start.empty()) irace.first_iteration = 2;
      irace.evaluation_limit = kEvaluationsPerSimulation * irace.budget;
    }
    const IraceResult r = run_irace(chocolate_space(), cost, irace, nullptr);
    if (r.stopped) throw exec::Cancelled();
    if (r.best.configuration.empty())
      throw std::invalid_argument("a budget of " + std::to_string(s_.budget_per_iteration) + " runs per iteration is too small for irace over the Chocolate grammar" +
                                  (incremental() ? " (the incremental protocol keeps " + std::to_string(iteration_budget() - irace.budget) +
                                                       " of them for the design's feature runs and scoring)"
                                                 : ""));
    if (!incremental()) return to_fsm_config(r.best.configuration);
    last_elites_.clear();
    last_models_.clear();
    for (const StartConfiguration& e : r.final_elites) {
      last_elites_.push_back(to_fsm_config(e.configuration));
      last_models_.push_back(*e.model);
    }
    return best_new_design(to_fsm_config(r.best.configuration));
  }

  // ---------------------------------------------------------------- the incremental protocol

  // The simulations of an incremental iteration: B, and never more than the design has left.
  int iteration_budget() const {
    return static_cast<int>(std::min<long>(s_.budget_per_iteration, demo_cho_design_budget(s_) - spent_));
  }

  // An incremental iteration's simulations stay within its budget: irace gets what the new
  // design's feature runs and, with an objective, the scoring of a new best design leave.
  int irace_budget() const {
    return iteration_budget() - s_.feature_runs - (s_.objective_direction ? s_.evaluation_runs : 0);
  }

  // A design made before is a point of the hull already, and cannot lower t: irace's best elite
  // that is none of them (irace's best when every elite is one).
  std::string best_new_design(const std::string& best) const {
    for (const std::string& elite : last_elites_)
      if (std::find(generated_designs_.begin(), generated_designs_.end(), elite) == generated_designs_.end()) return elite;
    return best;
  }

  // The k-th instance of every irace of the design.
  std::uint64_t instance_seed(std::size_t k) {
    while (instances_.size() <= k) instances_.push_back(instance_rng_.next() >> 1);
    return instances_[k];
  }

  // The last irace's elites with their sampling models, as irace's own iteration 2 would take
  // them: one search whose reward is re-fitted after every race.
  std::vector<StartConfiguration> continued_race() const {
    std::vector<StartConfiguration> start;
    for (std::size_t k = 0; k < last_elites_.size(); ++k)
      if (auto c = configuration_of(last_elites_[k])) start.push_back({std::move(*c), last_models_[k]});
    return start;
  }

  // ---------------------------------------------------------------- runs

  std::vector<exec::Outcome> evaluate(const std::vector<exec::Experiment>& batch) {
    std::vector<exec::Outcome> outcomes;
    exec::RunCounts counts;
    if (caching_) {
      const exec::RunCounts before = caching_->counts();
      outcomes = caching_->evaluate(batch);
      counts = {caching_->counts().simulations - before.simulations, caching_->counts().hits - before.hits};
    } else {
      outcomes = evaluator_.evaluate(batch);
      counts.simulations = static_cast<int>(batch.size());
    }
    used_ += counts.simulations;
    iteration_counts_.simulations += counts.simulations;
    iteration_counts_.hits += counts.hits;
    if (observer_ && !replay_) observer_->on_progress(used_, planned_);
    return outcomes;
  }

  const Arena& arena_;
  exec::Evaluator& evaluator_;
  DemoChoSettings s_;
  DemoChoObserver* observer_;
  Rng rng_;
  RunFeatures features_;
  Eigen::VectorXd expert_;
  std::vector<Eigen::VectorXd> generated_;
  std::vector<std::string> generated_designs_;
  int used_ = 0;
  int planned_ = 0;
  int last_progress_ = 0;  // the last iteration that lowered t, and that t
  double progress_t_ = 0;
  int restarts_made_ = 0;      // the new lines started so far (DemoChoSettings::restarts)
  bool restart_next_ = false;  // the next race starts a new line: uniform samples alone
  int line_start_ = 0;         // the last iteration before the latest restart's line
  BestDesignRule best_{false, 0};  // set with the protocol and epsilon (start)
  int best_iteration_ = -1;        // the iteration of the best design so far
  long spent_ = 0;         // the simulations of the iterations so far (not of one cut short)
  exec::RunCounts iteration_counts_;
  // The incremental protocol's state.
  double epsilon_ = 0;
  exec::RunCache own_cache_;
  exec::RunCache* cache_ = nullptr;
  std::optional<exec::CachingEvaluator> caching_;
  std::vector<std::uint64_t> feature_seeds_;
  Rng instance_rng_{0};
  std::vector<std::uint64_t> instances_;
  std::vector<std::string> last_elites_;  // the last irace's final elites, best first, and their models
  std::vector<SamplingModel> last_models_;
  const DemoChoResult* replay_ = nullptr;  // the saved design being made again, until its last event
};

}  // namespace

DemoChoResult demonstration_cho(const Arena& arena, exec::Evaluator& evaluator, const DemoChoSettings& settings,
                                DemoChoObserver* observer, const DemoChoResult* earlier, exec::RunCache* cache) {
  if (!earlier && cache && cache->size() > 0)
    throw std::invalid_argument("a new design starts with an empty run cache (this one holds " + std::to_string(cache->size()) + " runs)");
  return Loop(arena, evaluator, settings, observer, cache).run(earlier);
}

void check_resumable(const Arena& arena, exec::Evaluator& evaluator, const DemoChoSettings& settings, const DemoChoResult& earlier,
                     exec::RunCache* cache) {
  DemoChoSettings serving = settings;
  serving.serve_cached_runs = true;  // the check replays the cache; it simulates nothing
  Loop(arena, evaluator, serving, nullptr, cache).check(earlier);
}

}  // namespace sms::design
