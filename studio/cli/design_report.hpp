#pragma once
// Where `studio design` tells what happens: for people, a progress bar (or plain lines) and
// one line per Demonstration-Cho iteration on stderr; for programs (--json-lines), one JSON
// object per line on stdout -- progress, each iteration's event, and last the result. The
// studio server reads that stream from the designs it launches (docs/cluster.md).
#include <chrono>
#include <iosfwd>
#include <string>

#include "core/design/demonstration_cho.hpp"
#include "core/design/objective_design.hpp"
#include "core/exec/experiment.hpp"
#include "studio/cli/progress_display.hpp"

namespace sms::cli {

class DesignReport final : public design::DesignObserver, public design::DemoChoObserver {
 public:
  DesignReport(bool json_lines, exec::ControllerKind kind);

  void on_progress(int used, int planned) override;
  void on_iteration(const design::DesignIteration& iteration) override;
  void on_event(const design::DemoChoEvent& event) override;
  // Ends the bar's line; with --json-lines, writes {"type": "result", "result": ...}.
  void finish(const std::string* result_json);
  // Where sentences for people go: stdout, or stderr when stdout carries JSON lines.
  std::ostream& human() const;
  bool json_lines() const { return json_lines_; }

 private:
  void line(const std::string& type, const std::string& key, const std::string& json);

  bool json_lines_;
  exec::ControllerKind kind_;
  ProgressDisplay bar_;
  std::chrono::steady_clock::time_point last_progress_{};
};

}  // namespace sms::cli
