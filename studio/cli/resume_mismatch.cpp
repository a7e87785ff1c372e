#include "studio/cli/resume_mismatch.hpp"

namespace sms::cli {

std::string setting_differs(const char* option, const std::string& then, const std::string& now) {
  return "it was run with " + std::string(option) + " " + then + ", not " + now;
}

std::string resume_mismatch(const ResumableSettings& then, const ResumableSettings& now) {
  if (then.arena_digest.empty()) return "it was written by an older studio, which did not record the arena it ran";
  if (then.arena_digest != now.arena_digest)
    return "it was run on another arena or run length (the mission or its file changed since)";
  if (then.budget != now.budget) return setting_differs("--budget", std::to_string(then.budget), std::to_string(now.budget));
  if (then.seed != now.seed) return setting_differs("--seed", std::to_string(then.seed), std::to_string(now.seed));
  if (then.features != now.features)
    return setting_differs("--features", std::string(design::feature_kind_name(then.features)),
                           std::string(design::feature_kind_name(now.features)));
  if (then.features_over != now.features_over)
    return setting_differs("--features-over", std::string(design::feature_timing_name(then.features_over)),
                           std::string(design::feature_timing_name(now.features_over)));
  if (then.race_test != now.race_test)
    return setting_differs("--test-type", std::string(design::race_test_name(then.race_test)),
                           std::string(design::race_test_name(now.race_test)));
  return "";
}

}  // namespace sms::cli
