#include "core/design/retired_settings.hpp"

namespace sms::design {

std::string describe(const std::vector<RetiredSetting>& retired) {
  std::string text;
  for (std::size_t k = 0; k < retired.size(); ++k) {
    if (k > 0) text += k + 1 == retired.size() ? " and " : ", ";
    text += retired[k].option + " " + retired[k].value;
  }
  return text;
}

std::string resume_refusal(const std::vector<RetiredSetting>& retired) {
  return "it was made with " + describe(retired) + ", which this studio no longer runs (the studio at commit " +
         std::string(kRetiredSettingsCommit) + " resumes it)";
}

}  // namespace sms::design
