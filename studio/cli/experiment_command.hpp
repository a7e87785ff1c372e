#pragma once
namespace CLI {
class App;
}

namespace sms::cli {

// `studio experiment`: the thesis's protocol on one mission (K designs x 3 methods).
void add_experiment(CLI::App& app, int& exit_code);

}  // namespace sms::cli
