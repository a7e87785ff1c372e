// Final-state features (thesis eq. 6.1-6.6) and the assignment behind the Hungarian ones.
#include <doctest/doctest.h>

#include <algorithm>
#include <numeric>

#include "core/arena/arena_shape.hpp"
#include "core/arena/presets.hpp"
#include "core/design/assignment.hpp"
#include "core/design/features.hpp"
#include "core/random/rng.hpp"

using namespace sms;
using namespace sms::design;
using doctest::Approx;

TEST_CASE("the decay: 1 at 0 and 0.1 at half the inner-circle diameter") {
  CHECK(feature_decay(0, 2.462) == 1);
  CHECK(feature_decay(1.231, 2.462) == Approx(0.1));
}

TEST_CASE("the Hungarian method finds the cheapest assignment (brute force on small cases)") {
  Rng rng(2);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 1 + trial % 7;
    std::vector<std::vector<double>> cost(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(n)));
    for (auto& row : cost)
      for (double& c : row) c = trial % 4 == 0 ? std::floor(rng.uniform(0, 3)) : rng.uniform(0, 10);  // ties too
    const auto assigned = min_cost_assignment(cost);
    double total = 0;
    for (int i = 0; i < n; ++i) total += cost[static_cast<std::size_t>(i)][static_cast<std::size_t>(assigned[static_cast<std::size_t>(i)])];
    std::vector<int> perm(static_cast<std::size_t>(n));
    std::iota(perm.begin(), perm.end(), 0);
    double best = 1e300;
    do {
      double t = 0;
      for (int i = 0; i < n; ++i) t += cost[static_cast<std::size_t>(i)][static_cast<std::size_t>(perm[static_cast<std::size_t>(i)])];
      best = std::min(best, t);
    } while (std::next_permutation(perm.begin(), perm.end()));
    CHECK(total == Approx(best));
    std::vector<int> sorted = assigned;
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i < n; ++i) CHECK(sorted[static_cast<std::size_t>(i)] == i);
  }
  CHECK_THROWS(min_cost_assignment({{1, 2}}));
}

TEST_CASE("final features of an AAC demonstration: 1 on the black disc, f(distance) to the white one, neighbours") {
  const Arena aac = *make_preset("aac");
  const FeatureMap map(aac, FeatureKind::PatchesObstaclesNeighbours);
  const auto& demo = aac.demonstrations[0].robots;
  std::vector<Vec2> positions;
  for (const auto& r : demo) positions.push_back(r.position);
  const Eigen::VectorXd f = map.features(positions);
  REQUIRE(f.size() == 20 * 3);
  for (int i = 0; i < 20; ++i) CHECK(f(i) == 1);  // every robot on the black disc
  for (int i = 20; i < 40; ++i) {
    CHECK(f(i) < 0.3);
    CHECK(f(i) > 0.1);
    if (i > 20) CHECK(f(i) <= f(i - 1));  // sorted by distance
  }
  for (int i = 40; i < 60; ++i) CHECK(f(i) > 0.85);  // packed: neighbours about 7.5 cm away
  CHECK(FeatureMap(aac, FeatureKind::Patches).features(positions).size() == 40);
}

TEST_CASE("the feature kinds' names read back, and the retired final-inside is none of them") {
  for (const std::string& name : feature_kind_names()) CHECK(feature_kind_name(*feature_kind_named(name)) == name);
  CHECK(feature_kind_names().size() == 3);
  CHECK_FALSE(feature_kind_named("final-inside"));
  CHECK_FALSE(feature_kind_named("inside"));
}

TEST_CASE("a wall between a robot and a patch gives 0") {
  const Arena sac = *make_preset("sac");
  const FeatureMap map(sac, FeatureKind::PatchesObstaclesNeighbours);
  // Patch 0 is the black half, patch 1 the white shelter; robots below the shelter's back wall
  // (0.15 m from the shelter) and above its open side (0.25 m); each patch lists them nearest first.
  const double d = inner_circle_diameter(sac.shape);
  const Eigen::VectorXd f = map.features({{0, -0.3}, {0, 0.4}});
  REQUIRE(f.size() == 6);
  CHECK(f(0) == 1);                                   // on the black half
  CHECK(f(2) == 0);                                   // behind the back wall
  CHECK(f(3) == Approx(feature_decay(0.25, d)));      // open side
  CHECK(f(4) == Approx(feature_decay(0.7, d)));       // the two robots are 0.7 m apart
  const Eigen::VectorXd plain = FeatureMap(sac, FeatureKind::Patches).features({{0, -0.3}, {0, 0.4}});
  CHECK(plain(2) == Approx(feature_decay(0.15, d)));  // without obstacles the wall does not count
}

TEST_CASE("Hungarian features: 1 for a swarm exactly on the demonstration, whatever the order") {
  const Arena aac = *make_preset("aac");
  std::vector<Vec2> demo;
  for (const auto& r : aac.demonstrations[1].robots) demo.push_back(r.position);
  const FeatureMap map(aac, FeatureKind::Hungarian, demo);
  std::vector<Vec2> shuffled(demo.rbegin(), demo.rend());
  const Eigen::VectorXd f = map.features(shuffled);
  REQUIRE(f.size() == 20);
  for (int i = 0; i < 20; ++i) CHECK(f(i) == Approx(1));
  CHECK_THROWS_AS(map.features({{0, 0}}), std::invalid_argument);
}

