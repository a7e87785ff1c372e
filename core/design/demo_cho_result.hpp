#pragma once
// What a Demonstration-Cho design makes: one event per iteration (the t-curve), the best design
// so far, and how it ended; and the observer that sees each event as it comes.
#include <optional>
#include <string>
#include <vector>

#include "core/design/demo_cho_settings.hpp"

namespace sms::design {

struct DemoChoEvent {
  int iteration = 0;  // i: 0 for the random PFSM_0
  double t = 0;       // the margin t_i
  double w_norm = 0;  // ||w_i|| (1, or 0 once the expert lies in the hull)
  std::string design;       // PFSM_i
  std::string best_design;  // the lowest-t design so far
  double best_t = 0;
  std::optional<double> best_true_score;  // the best design's mean score on held-out seeds
  int runs_used = 0;                      // simulations so far, all kinds
  std::vector<double> features;           // PFSM_i's expected features mu_i: what a resumed design restores
  // This iteration's experiments: simulated, and answered from the run cache (incremental).
  int simulations = 0;
  int cache_hits = 0;
  int evaluations() const { return simulations + cache_hits; }
  int cache_runs = 0;  // incremental: the runs the design's cache holds after the iteration
};

class DemoChoObserver {
 public:
  virtual ~DemoChoObserver() = default;
  virtual void on_event(const DemoChoEvent& event) = 0;
  virtual void on_progress(int used, int planned) { (void)used, (void)planned; }
};

struct DemoChoResult {
  std::vector<DemoChoEvent> events;  // one per iteration: the t-curve
  std::string best_design;
  double best_t = 0;
  std::optional<double> best_true_score;
  int runs_used = 0;
  bool stopped = false;
  DemoChoEnd end = DemoChoEnd::Iterations;
  double epsilon = 0;  // the epsilon the design stopped at (incremental; 0 for the thesis's loop)
};

// The first iteration whose design is `best_design` (the thesis's lowest-t rule picks it); the
// last one when none is.
std::size_t best_iteration(const std::vector<DemoChoEvent>& events, const std::string& best_design);

// Takes `event` into `result` as the design's latest: its t-curve, best design so far and runs
// (what an observer that keeps a running design's result does with each event).
void add_event(DemoChoResult& result, const DemoChoEvent& event);

}  // namespace sms::design
