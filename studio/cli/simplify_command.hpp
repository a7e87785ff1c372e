#pragma once
namespace CLI {
class App;
}

namespace sms::cli {

// `studio simplify ARENA --fsm-config S`: the smaller equivalent PFSM for that arena, what was
// removed and why, and with --check N the two controllers' scores compared over N seeds.
void add_simplify(CLI::App& app, int& exit_code);

}  // namespace sms::cli
