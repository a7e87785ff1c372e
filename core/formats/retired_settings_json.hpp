#pragma once
// The retired Demonstration-Cho settings (core/design/retired_settings.hpp) as result and
// experiment files recorded them: "warm_start", "progress", "stall_growth", "features":
// "final-inside", and an incremental design's file without "best_by".
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/design/retired_settings.hpp"

namespace sms {

// Adds to `retired` each setting of `doc` that this studio no longer runs; a value that no
// studio ever wrote is false, with `error` naming the key.
bool read_retired_settings(const nlohmann::json& doc, std::vector<design::RetiredSetting>& retired, std::string& error);

// Whether `doc` names the retired final-inside features (then "features" is not read as a kind).
bool records_retired_features(const nlohmann::json& doc);

}  // namespace sms
