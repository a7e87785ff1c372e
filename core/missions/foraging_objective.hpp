#pragma once
// Foraging (AutoMoDe-Vanilla's two-spot foraging, missions.md section 6): a robot that reaches a
// source picks up an item; one carrying an item that reaches the nest delivers it. The score is
// the items delivered during the run.
#include <vector>

#include "core/missions/objective.hpp"

namespace sms::missions {

class ForagingObjective final : public Objective {
 public:
  // sources: where items are picked up (the arena's black patches); nest: where they are
  // delivered (its first white patch).
  ForagingObjective(std::vector<Area> sources, Area nest) : sources_(std::move(sources)), nest_(std::move(nest)) {}
  void reset() override {
    carrying_.clear();
    delivered_ = 0;
  }
  void observe_tick(const std::vector<Vec2>& positions) override;
  ObjectiveScore finish(const std::vector<Vec2>&) override { return {static_cast<double>(delivered_), {}}; }

 private:
  std::vector<Area> sources_;
  Area nest_;
  std::vector<char> carrying_;  // per robot, in the swarm's order
  int delivered_ = 0;
};

}  // namespace sms::missions
