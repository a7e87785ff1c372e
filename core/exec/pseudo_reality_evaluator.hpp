#pragma once
// Robust design (docs/reality.md): every experiment of a batch runs in the pseudo-reality its
// seed draws, so that an irace instance or an EvoStick seed is a (seed, pseudo-reality) pair.
// The design sees this evaluator; its held-out scoring uses the one beneath, in the design model.
#include <vector>

#include "core/exec/evaluator.hpp"

namespace sms::exec {

class PseudoRealityEvaluator final : public Evaluator {
 public:
  // `inner` must run a target with a reality model, and outlive this evaluator.
  explicit PseudoRealityEvaluator(Evaluator& inner) : inner_(inner) {}

  std::vector<Outcome> evaluate(const std::vector<Experiment>& batch) override {
    if (stop_requested()) inner_.request_stop();
    std::vector<Experiment> marked = batch;
    for (Experiment& e : marked) e.in_pseudo_reality = true;
    return inner_.evaluate(marked);
  }
  int parallelism() const override { return inner_.parallelism(); }

 private:
  Evaluator& inner_;
};

}  // namespace sms::exec