TEST_CASE("expected features are the mean over runs") {
  const Eigen::VectorXd m = mean_features({Eigen::Vector2d(1, 2), Eigen::Vector2d(3, 4)});
  CHECK(m(0) == 2);
  CHECK(m(1) == 3);
  CHECK_THROWS(mean_features({}));
}

TEST_CASE("features over the run are the mean of its moments' features, the end's alone otherwise") {
  const Arena aac = *make_preset("aac");
  const FeatureMap map(aac, FeatureKind::PatchesObstaclesNeighbours);
  const std::vector<Vec2> end{Vec2(0, 0.6), Vec2(0.1, 0.6)};
  const std::vector<Vec2> earlier{Vec2(0, -0.6), Vec2(0.1, -0.6), Vec2(0.3, 0.2), Vec2(-0.3, 0.2)};
  CHECK(run_features(map, FeatureTiming::End, end, earlier) == map.features(end));
  const Eigen::VectorXd over = run_features(map, FeatureTiming::Run, end, earlier);
  const Eigen::VectorXd expected =
      (map.features(end) + map.features({earlier[0], earlier[1]}) + map.features({earlier[2], earlier[3]})) / 3;
  CHECK((over - expected).norm() < 1e-15);
  CHECK_THROWS_AS(run_features(map, FeatureTiming::Run, end, {}), std::logic_error);
  CHECK_THROWS_AS(run_features(map, FeatureTiming::Run, end, {Vec2(0, 0)}), std::logic_error);
  CHECK(position_samples(FeatureTiming::End) == 1);
  CHECK(position_samples(FeatureTiming::Run) == kRunFeatureMoments);
  for (const auto timing : {FeatureTiming::End, FeatureTiming::Run, FeatureTiming::Late})
    CHECK(feature_timing_named(feature_timing_name(timing)) == timing);
  CHECK_FALSE(feature_timing_named("final"));
}

TEST_CASE("features over the run's second half are the mean of its later moments' features, the end among them") {
  const Arena aac = *make_preset("aac");
  const FeatureMap map(aac, FeatureKind::PatchesObstaclesNeighbours);
  // One robot, the run's ten moments: x = 0.1 k at moment k (k = 1 .. 9), the end at x = 1.
  std::vector<Vec2> earlier;
  for (int k = 1; k < kRunFeatureMoments; ++k) earlier.emplace_back(0.1 * k, 0.3);
  const std::vector<Vec2> end{Vec2(1.0, 0.3)};
  Eigen::VectorXd expected = map.features(end);
  for (int k = kRunFeatureMoments - kLateFeatureMoments + 1; k < kRunFeatureMoments; ++k)
    expected += map.features({earlier[static_cast<std::size_t>(k - 1)]});
  expected /= kLateFeatureMoments;
  CHECK(kLateFeatureMoments == 5);
  CHECK((run_features(map, FeatureTiming::Late, end, earlier) - expected).norm() < 1e-15);
  // Moments of the first half leave it as it is; those of the second change it.
  std::vector<Vec2> other_start = earlier;
  other_start[0] = Vec2(-0.5, -0.5);
  CHECK(run_features(map, FeatureTiming::Late, end, other_start) == run_features(map, FeatureTiming::Late, end, earlier));
  CHECK(run_features(map, FeatureTiming::Run, end, other_start) != run_features(map, FeatureTiming::Run, end, earlier));
  std::vector<Vec2> other_late = earlier;
  other_late[7] = Vec2(-0.5, -0.5);
  CHECK(run_features(map, FeatureTiming::Late, end, other_late) != run_features(map, FeatureTiming::Late, end, earlier));
  CHECK(position_samples(FeatureTiming::Late) == kRunFeatureMoments);
  CHECK_THROWS_AS(run_features(map, FeatureTiming::Late, end, {}), std::logic_error);
}

TEST_CASE("features with one robot moved, from a prepared swarm, are the features of the moved swarm to the last bit") {
  for (const char* preset : {"aac", "sca", "cfa"}) {
    CAPTURE(preset);
    const Arena arena = *make_preset(preset);
    std::vector<Vec2> swarm;
    Rng rng(5);
    for (int i = 0; i < 12; ++i) swarm.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1));
    swarm.push_back(swarm[3]);  // a tie in every distance
    for (const auto kind :
         {FeatureKind::PatchesObstaclesNeighbours, FeatureKind::Patches, FeatureKind::Hungarian}) {
      const FeatureMap map(arena, kind, swarm);
      const FeatureMap::Prepared prepared = map.prepare(swarm);
      for (std::size_t k : {std::size_t{0}, std::size_t{3}, swarm.size() - 1})
        for (const Vec2& p : {Vec2(0, 0), Vec2(0.3, -0.5), swarm[5], Vec2(-0.9, 0.2)}) {
          std::vector<Vec2> moved = swarm;
          moved[k] = p;
          CHECK(map.features_moved(prepared, k, p) == map.features(moved));
        }
    }
  }
}
