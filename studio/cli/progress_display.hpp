#pragma once
// Design progress on the terminal: a bar with the time left redrawn in place on a terminal,
// plain lines per iteration otherwise (a log file, a pipe).
#include <chrono>
#include <cstdio>
#include <string>

#include "core/design/objective_design.hpp"
#include "studio/cli/run_rate.hpp"

namespace sms::cli {

// "[#########.....................]": `share` (0..1) of `width` characters filled.
std::string progress_bar(double share, int width = 30);

class ProgressDisplay final : public design::DesignObserver {
 public:
  explicit ProgressDisplay(std::FILE* out);
  void on_progress(int used, int budget) override;
  void on_iteration(const design::DesignIteration& iteration) override;
  void finish();
  bool terminal() const { return terminal_; }

 private:
  void draw(int used, int budget);

  std::FILE* out_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  RunRate rate_;
  std::string best_;
  int iteration_ = 0;
  int used_ = 0, budget_ = 0;
};

}  // namespace sms::cli
