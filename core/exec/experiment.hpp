#pragma once
// What the design methods ask of the simulator: run this controller on this seed. The
// controller travels as text (an --fsm-config string or EvoStick weights) so that an
// experiment can cross a process boundary unchanged (studio/cluster).
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/vec2.hpp"

namespace sms::exec {

enum class ControllerKind { Pfsm, Evostick };

struct Experiment {
  ControllerKind kind = ControllerKind::Pfsm;
  std::string controller;  // --fsm-config, or 50 EvoStick weights
  std::uint64_t seed = 0;
  // Run in the pseudo-reality the seed draws from the target's reality model (robust design:
  // an instance is a seed and its pseudo-reality), not in the design model.
  bool in_pseudo_reality = false;
};

struct Outcome {
  double score = 0;                  // the objective's score (0 when the target has none)
  std::vector<Vec2> final_positions;  // where the robots ended
  // Where they were at the run's earlier sampled moments (sim::RunSettings::position_samples),
  // moment after moment: robots x (samples - 1) positions, none by default.
  std::vector<Vec2> earlier_positions{};
  // Trips on the arena's demonstrated flow routes (sim::RunResult::trips), none without flows.
  std::vector<int> trips{};
  // Where they were at the ticks the arena's demonstrated moments stand for
  // (sim::RunResult::moment_samples), tick after tick: robots x ticks positions, none without.
  std::vector<Vec2> moment_positions{};
};

}  // namespace sms::exec
