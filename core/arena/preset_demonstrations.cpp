#include "core/arena/preset_demonstrations.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/arena/epuck.hpp"
#include "core/random/rng.hpp"

namespace sms::layouts {

namespace {

// A little more than a body's width, so rounding to millimetres never makes two robots touch.
constexpr double kMinSeparation = 2 * epuck::kRadius + 0.004;

double round_mm(double v) {
  const double r = std::round(v * 1000) / 1000;
  return r == 0 ? 0 : r;
}

RobotPose pose_at(const Vec2& p) { return RobotPose{{round_mm(p.x()), round_mm(p.y())}, 0}; }

bool clear_of(const std::vector<RobotPose>& robots, const Vec2& p, double separation) {
  return std::all_of(robots.begin(), robots.end(), [&](const RobotPose& r) { return (r.position - p).norm() >= separation; });
}

}  // namespace

std::vector<Vec2> hex_sites(const Vec2& center, double radius, double spacing) {
  std::vector<Vec2> sites;
  const double row = spacing * std::sqrt(3.0) / 2;
  const int rows = static_cast<int>(radius / row) + 1;
  const int cols = static_cast<int>(radius / spacing) + 1;
  for (int j = -rows; j <= rows; ++j) {
    for (int i = -cols - 1; i <= cols + 1; ++i) {
      const Vec2 p = center + Vec2{(i + (j % 2 != 0 ? 0.5 : 0.0)) * spacing, j * row};
      if ((p - center).norm() <= radius) sites.push_back(p);
    }
  }
  std::stable_sort(sites.begin(), sites.end(),
                   [&](const Vec2& a, const Vec2& b) { return (a - center).squaredNorm() < (b - center).squaredNorm(); });
  return sites;
}

std::vector<RobotPose> on_sites(std::vector<Vec2> sites, int n, const Accept& accept, bool random_pick, std::uint64_t seed) {
  std::erase_if(sites, [&](const Vec2& p) { return !accept(p); });
  if (random_pick) {
    Rng rng(seed);
    for (std::size_t i = sites.size(); i > 1; --i) std::swap(sites[i - 1], sites[rng.below(i)]);
  }
  std::vector<RobotPose> robots;
  for (const Vec2& p : sites) {
    if (static_cast<int>(robots.size()) == n) break;
    if (clear_of(robots, p, kMinSeparation)) robots.push_back(pose_at(p));
  }
  return robots;
}

std::vector<RobotPose> random_packing(const Vec2& low, const Vec2& high, int n, const Accept& accept, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<RobotPose> robots;
  for (int tries = 0; static_cast<int>(robots.size()) < n && tries < 100000; ++tries) {
    const Vec2 p{rng.uniform(low.x(), high.x()), rng.uniform(low.y(), high.y())};
    if (accept(p) && clear_of(robots, p, kMinSeparation)) robots.push_back(pose_at(p));
  }
  return robots;
}

std::vector<RobotPose> spread(const Vec2& low, const Vec2& high, int n, const Accept& accept, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<RobotPose> robots;
  for (int k = 0; k < n; ++k) {
    Vec2 best{0, 0};
    double best_gap = -1;
    for (int c = 0, accepted = 0; accepted < 40 && c < 10000; ++c) {
      const Vec2 p{rng.uniform(low.x(), high.x()), rng.uniform(low.y(), high.y())};
      if (!accept(p)) continue;
      ++accepted;
      double gap = std::numeric_limits<double>::infinity();
      for (const auto& r : robots) gap = std::min(gap, (r.position - p).norm());
      if (gap > best_gap) {
        best_gap = gap;
        best = p;
      }
    }
    if (best_gap < kMinSeparation) break;
    robots.push_back(pose_at(best));
  }
  return robots;
}

std::vector<RobotPose> rings(const Vec2& center, const std::vector<double>& radii, const std::vector<int>& counts) {
  std::vector<RobotPose> robots;
  for (std::size_t ring = 0; ring < radii.size(); ++ring) {
    for (int k = 0; k < counts[ring]; ++k) {
      const double a = 2 * kPi * k / counts[ring] + 0.3 * static_cast<double>(ring);
      robots.push_back(pose_at(center + radii[ring] * unit_vector(a)));
    }
  }
  return robots;
}

}  // namespace sms::layouts
