#pragma once
// A controller scored in the design model and in pseudo-realities (docs/reality.md): the same
// seeds in each, so that the drop is the reality model's and not the seeds'.
#include <atomic>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/control/controller.hpp"
#include "core/sim/compiled_arena.hpp"
#include "core/sim/reality_model.hpp"
#include "core/sim/run.hpp"

namespace sms::sim {

struct AssessmentSettings {
  int realities = 10;           // pseudo-realities drawn
  int runs = 10;                // runs in the design model and in each pseudo-reality
  std::uint64_t seed = 1;       // the runs' first seed; also the pseudo-realities' draw
  int threads = 1;
  // After each run, from the thread that ran it: the runs done and the runs in all (unset: none).
  std::function<void(int done, int total)> on_run{};
  // When it becomes true, the runs under way end and assess throws AssessmentStopped.
  const std::atomic<bool>* stop = nullptr;
};

struct AssessmentStopped : std::runtime_error {
  AssessmentStopped() : std::runtime_error("the assessment was stopped") {}
};

struct PseudoRealityScores {
  RunReality reality;
  std::vector<double> scores;  // run k has seed seed + k, as the design model's run k
};

struct Assessment {
  std::vector<double> design;               // the design model's scores
  std::vector<PseudoRealityScores> pseudo;  // per pseudo-reality
  std::vector<double> pseudo_pooled() const;
  double design_median() const;
  double pseudo_median() const;
  // The design model's median minus the pooled pseudo-realities' median: what the controller
  // is expected to lose on real robots (negative: a gain).
  double drop() const { return design_median() - pseudo_median(); }
};

// "may lose 73% on real robots: median 3,128 in 10 pseudo-realities against 11,741 in the design
// model (10 runs each)": what the design panels say of an assessment.
std::string robustness_text(const Assessment& assessment);

// Throws PlacementError when the robots cannot be placed; the objective is the arena's.
Assessment assess(const CompiledArena& arena, const control::ControllerFactory& controllers, const RealityModel& model,
                  const RunSettings& settings, const AssessmentSettings& assessment);

}  // namespace sms::sim
