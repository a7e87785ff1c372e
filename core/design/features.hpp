#pragma once
// Features of a final swarm state (thesis 6.2, design-core.md section 3): what Demonstration-Cho
// compares between the user's demonstrations and the swarm's runs.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/arena/arena.hpp"

namespace sms::design {

enum class FeatureKind {
  PatchesObstaclesNeighbours,  // the thesis's final features, eq. 6.4-6.6 (the default)
  Patches,                     // eq. 6.2-6.3: patch features without obstacles or neighbours
  Hungarian,                   // eq. 6.1: distances to an assigned demonstration robot
};

// The names the command line, the REST API and result files use: "final", "patches",
// "hungarian". An unknown name gives nullopt.
std::string_view feature_kind_name(FeatureKind kind);
std::optional<FeatureKind> feature_kind_named(std::string_view name);
std::vector<std::string> feature_kind_names();
std::string feature_kind_choices();  // "final, patches or hungarian"

// When a run's features are taken (docs/design.md, "Features over the run"):
enum class FeatureTiming {
  End,  // its final state, as the thesis
  Run,  // the mean over kRunFeatureMoments moments spread evenly over the run, the end the last:
        // a swarm that reaches the demonstrated configuration early and stays scores higher
  Late,  // the mean over the same moments' second half (the last kLateFeatureMoments): staying
         // counts, the travel from the start that no controller avoids does not
};
inline constexpr int kRunFeatureMoments = 10;
inline constexpr int kLateFeatureMoments = kRunFeatureMoments / 2;
// "end", "run", "late".
std::string_view feature_timing_name(FeatureTiming timing);
std::optional<FeatureTiming> feature_timing_named(std::string_view name);
std::vector<std::string> feature_timing_names();
// The moments of a run whose positions the features need (sim::RunSettings::position_samples).
int position_samples(FeatureTiming timing);

// f(x) = exp(-2 ln 10 x / d): 1 at 0, 0.1 at d/2 (d: the diameter of the arena's inner circle).
double feature_decay(double x, double d);

class FeatureMap {
 public:
  // `reference` is the demonstration the Hungarian features assign robots to (unused otherwise).
  FeatureMap(const Arena& arena, FeatureKind kind, std::vector<Vec2> reference = {});

  // The feature vector of final positions: n(k + 1) values for n robots and k patches (n(k)
  // without neighbours, n for the Hungarian kind, which needs as many robots as the reference).
  Eigen::VectorXd features(const std::vector<Vec2>& positions) const;
  FeatureKind kind() const { return kind_; }

  // What features_moved() reuses of a swarm: each robot's value for each patch, and the
  // distance it is sorted by.
  struct Prepared {
    std::vector<Vec2> positions;
    std::vector<std::vector<std::pair<double, double>>> patch_entries;  // per patch, per robot: (distance, value)
  };
  Prepared prepare(const std::vector<Vec2>& positions) const;
  // features(positions with robot k at p), exactly, computing only robot k's patch values anew
  // (the reward map moves each robot of a demonstration to every cell of the floor).
  Eigen::VectorXd features_moved(const Prepared& prepared, std::size_t k, const Vec2& p) const;

 private:
  double patch_value(const FloorPatch& patch, const Vec2& p, double distance, bool with_obstacles) const;
  void patch_features(const std::vector<Vec2>& positions, bool with_obstacles, std::vector<double>& out) const;
  void neighbour_features(const std::vector<Vec2>& positions, std::vector<double>& out) const;
  void hungarian_features(const std::vector<Vec2>& positions, std::vector<double>& out) const;

  const Arena& arena_;
  FeatureKind kind_;
  std::vector<Vec2> reference_;
  double d_;
};

// A run's feature vector under `timing`: of its final positions, or their mean with those of
// its earlier sampled moments (robots x moments positions, moment after moment; Late takes the
// last kLateFeatureMoments - 1 of them). Throws std::logic_error when `timing` needs moments
// the run did not keep.
Eigen::VectorXd run_features(const FeatureMap& map, FeatureTiming timing, const std::vector<Vec2>& final_positions,
                             const std::vector<Vec2>& earlier_positions);

// The mean of feature vectors of equal size (an expected feature vector over runs).
Eigen::VectorXd mean_features(const std::vector<Eigen::VectorXd>& vectors);

}  // namespace sms::design
