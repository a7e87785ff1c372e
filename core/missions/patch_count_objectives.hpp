#pragma once
// Objectives that count robots on a floor patch: AAC, SAC, SCA per tick, Homing at the end.
#include "core/missions/objective.hpp"

namespace sms::missions {

// Sum over the ticks of the robots whose centre is inside `patch` (strictly, when asked).
class PatchOccupancyOverTime final : public Objective {
 public:
  PatchOccupancyOverTime(Area patch, bool strictly_inside) : patch_(std::move(patch)), strict_(strictly_inside) {}
  void reset() override { total_ = 0; }
  void observe_tick(const std::vector<Vec2>& positions) override;
  ObjectiveScore finish(const std::vector<Vec2>&) override { return {total_, {}}; }

 private:
  Area patch_;
  bool strict_;
  double total_ = 0;
};

// Robots on the patch at the end, and their fraction of the swarm.
class PatchOccupancyAtEnd final : public Objective {
 public:
  explicit PatchOccupancyAtEnd(Area patch) : patch_(std::move(patch)) {}
  ObjectiveScore finish(const std::vector<Vec2>& positions) override;

 private:
  Area patch_;
};

// Shift: the robots on `first` summed over the ticks of the run's first half (1 .. H, H = T / 2
// rounded down), then those on `second` over the rest (H + 1 .. T).
class ShiftingOccupancy final : public Objective {
 public:
  ShiftingOccupancy(Area first, Area second, int ticks) : first_(std::move(first)), second_(std::move(second)), half_(ticks / 2) {}
  void reset() override {
    total_ = 0;
    ticks_ = 0;
  }
  void observe_tick(const std::vector<Vec2>& positions) override;
  ObjectiveScore finish(const std::vector<Vec2>&) override { return {total_, {}}; }

 private:
  Area first_, second_;
  int half_;
  int ticks_ = 0;
  double total_ = 0;
};

int robots_inside(const Area& area, const std::vector<Vec2>& positions, bool strictly);

}  // namespace sms::missions
