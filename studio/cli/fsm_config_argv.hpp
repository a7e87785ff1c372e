#pragma once
// irace's AutoMoDe target runner passes a controller as separate words after --fsm-config
// (`... --fsm-config --nstates 2 --s0 1 ...`), as the reference automode_main reads it. This
// joins those words into the one value the command line expects.
#include <string>
#include <vector>

namespace sms::cli {

// The arguments with every word after a `--fsm-config` that is followed by `--nstates`
// joined into one; otherwise unchanged.
std::vector<std::string> join_fsm_config_words(int argc, const char* const* argv);

}  // namespace sms::cli
