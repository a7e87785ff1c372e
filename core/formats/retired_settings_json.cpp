#include "core/formats/retired_settings_json.hpp"

#include <algorithm>
#include <array>
#include <string_view>

#include "core/formats/json_fields.hpp"

namespace sms {

namespace {

using nlohmann::json;

// Every value an earlier studio wrote for the retired options.
constexpr std::array<std::string_view, 9> kWarmStarts = {"none",    "elites",  "archive", "models",   "continue",
                                                         "restart", "widen",   "fresh",   "alternate"};
constexpr std::array<std::string_view, 3> kProgressTests = {"lower", "epsilon", "epsilon-races"};
constexpr double kLargestStallGrowth = 16;

template <std::size_t N>
bool read_named(const json& doc, const char* key, const char* option, const std::array<std::string_view, N>& written,
                std::string_view kept, std::vector<design::RetiredSetting>& retired, std::string& error) {
  const auto it = doc.find(key);
  if (it == doc.end()) return true;
  if (!it->is_string() || std::find(written.begin(), written.end(), it->get<std::string>()) == written.end()) {
    error = "/" + std::string(key) + ": expected one of " + std::to_string(N) + " names an earlier studio wrote";
    return false;
  }
  if (it->get<std::string>() != kept) retired.push_back({option, it->get<std::string>()});
  return true;
}

}  // namespace

bool records_retired_features(const json& doc) {
  const auto it = doc.find("features");
  return it != doc.end() && it->is_string() && it->get<std::string>() == design::kRetiredFeatureKind;
}

// Whether `doc` is of an incremental Demonstration-Cho design: a design result or job settings
// of that protocol, or an experiment of version 2 or later with the method demo-cho (which
// version 1 used for the thesis's loop).
bool incremental_demo_cho(const json& doc) {
  if (doc.contains("protocol")) return doc["protocol"] == "incremental";
  if (json_fields::string_or(doc, "format") != "swarm-mission-studio/experiment" || !doc.contains("version") || !doc["version"].is_number() ||
      doc["version"].get<double>() < 2)
    return false;
  // Experiments written before "methods" ran every method.
  const auto methods = doc.find("methods");
  if (methods == doc.end()) return true;
  return methods->is_array() && std::any_of(methods->begin(), methods->end(), [](const json& m) { return m == "demo-cho"; });
}

bool read_best_by(const json& doc, std::vector<design::RetiredSetting>& retired, std::string& error) {
  const auto it = doc.find("best_by");
  if (it == doc.end()) {
    if (incremental_demo_cho(doc)) retired.push_back(design::best_by_t_alone());
    return true;
  }
  if (!it->is_string() || it->get<std::string>() != design::kBestBy) {
    error = "/best_by: expected \"" + std::string(design::kBestBy) + "\"";
    return false;
  }
  return true;
}

bool read_retired_settings(const json& doc, std::vector<design::RetiredSetting>& retired, std::string& error) {
  if (records_retired_features(doc)) retired.push_back({"--features", std::string(design::kRetiredFeatureKind)});
  if (!read_best_by(doc, retired, error)) return false;
  if (!read_named(doc, "warm_start", "--warm-start", kWarmStarts, design::kKeptWarmStart, retired, error) ||
      !read_named(doc, "progress", "--progress", kProgressTests, design::kKeptProgress, retired, error))
    return false;
  if (!doc.contains("stall_growth")) return true;
  double growth = 1;
  if (!json_fields::bounded_number(doc, "stall_growth", 1, kLargestStallGrowth, growth, error)) return false;
  if (growth != design::kKeptStallGrowth) retired.push_back({"--stall-growth", json(growth).dump()});
  return true;
}

}  // namespace sms
