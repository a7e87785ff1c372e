#pragma once
#include <cstdint>
#include <string>

namespace sms {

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
  // one is pushed out by the physics: what the reference Chocolate SCA loop function does (it
  // adds the shelter walls after placing the robots). docs/fidelity.md measures the effect.
  bool obstacles_after_placement = false;
  // Written to the .argos <loop_functions> element, kept as text, never loaded.
  std::string loop_functions_library = "loop-functions/orchestra/libtemplate_loopfunc.so";
  std::string loop_functions_label = "template_loop_functions";
  bool operator==(const MissionSettings&) const = default;
};

}  // namespace sms
