#pragma once
// A controller given as text -- an AutoMoDe --fsm-config or 50 EvoStick weights -- made into
// the factory a run uses. One reading for the design workers, `studio simulate` and the
// server; each adds its own name for the field to the error.
#include <memory>
#include <string>
#include <string_view>

#include "core/control/controller.hpp"
#include "core/exec/experiment.hpp"

namespace sms::exec {

struct ControllerParse {
  std::unique_ptr<control::ControllerFactory> factory;  // null when the text does not read
  std::string error;                                    // what is wrong, e.g. "token 3 '--s0': ..."
};

ControllerParse parse_controller(ControllerKind kind, std::string_view text);

}  // namespace sms::exec
