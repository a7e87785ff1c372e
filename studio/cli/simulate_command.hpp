#pragma once
namespace CLI {
class App;
}

namespace sms::cli {

// `studio simulate`: runs a controller in an arena and prints "Score X", as automode_main does.
void add_simulate(CLI::App& app, int& exit_code);

}  // namespace sms::cli
