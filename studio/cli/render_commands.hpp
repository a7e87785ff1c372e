#pragma once
namespace CLI {
class App;
}

namespace sms::cli {

// render, render-tplot, render-boxplot and render-fsm.
void add_render_commands(CLI::App& app, int& exit_code);

}  // namespace sms::cli
