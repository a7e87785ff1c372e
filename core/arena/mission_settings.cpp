#include "core/arena/mission_settings.hpp"

namespace sms {

std::string_view placement_name(Placement placement) { return placement == Placement::ReferenceGrid ? "reference-grid" : "uniform"; }

std::optional<Placement> placement_named(std::string_view name) {
  if (name == "uniform") return Placement::Uniform;
  if (name == "reference-grid") return Placement::ReferenceGrid;
  return std::nullopt;
}

std::string_view demonstration_hold_name(DemonstrationHold hold) { return hold == DemonstrationHold::AtTheEnd ? "at-the-end" : "throughout"; }

std::optional<DemonstrationHold> demonstration_hold_named(std::string_view name) {
  if (name == "throughout") return DemonstrationHold::Throughout;
  if (name == "at-the-end") return DemonstrationHold::AtTheEnd;
  return std::nullopt;
}

}  // namespace sms
