#pragma once
namespace CLI {
class App;
}

namespace sms::cli {

// `studio design`: Objective-Cho (chocolate) or Objective-Evo (evostick) on an arena's objective.
void add_design(CLI::App& app, int& exit_code);

}  // namespace sms::cli
