#include "core/design/retired_settings.hpp"

#include <algorithm>

namespace sms::design {

std::string describe(const std::vector<RetiredSetting>& retired) {
  std::string text;
  for (std::size_t k = 0; k < retired.size(); ++k) {
    if (k > 0) text += k + 1 == retired.size() ? " and " : ", ";
    text += retired[k].option + " " + retired[k].value;
  }
  return text;
}

// The studio that resumes a file is the oldest that ran all its settings: the one that retired
// the warm starts also took the lowest-t design.
std::string resume_refusal(const std::vector<RetiredSetting>& retired) {
  const bool oldest = std::any_of(retired.begin(), retired.end(), [](const RetiredSetting& r) { return r.commit == kRetiredSettingsCommit; });
  const std::string_view commit = oldest || retired.empty() ? kRetiredSettingsCommit : retired.front().commit;
  return "it was made with " + describe(retired) + ", which this studio no longer runs (the studio at commit " + std::string(commit) +
         " resumes it)";
}

RetiredSetting best_by_t_alone() { return {"the best design", "by t alone", kBestByTAloneCommit}; }

}  // namespace sms::design
