#pragma once
// The AutoMoDe-Chocolate design space (robot-and-controllers.md 5.4): 133 parameters, and the
// mapping of each of its points to an --fsm-config and back.
#include <optional>
#include <string>

#include "core/control/pfsm_description.hpp"
#include "core/design/parameter_space.hpp"

namespace sms::design {

const ParameterSpace& chocolate_space();

control::PfsmDescription to_pfsm(const Configuration& c);
std::string to_fsm_config(const Configuration& c);
// The point of the grammar for a PFSM (std::nullopt when it has more than 4 states or
// transitions, or a parameter outside the grammar's domain).
std::optional<Configuration> from_pfsm(const control::PfsmDescription& pfsm);

}  // namespace sms::design
