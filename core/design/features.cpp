#include "core/design/features.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/arena/arena_queries.hpp"
#include "core/arena/arena_shape.hpp"
#include "core/design/assignment.hpp"
#include "core/design/name_table.hpp"

namespace sms::design {

namespace {
constexpr std::pair<FeatureKind, std::string_view> kKindNames[] = {{FeatureKind::PatchesObstaclesNeighbours, "final"},
                                                                   {FeatureKind::Patches, "patches"},
                                                                   {FeatureKind::Hungarian, "hungarian"}};
// The kinds whose patch features see obstacles, and that end with the neighbour features.
bool with_obstacles_and_neighbours(FeatureKind kind) {
  return kind == FeatureKind::PatchesObstaclesNeighbours;
}
}  // namespace

std::string_view feature_kind_name(FeatureKind kind) { return name_in(kKindNames, kind); }
std::optional<FeatureKind> feature_kind_named(std::string_view name) { return value_named(kKindNames, name); }
std::vector<std::string> feature_kind_names() { return names_in(kKindNames); }
std::string feature_kind_choices() { return choice_list(feature_kind_names()); }

namespace {
constexpr std::pair<FeatureTiming, std::string_view> kTimingNames[] = {
    {FeatureTiming::End, "end"}, {FeatureTiming::Run, "run"}, {FeatureTiming::Late, "late"}};
// The first of a run's earlier moments that Late averages: the last kLateFeatureMoments of
// all its moments, the end among them.
std::size_t late_moments_start(std::size_t earlier_moments) {
  const auto late = static_cast<std::size_t>(kLateFeatureMoments);
  return earlier_moments + 1 > late ? earlier_moments + 1 - late : 0;
}
}  // namespace

std::string_view feature_timing_name(FeatureTiming timing) { return name_in(kTimingNames, timing); }
std::optional<FeatureTiming> feature_timing_named(std::string_view name) { return value_named(kTimingNames, name); }
std::vector<std::string> feature_timing_names() { return names_in(kTimingNames); }
int position_samples(FeatureTiming timing) { return timing == FeatureTiming::End ? 1 : kRunFeatureMoments; }

Eigen::VectorXd run_features(const FeatureMap& map, FeatureTiming timing, const std::vector<Vec2>& final_positions,
                             const std::vector<Vec2>& earlier_positions) {
  Eigen::VectorXd sum = map.features(final_positions);
  if (timing == FeatureTiming::End) return sum;
  const std::size_t n = final_positions.size();
  if (n == 0 || earlier_positions.empty() || earlier_positions.size() % n != 0)
    throw std::logic_error("features over the run need the run's positions at its earlier moments, and the run kept " +
                           std::to_string(earlier_positions.size()) + " for " + std::to_string(n) +
                           " robots (sim::RunSettings::position_samples was not set)");
  const std::size_t moments = earlier_positions.size() / n;
  const std::size_t first = timing == FeatureTiming::Late ? late_moments_start(moments) : 0;
  std::vector<Vec2> at(n);
  for (std::size_t k = first; k < moments; ++k) {
    std::copy_n(earlier_positions.begin() + static_cast<std::ptrdiff_t>(k * n), n, at.begin());
    sum += map.features(at);
  }
  return sum / static_cast<double>(moments - first + 1);
}

double feature_decay(double x, double d) { return std::exp(-2 * std::log(10.0) * x / d); }

FeatureMap::FeatureMap(const Arena& arena, FeatureKind kind, std::vector<Vec2> reference)
    : arena_(arena), kind_(kind), reference_(std::move(reference)), d_(inner_circle_diameter(arena.shape)) {}

Eigen::VectorXd FeatureMap::features(const std::vector<Vec2>& positions) const {
  std::vector<double> out;
  switch (kind_) {
    case FeatureKind::PatchesObstaclesNeighbours:
      patch_features(positions, true, out);
      neighbour_features(positions, out);
      break;
    case FeatureKind::Patches: patch_features(positions, false, out); break;
    case FeatureKind::Hungarian: hungarian_features(positions, out); break;
  }
  return Eigen::Map<Eigen::VectorXd>(out.data(), static_cast<Eigen::Index>(out.size()));
}

// Per patch, robots in order of their distance to it: 1 inside, 0 when an obstacle or a wall
// stands between the robot and the patch's nearest point (with_obstacles), f(distance) otherwise.
double FeatureMap::patch_value(const FloorPatch& patch, const Vec2& p, double x, bool with_obstacles) const {
  if (contains(patch.area, p)) return 1;
  if (with_obstacles && blocked_by_obstacle_or_wall(arena_, Segment{p, closest_point(patch.area, p)})) return 0;
  return feature_decay(x, d_);
}

void FeatureMap::patch_features(const std::vector<Vec2>& positions, bool with_obstacles, std::vector<double>& out) const {
  for (const FloorPatch& patch : arena_.patches) {
    std::vector<std::pair<double, std::size_t>> by_distance;
    for (std::size_t i = 0; i < positions.size(); ++i) by_distance.emplace_back(distance(patch.area, positions[i]), i);
    std::stable_sort(by_distance.begin(), by_distance.end());
    for (const auto& [x, i] : by_distance) out.push_back(patch_value(patch, positions[i], x, with_obstacles));
  }
}

FeatureMap::Prepared FeatureMap::prepare(const std::vector<Vec2>& positions) const {
  Prepared out{positions, {}};
  if (kind_ == FeatureKind::Hungarian) return out;
  const bool with_obstacles = with_obstacles_and_neighbours(kind_);
  for (const FloorPatch& patch : arena_.patches) {
    auto& entries = out.patch_entries.emplace_back();
    for (const Vec2& p : positions) {
      const double x = distance(patch.area, p);
      entries.emplace_back(x, patch_value(patch, p, x, with_obstacles));
    }
  }
  return out;
}

Eigen::VectorXd FeatureMap::features_moved(const Prepared& prepared, std::size_t k, const Vec2& p) const {
  std::vector<Vec2> moved = prepared.positions;
  moved.at(k) = p;
  if (kind_ == FeatureKind::Hungarian) return features(moved);
  const bool with_obstacles = with_obstacles_and_neighbours(kind_);
  std::vector<double> out;
  std::vector<std::pair<std::pair<double, std::size_t>, double>> order;  // ((distance, robot), value): features()' sort key
  for (std::size_t a = 0; a < arena_.patches.size(); ++a) {
    const FloorPatch& patch = arena_.patches[a];
    order.clear();
    for (std::size_t i = 0; i < moved.size(); ++i) {
      if (i == k) {
        const double x = distance(patch.area, p);
        order.push_back({{x, i}, patch_value(patch, p, x, with_obstacles)});
      } else {
        order.push_back({{prepared.patch_entries[a][i].first, i}, prepared.patch_entries[a][i].second});
      }
    }
    std::sort(order.begin(), order.end(), [](const auto& l, const auto& r) { return l.first < r.first; });
    for (const auto& entry : order) out.push_back(entry.second);
  }
  if (with_obstacles) neighbour_features(moved, out);
  return Eigen::Map<Eigen::VectorXd>(out.data(), static_cast<Eigen::Index>(out.size()));
}

void FeatureMap::neighbour_features(const std::vector<Vec2>& positions, std::vector<double>& out) const {
  std::vector<double> nearest;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < positions.size(); ++j)
      if (j != i) best = std::min(best, (positions[i] - positions[j]).norm());
    nearest.push_back(positions.size() > 1 ? best : d_);
  }
  std::sort(nearest.begin(), nearest.end());
  for (double x : nearest) out.push_back(feature_decay(x, d_));
}

