// When a Demonstration-Cho design ends (demo_cho_stop.hpp): one rule for the loop and for the
// check of a saved design.
#include "core/design/demo_cho_stop.hpp"

#include <algorithm>

namespace sms::design {

bool lower_t(double t, double best) { return t < best - 1e-9 * std::max(1.0, best); }

namespace {

// The loop's stopping rule after iteration i with t, the last iteration that lowered t being
// last_progress and `spent` the simulations of the iterations so far.
std::optional<DemoChoEnd> end_rule(const DemoChoSettings& s, double epsilon, int i, double t, int last_progress, long spent) {
  const bool incremental = s.protocol == DemoChoProtocol::Incremental;
  if (t == 0) return DemoChoEnd::Matched;  // the expert is matched, w undefined
  if (incremental && t <= epsilon) return DemoChoEnd::Converged;
  if (incremental && s.patience > 0 && i - last_progress >= s.patience) return DemoChoEnd::NoProgress;
  if (i >= s.iterations) return DemoChoEnd::Iterations;
  // With B per iteration this never comes before the N iterations end; what is left is too
  // little for an iteration once earlier ones took more.
  if (incremental && demo_cho_design_budget(s) - spent < s.budget_per_iteration) return DemoChoEnd::Budget;
  return std::nullopt;
}

}  // namespace

std::optional<DemoChoEnd> end_or_restart(const DemoChoSettings& s, double epsilon, int i, double t, int& last_progress, int& restarts_made,
                                         long spent) {
  const std::optional<DemoChoEnd> end = end_rule(s, epsilon, i, t, last_progress, spent);
  if (end != DemoChoEnd::NoProgress || s.protocol != DemoChoProtocol::Incremental || restarts_made >= s.restarts) return end;
  last_progress = i;
  ++restarts_made;
  return end_rule(s, epsilon, i, t, last_progress, spent);
}

std::optional<DemoChoEnd> demo_cho_end_after(const DemoChoResult& result, const DemoChoSettings& settings, double epsilon) {
  if (result.events.empty()) return std::nullopt;
  // As the loop tracks them: the last iteration that made progress, and its t.
  double progress_t = result.events.front().t;
  int last_progress = result.events.front().iteration;
  int restarts_made = 0;
  long spent = 0;
  std::optional<DemoChoEnd> end;
  for (const DemoChoEvent& e : result.events) {
    if (lower_t(e.t, progress_t)) last_progress = e.iteration, progress_t = e.t;
    spent += e.simulations;
    end = end_or_restart(settings, epsilon, e.iteration, e.t, last_progress, restarts_made, spent);
  }
  return end;
}

}  // namespace sms::design
