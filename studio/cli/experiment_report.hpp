#pragma once
// How `studio experiment` tells what happens, on stderr: the experiment's runs so far with an
// estimate of the time left from the recent pace (a bar redrawn in place on a terminal, a line
// a minute in a log), and a line for every design done. A design takes minutes to hours, so
// the bar counts runs, not designs.
#include <chrono>
#include <cstdio>
#include <string>

#include "core/design/experiment.hpp"
#include "studio/cli/run_rate.hpp"

namespace sms::cli {

// What the experiment keeps as it goes (the CLI saves its files).
class ExperimentSaver {
 public:
  virtual ~ExperimentSaver() = default;
  // After each design with every design so far; `seconds`: the newest one's wall time here.
  virtual void design_done(const design::ExperimentResult& so_far, double seconds) = 0;
  // After each iteration of a Demonstration-Cho design, with it in progress and, for the
  // incremental protocol, the runs it has made.
  virtual void iteration_done(const design::ExperimentResult& so_far, const exec::RunCache* runs) = 0;
};

class ExperimentReport final : public design::ExperimentProgress {
 public:
  ExperimentReport(std::FILE* out, ExperimentSaver* saver);

  void on_runs(int used, int planned) override;
  void on_design(const design::ExperimentResult& so_far, int total) override;
  void on_iteration(const design::ExperimentResult& so_far, const exec::RunCache* runs) override {
    if (saver_) saver_->iteration_done(so_far, runs);
  }
  // Ends the bar's line.
  void finish();

 private:
  void draw(const char* end);
  double seconds() const;

  std::FILE* out_;
  bool terminal_;
  ExperimentSaver* saver_;
  std::chrono::steady_clock::time_point start_, last_draw_, last_design_;
  RunRate rate_;
  int used_ = 0, planned_ = 0;
  bool drawn_ = false;
};

// The scores per method as a table for people: designs, median with its notch (the median's
// ~95% interval: two methods differ when these do not overlap), hinges, min, max, and the
// median of the simulations a design used.
std::string summary_table(const design::ExperimentResult& result);

}  // namespace sms::cli
