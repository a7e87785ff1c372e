#pragma once
namespace CLI {
class App;
}

namespace sms::cli {

// `studio calibrate`: runs the reference calibration table and compares our scores with it.
void add_calibrate(CLI::App& app, int& exit_code);

}  // namespace sms::cli
