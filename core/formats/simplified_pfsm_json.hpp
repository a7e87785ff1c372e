#pragma once
// What the studio tells programs about a PFSM in an arena, as JSON: a simplified PFSM (`studio
// simplify --json`: both controllers, the counts before and after, what was removed and why,
// the score check when there was one) and how runs use its states and transitions.
#include <optional>
#include <string>

#include "core/control/pfsm_simplify.hpp"
#include "core/control/pfsm_usage.hpp"
#include "core/stats/two_sample.hpp"

namespace sms {

// The usage of a PFSM's states and transitions (`studio render-fsm --usage ARENA --json`):
// per state its share of the robot-ticks, per transition its firings per run.
std::string write_pfsm_usage_json(const control::PfsmDescription& pfsm, const control::PfsmUsage& usage);

std::string write_simplified_pfsm_json(const control::PfsmDescription& original, const control::SimplifiedPfsm& simplified,
                                       const std::optional<stats::TwoSampleComparison>& check);

}  // namespace sms
