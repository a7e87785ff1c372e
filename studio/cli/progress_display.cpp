#include "studio/cli/progress_display.hpp"

#include <unistd.h>

#include <algorithm>

#include "core/formats/number_text.hpp"

namespace sms::cli {

ProgressDisplay::ProgressDisplay(std::FILE* out)
    : out_(out), terminal_(isatty(fileno(out)) != 0), start_(std::chrono::steady_clock::now()), last_draw_(start_), rate_(start_) {}

void ProgressDisplay::on_progress(int used, int budget) {
  used_ = used;
  budget_ = budget;
  const auto now = std::chrono::steady_clock::now();
  rate_.observe(used, now);
  if (!terminal_) return;
  if (now - last_draw_ < std::chrono::milliseconds(100) && used < budget) return;  // at most 10 redraws a second
  last_draw_ = now;
  draw(used, budget);
}

std::string progress_bar(double share, int width) {
  const int filled = std::clamp(static_cast<int>(share * width), 0, width);
  return "[" + std::string(static_cast<std::size_t>(filled), '#') + std::string(static_cast<std::size_t>(width - filled), '.') + "]";
}

void ProgressDisplay::draw(int used, int budget) {
  const double share = budget > 0 ? static_cast<double>(used) / budget : 0;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(out_, "\r%s %3d%% %d/%d runs, %.0f s%s, iteration %d%s\033[K", progress_bar(share).c_str(), static_cast<int>(share * 100), used,
               budget, seconds, time_left_text(rate_, budget - used).c_str(), iteration_, best_.empty() ? "" : (", best " + best_).c_str());
  std::fflush(out_);
}

void ProgressDisplay::on_iteration(const design::DesignIteration& iteration) {
  iteration_ = iteration.iteration;
  if (!iteration.elites.empty()) best_ = format_rounded(iteration.elites.front().mean_score, 2);
  if (terminal_) {
    draw(used_, budget_);
    return;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(out_, "iteration %d: %d/%d runs, %.1f s%s, best mean score %s\n", iteration.iteration, iteration.budget_used, budget_,
               seconds, time_left_text(rate_, budget_ - iteration.budget_used).c_str(), best_.c_str());
  std::fflush(out_);
}

void ProgressDisplay::finish() {
  if (terminal_) std::fprintf(out_, "\n");
}

}  // namespace sms::cli
