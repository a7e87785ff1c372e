#include "studio/cli/experiment_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <string>

#include "core/formats/number_text.hpp"
#include "core/stats/box_stats.hpp"
#include "studio/cli/progress_display.hpp"

namespace sms::cli {

ExperimentReport::ExperimentReport(std::FILE* out, ExperimentSaver* saver)
    : out_(out), terminal_(isatty(fileno(out)) != 0), saver_(saver), start_(std::chrono::steady_clock::now()), last_draw_(start_),
      last_design_(start_), rate_(start_) {}

double ExperimentReport::seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

void ExperimentReport::on_runs(int used, int planned) {
  used_ = used;
  planned_ = planned;
  const auto now = std::chrono::steady_clock::now();
  rate_.observe(used, now);
  // A terminal is redrawn at most 10 times a second; a log gets a line a minute.
  if (now - last_draw_ < (terminal_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(60000))) return;
  last_draw_ = now;
  draw(terminal_ ? "\033[K" : "\n");
}

// "[#####.........] 31% 37,210/120,300 runs, 1,204 s, about 2,690 s left"
void ExperimentReport::draw(const char* end) {
  const double share = planned_ > 0 ? static_cast<double>(used_) / planned_ : 0;
  const double elapsed = seconds();
  const std::string left = time_left_text(rate_, planned_ - used_);
  std::fprintf(out_, "%s%s %3d%% %d/%d runs, %.0f s%s%s", terminal_ ? "\r" : "", progress_bar(share).c_str(), static_cast<int>(share * 100),
               used_, planned_, elapsed, left.c_str(), end);
  std::fflush(out_);
  drawn_ = terminal_;
}

void ExperimentReport::on_design(const design::ExperimentResult& so_far, int total) {
  const auto now = std::chrono::steady_clock::now();
  if (saver_) saver_->design_done(so_far, std::chrono::duration<double>(now - last_design_).count());
  last_design_ = now;
  const design::DesignOutcome& o = so_far.designs.back();
  std::fprintf(out_, "%s%d/%d: %s design %d scores %s (%.0f s)\n", drawn_ ? "\r\033[K" : "", static_cast<int>(so_far.designs.size()),
               total, o.method.c_str(), o.design, format_rounded(o.score, 2).c_str(), seconds());
  std::fflush(out_);
  if (terminal_) draw("\033[K");
}

void ExperimentReport::finish() {
  if (drawn_) std::fprintf(out_, "\n");
  drawn_ = false;
}

// "-" for a method whose designs do not record their simulations (experiment files of version 1).
static std::string median_runs_text(const design::ExperimentResult& result, const std::string& method) {
  const std::optional<double> runs = design::median_runs(result, method);
  return runs ? format_rounded(*runs, 0) : "-";
}

std::string summary_table(const design::ExperimentResult& result) {
  const auto number = [](double v) { return format_rounded(v, 1); };
  char line[256];
  std::snprintf(line, sizeof line, "%-16s %7s %10s  %-23s  %-23s %10s %10s %12s\n", "method", "designs", "median", "notch", "hinges",
                "min", "max", "median runs");
  std::string out = line;
  for (const auto& [method, scores] : design::scores_by_method(result)) {
    const stats::BoxStats b = stats::box_stats(scores);
    const auto [min, max] = std::minmax_element(scores.begin(), scores.end());
    std::snprintf(line, sizeof line, "%-16s %7zu %10s  %-23s  %-23s %10s %10s %12s\n", method.c_str(), scores.size(),
                  number(b.median).c_str(), (number(b.notch_low) + " .. " + number(b.notch_high)).c_str(),
                  (number(b.lower_hinge) + " .. " + number(b.upper_hinge)).c_str(), number(*min).c_str(), number(*max).c_str(),
                  median_runs_text(result, method).c_str());
    out += line;
  }
  return out;
}

}  // namespace sms::cli
