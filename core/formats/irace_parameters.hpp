#pragma once
// A parameter space as the parameter file of the irace R package, so that R irace can tune
// the same space through `studio simulate` (tests/irace).
#include <string>

#include "core/design/parameter_space.hpp"

namespace sms {

std::string write_irace_parameters(const design::ParameterSpace& space);

}  // namespace sms
