#include "core/missions/network_objective.hpp"

#include <algorithm>
#include <numeric>

namespace sms::missions {

std::vector<std::size_t> largest_network(const std::vector<Vec2>& positions, double link) {
  const std::size_t n = positions.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if ((positions[i] - positions[j]).squaredNorm() < link * link) parent[root(j)] = root(i);
  std::vector<std::size_t> size(n, 0);
  for (std::size_t i = 0; i < n; ++i) ++size[root(i)];
  std::size_t best = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (size[root(i)] > size[root(best)]) best = i;
  std::vector<std::size_t> group;
  for (std::size_t i = 0; i < n; ++i)
    if (n > 0 && root(i) == root(best)) group.push_back(i);
  return group;
}

// The union of the discs is measured on a 1 cm grid clipped to the floor.
ObjectiveScore LargestCoveringNetwork::finish(const std::vector<Vec2>& positions) {
  const auto group = largest_network(positions, kNetworkLink);
  if (group.empty()) return {0, {{"network_size", 0}}};
  Vec2 low = positions[group[0]], high = low;
  for (std::size_t i : group) {
    low = low.cwiseMin(positions[i]);
    high = high.cwiseMax(positions[i]);
  }
  const double step = 0.01, r2 = kNetworkCoverRadius * kNetworkCoverRadius;
  low -= Vec2{kNetworkCoverRadius, kNetworkCoverRadius};
  high += Vec2{kNetworkCoverRadius, kNetworkCoverRadius};
  long covered = 0;
  for (double y = low.y() + step / 2; y < high.y(); y += step) {
    for (double x = low.x() + step / 2; x < high.x(); x += step) {
      const Vec2 p{x, y};
      const bool near = std::any_of(group.begin(), group.end(), [&](std::size_t i) { return (positions[i] - p).squaredNorm() <= r2; });
      if (near && contains(floor_, p)) ++covered;
    }
  }
  return {static_cast<double>(covered) * step * step, {{"network_size", static_cast<double>(group.size())}}};
}

}  // namespace sms::missions
