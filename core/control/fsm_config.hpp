#pragma once
// The AutoMoDe --fsm-config string (robot-and-controllers.md 5.4), read and written exactly
// like ARGoS3-AutoMoDe does -- except that a malformed string is rejected, never trimmed.
#include <optional>
#include <string>
#include <string_view>

#include "core/control/pfsm_description.hpp"

namespace sms {

struct FsmConfigError {
  std::size_t token_index = 0;  // 0-based position of the offending token (its value counts too)
  std::string token;            // the offending token, or empty at the end of the string
  std::string message;
};

struct FsmConfigParse {
  std::optional<control::PfsmDescription> pfsm;
  std::optional<FsmConfigError> error;
};

FsmConfigParse parse_fsm_config(std::string_view text);
std::string write_fsm_config(const control::PfsmDescription& pfsm);
// "token 7 '--rwm1': ..." for terminals.
std::string describe(const FsmConfigError& error);

}  // namespace sms
