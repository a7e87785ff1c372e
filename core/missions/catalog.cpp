#include "core/missions/catalog.hpp"

#include <array>

namespace sms::missions {

namespace {

constexpr std::array kCatalog{
    ObjectiveInfo{"AAC", "Aggregation with ambient cues", Direction::Maximise, Timing::PerTick,
                  "sum over ticks of the robots whose centre is on the first black disc patch", true},
    ObjectiveInfo{"Homing", "Homing", Direction::Maximise, Timing::EndTime,
                  "robots whose centre is on the first black patch at the end (count; the fraction is reported too)"},
    ObjectiveInfo{"SAC", "Sheltering with ambient cues", Direction::Maximise, Timing::PerTick,
                  "sum over ticks of the robots strictly inside the first white patch (the shelter)", true},
    ObjectiveInfo{"SCA", "Shelter with constrained access", Direction::Maximise, Timing::PerTick,
                  "sum over ticks of the robots strictly inside the first white patch (the shelter)", true},
    ObjectiveInfo{"CFA", "Coverage with forbidden areas", Direction::Maximise, Timing::EndTime,
                  "max(0, (2.5 - E) * 100), E = mean distance from 10,000 uniform arena points to the closest robot "
                  "not on a black patch (2.5 m when none qualifies)"},
    ObjectiveInfo{"SPC", "Surface and perimeter coverage", Direction::Minimise, Timing::EndTime,
                  "E[d_area]/0.08 + E[d_perimeter]/0.06 over 1,000 points each (0.85 / 0.6 when no robot qualifies)"},
    ObjectiveInfo{"LCN", "Largest covering network", Direction::Maximise, Timing::EndTime,
                  "floor area within 0.25 m of the largest group of robots connected below 0.35 m"},
    ObjectiveInfo{"Foraging", "Foraging", Direction::Maximise, Timing::PerTick,
                  "items delivered: a robot whose centre reaches a black patch (a source) takes an item, and delivers it when its "
                  "centre then reaches the first white patch (the nest)"},
    ObjectiveInfo{"Shift", "Shifting aggregation", Direction::Maximise, Timing::PerTick,
                  "sum over the ticks of the run's first half of the robots whose centre is on the first white patch, then over "
                  "its second half of those on the first black patch",
                  true},
};

}  // namespace

std::span<const ObjectiveInfo> objective_catalog() { return kCatalog; }

const ObjectiveInfo* find_objective(std::string_view name) {
  for (const auto& info : kCatalog) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

}  // namespace sms::missions
