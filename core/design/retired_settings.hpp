#pragma once
// Demonstration-Cho settings that earlier studios ran and this one does not: the warm starts
// other than continuing the last race, the progress tests other than any lower t, a budget that
// grows after stalls, the final-inside features, and an incremental design's best design taken
// by t alone. Result and experiment files made with one still open, render and name it;
// resuming one is refused, naming the studio that can.
#include <string>
#include <string_view>
#include <vector>

namespace sms::design {

// The last commit of the studio that ran the retired warm starts, progress tests, stall growth
// and features.
inline constexpr std::string_view kRetiredSettingsCommit = "78dcf73";
// The last commit of the studio whose incremental designs took the lowest-t design as the best
// (docs/design.md, "The best design").
inline constexpr std::string_view kBestByTAloneCommit = "dc86a0b";

struct RetiredSetting {
  std::string option;  // as the command line spelled it: "--warm-start"
  std::string value;   // "fresh"
  std::string_view commit = kRetiredSettingsCommit;  // the last studio that ran it
};

// "--warm-start fresh and --progress epsilon".
std::string describe(const std::vector<RetiredSetting>& retired);

// Why a design (or experiment) made with `retired` cannot go on here: names them and the commit.
std::string resume_refusal(const std::vector<RetiredSetting>& retired);

// The kept value of each retired option, as files recorded it: what reads as no retired setting.
inline constexpr std::string_view kKeptWarmStart = "continue";
inline constexpr std::string_view kKeptProgress = "lower";
inline constexpr double kKeptStallGrowth = 1;
inline constexpr std::string_view kRetiredFeatureKind = "final-inside";
// How incremental designs choose their best design, as their files record it ("best_by");
// files without it took the lowest-t design.
inline constexpr std::string_view kBestBy = "t-or-closer";
RetiredSetting best_by_t_alone();

}  // namespace sms::design
