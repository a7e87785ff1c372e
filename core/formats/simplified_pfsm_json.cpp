#include "core/formats/simplified_pfsm_json.hpp"

#include <nlohmann/json.hpp>

#include "core/control/fsm_config.hpp"

namespace sms {

std::string write_simplified_pfsm_json(const control::PfsmDescription& original, const control::SimplifiedPfsm& simplified,
                                       const std::optional<stats::TwoSampleComparison>& check) {
  nlohmann::json removed = nlohmann::json::array();
  for (const control::PfsmRemoval& r : simplified.removed) {
    nlohmann::json item{{"state", r.state}, {"reason", r.reason}};
    if (r.transition >= 0) item["transition"] = r.transition;
    removed.push_back(item);
  }
  nlohmann::json out{{"fsm_config", write_fsm_config(simplified.pfsm)},
                     {"original", write_fsm_config(original)},
                     {"states", {original.states.size(), simplified.pfsm.states.size()}},
                     {"transitions", {transition_count(original), transition_count(simplified.pfsm)}},
                     {"removed", removed},
                     {"same_random_draws", simplified.same_random_draws}};
  if (check)
    out["check"] = {{"runs", check->a.n},
                    {"original_mean", check->a.mean},
                    {"simplified_mean", check->b.mean},
                    {"difference", check->difference},
                    {"standard_error", check->standard_error},
                    {"rank_sum_p", check->rank_sum_p},
                    {"identical", check->identical},
                    {"alike", check->alike()}};
  return out.dump(1) + "\n";
}

std::string write_pfsm_usage_json(const control::PfsmDescription& pfsm, const control::PfsmUsage& usage) {
  nlohmann::json states = nlohmann::json::array();
  for (std::size_t s = 0; s < pfsm.states.size(); ++s) {
    nlohmann::json transitions = nlohmann::json::array();
    for (std::size_t k = 0; k < pfsm.states[s].transitions.size(); ++k)
      transitions.push_back({{"to", control::destination_state(static_cast<int>(s), pfsm.states[s].transitions[k].destination_index)},
                             {"firings", usage.firings[s][k]},
                             {"firings_per_run", usage.firings_per_run(static_cast<int>(s), static_cast<int>(k))}});
    states.push_back({{"state", s}, {"robot_ticks", usage.ticks_in_state[s]}, {"share", usage.share(static_cast<int>(s))}, {"transitions", transitions}});
  }
  const nlohmann::json out{{"fsm_config", write_fsm_config(pfsm)}, {"runs", usage.runs}, {"robot_ticks", usage.robot_ticks}, {"states", states}};
  return out.dump(1) + "\n";
}

}  // namespace sms
