#include "core/exec/controller_text.hpp"

#include "core/control/evostick.hpp"
#include "core/control/pfsm.hpp"
#include "core/control/fsm_config.hpp"

namespace sms::exec {

ControllerParse parse_controller(ControllerKind kind, std::string_view text) {
  ControllerParse out;
  if (kind == ControllerKind::Evostick) {
    auto parsed = control::parse_evostick_weights(std::string(text));
    if (parsed.weights) out.factory = std::make_unique<control::EvostickFactory>(*parsed.weights);
    else out.error = parsed.error;
    return out;
  }
  auto parsed = parse_fsm_config(text);
  if (parsed.error) out.error = describe(*parsed.error);
  else out.factory = std::make_unique<control::PfsmFactory>(std::move(*parsed.pfsm));
  return out;
}

}  // namespace sms::exec
