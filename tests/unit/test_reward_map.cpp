// The reward map: H at chosen cells against R computed directly, a symmetric
// map for a symmetric arena and demonstration, a zero reward drawn as zero.
#include <doctest/doctest.h>

#include <cmath>

#include "core/arena/arena_queries.hpp"
#include "core/arena/arena_shape.hpp"
#include "core/arena/presets.hpp"
#include "core/design/demonstration_cho.hpp"
#include "core/design/reward_map.hpp"
#include "core/random/rng.hpp"

using namespace sms;
using namespace sms::design;

namespace {

// A dodecagon with a black disc on the y axis and a demonstration mirrored about it.
Arena mirrored_arena() {
  Arena arena;
  arena.shape = standard_dodecagon();
  arena.mission.robots = 4;
  add_patch(arena, FloorPatch{0, Disk{{0, 0.5}, 0.6}, FloorColor::Black});
  add_demonstration(arena, Demonstration{0, "pairs", {{{-0.1, 0.5}, 0}, {{0.1, 0.5}, 0}, {{-0.4, -0.3}, 0}, {{0.4, -0.3}, 0}}, {}, std::nullopt});
  return arena;
}

Eigen::VectorXd random_weights(Eigen::Index size, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::VectorXd w(size);
  for (Eigen::Index i = 0; i < size; ++i) w(i) = rng.uniform(-1, 1);
  return w.normalized();
}

}  // namespace

TEST_CASE("the reward map at chosen cells is the mean reward change of moving each demonstration robot there") {
  const Arena aac = *make_preset("aac");
  const FeatureMap map = feature_map(aac, FeatureKind::PatchesObstaclesNeighbours);
  const std::vector<Vec2> demo = positions_of(aac.demonstrations[0]);
  const Eigen::VectorXd w = random_weights(map.features(demo).size(), 3);
  const RewardMap h = reward_map(aac, FeatureKind::PatchesObstaclesNeighbours, w, 0.1);
  int checked = 0;
  for (const auto& [column, row] : {std::pair{h.columns / 2, h.rows / 2}, {3, h.rows / 2}, {h.columns / 2, h.rows - 5}, {0, 0}}) {
    CAPTURE(column);
    CAPTURE(row);
    const Vec2 p = h.centre(column, row);
    if (!inside_arena(aac, p)) {
      CHECK(std::isnan(h.at(column, row)));
      continue;
    }
    double sum = 0;
    std::size_t moves = 0;
    for (const Demonstration& d : aac.demonstrations) {
      const std::vector<Vec2> placed = positions_of(d);
      const double base = w.dot(map.features(placed));
      for (std::size_t k = 0; k < placed.size(); ++k, ++moves) {
        std::vector<Vec2> moved = placed;
        moved[k] = p;
        sum += w.dot(map.features(moved)) - base;
      }
    }
    CHECK(h.at(column, row) == doctest::Approx(sum / static_cast<double>(moves)).epsilon(1e-12));
    ++checked;
  }
  CHECK(checked == 3);
  CHECK(h.largest > 0);
}

TEST_CASE("a symmetric arena and demonstration give a symmetric reward map, a zero reward a zero map") {
  const Arena arena = mirrored_arena();
  const FeatureMap map = feature_map(arena, FeatureKind::PatchesObstaclesNeighbours);
  const Eigen::VectorXd w = random_weights(map.features(positions_of(arena.demonstrations[0])).size(), 8);
  const RewardMap h = reward_map(arena, FeatureKind::PatchesObstaclesNeighbours, w, 0.05);
  REQUIRE(h.columns > 10);
  int compared = 0;
  for (int row = 0; row < h.rows; ++row)
    for (int column = 0; column < h.columns; ++column) {
      const double a = h.at(column, row), b = h.at(h.columns - 1 - column, row);
      CHECK(std::isnan(a) == std::isnan(b));
      if (std::isnan(a)) continue;
      CHECK(std::abs(a - b) <= 1e-12 * std::max(1.0, h.largest));
      ++compared;
    }
  CHECK(compared > 500);
  const RewardMap zero = reward_map(arena, FeatureKind::PatchesObstaclesNeighbours, Eigen::VectorXd::Zero(w.size()), 0.05);
  CHECK(zero.largest == 0);
  for (double v : zero.values) CHECK((std::isnan(v) || v == 0));
  CHECK_THROWS_AS(reward_map(arena, FeatureKind::PatchesObstaclesNeighbours, Eigen::VectorXd::Zero(3)), std::invalid_argument);
  CHECK_THROWS_AS(reward_map(arena, FeatureKind::PatchesObstaclesNeighbours, w, 0.001), std::invalid_argument);
}

TEST_CASE("the weights sum per patch and for the neighbours, and a design's reward is worked out again from its events") {
  const Arena arena = mirrored_arena();
  Eigen::VectorXd w(8);
  w << 1, 2, 3, 4, -1, -1, 0.5, 0.5;
  const auto groups = weight_groups(arena, FeatureKind::PatchesObstaclesNeighbours, w);
  REQUIRE(groups.size() == 2);
  CHECK(groups[0].label == "patch 1 (black)");
  CHECK(groups[0].sum == 10);
  CHECK(groups[1].label == "neighbours");
  CHECK(groups[1].sum == -1);
  CHECK(weight_groups(arena, FeatureKind::Patches, w.head(4)).size() == 1);
  CHECK_THROWS_AS(weight_groups(arena, FeatureKind::PatchesObstaclesNeighbours, w.head(3)), std::invalid_argument);

  const FeatureMap map = feature_map(arena, FeatureKind::PatchesObstaclesNeighbours);
  const Eigen::VectorXd expert = map.features(positions_of(arena.demonstrations[0]));
  std::vector<DemoChoEvent> events(2);
  events[0].features = std::vector<double>(expert.size(), 0.1);
  events[1].features = std::vector<double>(expert.size(), 0.2);
  const MaxMargin m = margin_after(arena, FeatureKind::PatchesObstaclesNeighbours, events, 1);
  const MaxMargin direct = max_margin(expert, {Eigen::VectorXd::Constant(expert.size(), 0.1), Eigen::VectorXd::Constant(expert.size(), 0.2)});
  CHECK(m.t == direct.t);
  CHECK(m.w == direct.w);
  CHECK_THROWS_WITH_AS(margin_after(arena, FeatureKind::PatchesObstaclesNeighbours, events, 2), doctest::Contains("the design's last is 1"),
                       std::invalid_argument);
  events[1].features.pop_back();
  CHECK_THROWS_AS(margin_after(arena, FeatureKind::PatchesObstaclesNeighbours, events, 1), std::invalid_argument);
}
