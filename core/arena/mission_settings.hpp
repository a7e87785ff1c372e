#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace sms {

// How the robots not placed by hand get their start (missions.md section 2).
enum class Placement {
  Uniform,        // each drawn in turn, clear of the robots placed before it
  ReferenceGrid,  // as the reference Chocolate loop functions: the robots wait on the .argos file's
                  // creation grid and move one at a time, in the string order of their ids,
                  // a try refused when it meets a robot placed or still waiting
};
std::string_view placement_name(Placement placement);  // "uniform", "reference-grid"
std::optional<Placement> placement_named(std::string_view name);

// When the swarm should be in the demonstrations' configuration, as the user who placed them
// says (a demonstration is a configuration, and it cannot tell): Demonstration-Cho's
// incremental protocol takes a run's features over the run or over its second half by it
// (design::default_features_over, docs/design.md "When the demonstrations hold").
enum class DemonstrationHold {
  Throughout,  // early and until the end: missions that count every tick (AAC, SAC, SCA)
  AtTheEnd,    // by the end: missions that look at the final state (Homing, CFA, SPC, LCN)
};
std::string_view demonstration_hold_name(DemonstrationHold hold);  // "throughout", "at-the-end"
std::optional<DemonstrationHold> demonstration_hold_named(std::string_view name);

struct MissionSettings {
  std::string name = "untitled";
  // Name of an objective of the mission catalogue (core/missions/catalog.hpp); empty when the
  // mission is given by demonstrations only.
  std::string objective;
  int robots = 20;
  double length_s = 120;
  int ticks_per_second = 10;
  std::uint64_t seed = 0;
  // Robots are placed as if the obstacles were not there yet, and a robot that starts inside
  // one is not pushed out of it: what the reference Chocolate SCA loop function and physics do
  // (it adds the shelter walls after placing the robots). docs/fidelity.md measures the effect.
  bool obstacles_after_placement = false;
  Placement placement = Placement::Uniform;
  DemonstrationHold demonstrations_hold = DemonstrationHold::Throughout;
  // Written to the .argos <loop_functions> element, kept as text, never loaded.
  std::string loop_functions_library = "loop-functions/orchestra/libtemplate_loopfunc.so";
  std::string loop_functions_label = "template_loop_functions";
  bool operator==(const MissionSettings&) const = default;
};

}  // namespace sms
