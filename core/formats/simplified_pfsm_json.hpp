#pragma once
// A simplified PFSM as JSON (`studio simplify --json`): both controllers, the counts before and
// after, what was removed and why, and the score check when there was one.
#include <optional>
#include <string>

#include "core/control/pfsm_simplify.hpp"
#include "core/stats/two_sample.hpp"

namespace sms {

int transition_count(const control::PfsmDescription& pfsm);

std::string write_simplified_pfsm_json(const control::PfsmDescription& original, const control::SimplifiedPfsm& simplified,
                                       const std::optional<stats::TwoSampleComparison>& check);

}  // namespace sms
