#pragma once
namespace CLI {
class App;
}

namespace sms::cli {

void add_desktop(CLI::App& app, int& exit_code);

}  // namespace sms::cli
