#include "studio/cli/fsm_config_argv.hpp"

namespace sms::cli {

std::vector<std::string> join_fsm_config_words(int argc, const char* const* argv) {
  std::vector<std::string> args(argv, argv + argc);
  for (std::size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i] != "--fsm-config" || args[i + 1] != "--nstates") continue;
    std::string joined;
    for (std::size_t k = i + 1; k < args.size(); ++k) joined += (joined.empty() ? "" : " ") + args[k];
    args.resize(i + 1);
    args.push_back(joined);
    break;
  }
  return args;
}

}  // namespace sms::cli
