#pragma once
// Whether a run saved earlier can go on under this command's settings: the checks that
// `studio design --resume` and `studio experiment --resume` share. Each says why not in the
// user's terms ("it was run with --budget 60, not 80"); an empty string means it can.
#include <cstdint>
#include <string>

#include "core/design/features.hpp"
#include "core/design/irace.hpp"

namespace sms::cli {

struct ResumableSettings {
  std::string arena_digest;  // text_digest of the arena's JSON as it ran (empty: not recorded)
  int budget = 0;
  std::uint64_t seed = 0;
  design::FeatureKind features{};
  design::FeatureTiming features_over{};
  design::RaceTest race_test{};
};

std::string setting_differs(const char* option, const std::string& then, const std::string& now);
std::string resume_mismatch(const ResumableSettings& then, const ResumableSettings& now);

}  // namespace sms::cli
