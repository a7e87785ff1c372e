// What a Demonstration-Cho design makes (demo_cho_result.hpp): its best iteration, and a
// running design's result kept event by event.
#include "core/design/demo_cho_result.hpp"

namespace sms::design {

std::size_t best_iteration(const std::vector<DemoChoEvent>& events, const std::string& best_design) {
  for (std::size_t k = 0; k < events.size(); ++k)
    if (events[k].design == best_design) return k;
  return events.empty() ? 0 : events.size() - 1;
}

void add_event(DemoChoResult& result, const DemoChoEvent& event) {
  result.events.push_back(event);
  result.best_design = event.best_design;
  result.best_t = event.best_t;
  result.best_true_score = event.best_true_score;
  result.runs_used = event.runs_used;
}

}  // namespace sms::design
