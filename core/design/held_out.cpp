#include "core/design/held_out.hpp"

#include <stdexcept>

#include "core/stats/summary.hpp"

namespace sms::design {

HeldOutScore score_held_out(exec::Evaluator& evaluator, exec::ControllerKind kind, const std::string& controller, int runs,
                            std::uint64_t first_seed) {
  if (runs < 1) throw std::invalid_argument("a held-out score needs at least one run");
  std::vector<exec::Experiment> batch;
  for (int r = 0; r < runs; ++r) batch.push_back({kind, controller, first_seed + static_cast<std::uint64_t>(r)});
  std::vector<double> scores;
  for (const exec::Outcome& o : evaluator.evaluate(batch)) scores.push_back(o.score);
  const stats::Summary s = stats::summarise(scores);
  return {runs, first_seed, s.mean, s.sd};
}

std::optional<HeldOutScore> score_finished_design(exec::Evaluator& evaluator, exec::ControllerKind kind, const std::string& controller,
                                                  int runs, std::uint64_t first_seed, bool& stopped) {
  if (runs == 0 || stopped || controller.empty()) return std::nullopt;
  try {
    return score_held_out(evaluator, kind, controller, runs, first_seed);
  } catch (const exec::Cancelled&) {
    stopped = true;
    return std::nullopt;
  }
}

}  // namespace sms::design
