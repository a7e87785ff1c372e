#pragma once
// How `studio experiment` tells what happens, on stderr: the experiment's runs so far with an
// estimate of the time left from the recent pace (a bar redrawn in place on a terminal, a line
// a minute in a log), and a line for every design done. A design takes minutes to hours, so
// the bar counts runs, not designs.
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>

#include "core/design/experiment.hpp"
#include "studio/cli/run_rate.hpp"

namespace sms::cli {

class ExperimentReport final : public design::ExperimentProgress {
 public:
  // `on_done` runs after each design with every design so far, and after each iteration of a
  // Demonstration-Cho design with it in progress (to save them at once).
  using DesignsDone = std::function<void(const design::ExperimentResult&)>;
  ExperimentReport(std::FILE* out, DesignsDone on_done);

  void on_runs(int used, int planned) override;
  void on_design(const design::ExperimentResult& so_far, int total) override;
  void on_iteration(const design::ExperimentResult& so_far) override {
    if (on_done_) on_done_(so_far);
  }
  // Ends the bar's line.
  void finish();

 private:
  void draw(const char* end);
  double seconds() const;

  std::FILE* out_;
  bool terminal_;
  DesignsDone on_done_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  RunRate rate_;
  int used_ = 0, planned_ = 0;
  bool drawn_ = false;
};

// The scores per method as a table for people: designs, median with its notch (the median's
// ~95% interval: two methods differ when these do not overlap), hinges, min and max.
std::string summary_table(const design::ExperimentResult& result);

}  // namespace sms::cli
