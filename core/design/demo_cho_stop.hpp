#pragma once
// When a Demonstration-Cho design ends: t = 0, t <= epsilon, --patience iterations with no
// lower t once its --restarts are spent, its N iterations or its N x B simulations. The loop and
// a resumed design's check judge it by the same rule.
#include <optional>

#include "core/design/demo_cho_result.hpp"

namespace sms::design {

// t fell: by more than the max-margin solver's rounding.
bool lower_t(double t, double best);

// The stopping rule after iteration i with t, the last iteration that lowered t being
// last_progress and `spent` the simulations of the iterations so far; with the design's
// restarts: where it would end for no progress and restarts are left, the design starts a new
// line instead (its patience counted again from iteration i: `last_progress` and
// `restarts_made` are updated), and only the iteration cap or the budget can end it.
std::optional<DemoChoEnd> end_or_restart(const DemoChoSettings& s, double epsilon, int i, double t, int& last_progress, int& restarts_made,
                                         long spent);

// Why a design with these events ends after its last one under `settings` (epsilon as
// demo_cho_epsilon gives it), or nothing when it would go on: what tells a finished design from
// one a resume with a larger --iterations or --patience, or a smaller --epsilon, extends.
std::optional<DemoChoEnd> demo_cho_end_after(const DemoChoResult& result, const DemoChoSettings& settings, double epsilon);

}  // namespace sms::design
