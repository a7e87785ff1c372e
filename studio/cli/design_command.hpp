#pragma once
namespace CLI {
class App;
}

namespace sms::cli {

// `studio design`: Objective-Cho (chocolate) or Objective-Evo (evostick) on an arena's objective;
// `studio irace-parameters`: the Chocolate space for the irace R package.
void add_design(CLI::App& app, int& exit_code);

}  // namespace sms::cli