void FeatureMap::hungarian_features(const std::vector<Vec2>& positions, std::vector<double>& out) const {
  if (positions.size() != reference_.size())
    throw std::invalid_argument("Hungarian features need as many robots (" + std::to_string(positions.size()) +
                                ") as the demonstration (" + std::to_string(reference_.size()) + ")");
  std::vector<std::vector<double>> cost(positions.size(), std::vector<double>(reference_.size()));
  for (std::size_t i = 0; i < positions.size(); ++i)
    for (std::size_t j = 0; j < reference_.size(); ++j) cost[i][j] = (positions[i] - reference_[j]).norm();
  const auto assigned = min_cost_assignment(cost);
  std::vector<double> distances;
  for (std::size_t i = 0; i < positions.size(); ++i) distances.push_back(cost[i][static_cast<std::size_t>(assigned[i])]);
  std::sort(distances.begin(), distances.end());
  for (double x : distances) out.push_back(feature_decay(x, d_));
}

Eigen::VectorXd mean_features(const std::vector<Eigen::VectorXd>& vectors) {
  if (vectors.empty()) throw std::invalid_argument("no feature vectors to average");
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(vectors.front().size());
  for (const auto& v : vectors) {
    if (v.size() != sum.size()) throw std::invalid_argument("feature vectors of different sizes");
    sum += v;
  }
  return sum / static_cast<double>(vectors.size());
}

}  // namespace sms::design
