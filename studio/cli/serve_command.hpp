#pragma once
namespace CLI {
class App;
}

namespace sms::cli {

// `studio serve`'s options and action, on the root of studio-serve (studio/serve_main.cpp),
// which `studio serve` runs in its place.
void configure_serve(CLI::App& app, int& exit_code);

}  // namespace sms::cli
