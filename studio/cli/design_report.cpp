#include "studio/cli/design_report.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "core/formats/design_json.hpp"
#include "core/formats/number_text.hpp"

namespace sms::cli {

namespace {

// The writers indent; a JSON string holds no raw newline, so dropping them keeps it valid.
std::string one_line(std::string json) {
  std::replace(json.begin(), json.end(), '\n', ' ');
  return json;
}

}  // namespace

DesignReport::DesignReport(bool json_lines, exec::ControllerKind kind) : json_lines_(json_lines), kind_(kind), bar_(stderr) {}

std::ostream& DesignReport::human() const { return json_lines_ ? std::cerr : std::cout; }

void DesignReport::line(const std::string& type, const std::string& key, const std::string& json) {
  const std::string text = "{\"type\": \"" + type + "\", \"" + key + "\": " + one_line(json) + "}\n";
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
}

void DesignReport::on_progress(int used, int planned) {
  if (!json_lines_) {
    bar_.on_progress(used, planned);
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (now - last_progress_ < std::chrono::milliseconds(200) && used < planned) return;
  last_progress_ = now;
  line("progress", "runs", "{\"used\": " + std::to_string(used) + ", \"planned\": " + std::to_string(planned) + "}");
}

void DesignReport::on_iteration(const design::DesignIteration& iteration) {
  if (json_lines_)
    line("event", "event", write_design_iteration_json(iteration, kind_));
  else
    bar_.on_iteration(iteration);
}

void DesignReport::on_event(const design::DemoChoEvent& e) {
  if (json_lines_) {
    line("event", "event", write_demo_cho_event_json(e));
    return;
  }
  const std::string cached = e.cache_hits > 0 ? " (" + std::to_string(e.cache_hits) + " of this iteration's " +
                                                     std::to_string(e.evaluations()) + " evaluations from the run cache)"
                                               : "";
  std::fprintf(stderr, "%siteration %d: t = %s, best t = %s%s, %d runs%s%s\n", bar_.terminal() ? "\r" : "", e.iteration,
               format_rounded(e.t, 4).c_str(), format_rounded(e.best_t, 4).c_str(),
               e.best_true_score ? (", best design's score " + format_rounded(*e.best_true_score, 2)).c_str() : "", e.runs_used,
               cached.c_str(), bar_.terminal() ? "\033[K" : "");
  std::fflush(stderr);
}

void DesignReport::finish(const std::string* result_json) {
  if (!json_lines_) {
    bar_.finish();
    return;
  }
  if (result_json) line("result", "result", *result_json);
}

}  // namespace sms::cli
