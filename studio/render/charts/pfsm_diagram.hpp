#pragma once
// A probabilistic finite state machine as in thesis figure 2.1: behaviours as circles (the
// initial one with a double rim and an entry arrow), each transition an arrow through a
// diamond holding its condition, labelled with the condition's parameters.
#include <string>
#include <vector>

#include "core/control/pfsm_description.hpp"
#include "core/control/pfsm_usage.hpp"
#include "studio/render/canvas.hpp"

namespace sms::render {

// With `usage`, how runs used the PFSM: a state's fill by its share of the robot-ticks and a
// transition's width by its firings, the figures printed beside them. Each state is named and
// coloured by its number in `state_numbers` (empty: 0, 1, ...): a simplified PFSM keeps the
// original's numbers, so a playback's colours match it. The layout is pfsm_layout.hpp's.
void draw_pfsm_diagram(Canvas& canvas, const control::PfsmDescription& pfsm, const std::string& title,
                       const control::PfsmUsage* usage = nullptr, const std::vector<int>& state_numbers = {});

// "exploration", "attraction" ...; the parameter line ("rwm 50", "att 2.5"), or "".
std::string behaviour_name(control::Behaviour b);
std::string behaviour_parameter(const control::StateDescription& state);
// "black floor", "neighbours >= ..."; the parameters as text ("p 0.5", "xi 3, eta 1.2").
std::string condition_name(control::Condition c);
std::string condition_parameters(const control::TransitionDescription& t);

}  // namespace sms::render
