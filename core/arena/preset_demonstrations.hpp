#pragma once
// Robot layouts for the presets' demonstrations: deterministic for a given seed, every robot
// fully on the floor and no two overlapping.
#include <cstdint>
#include <functional>
#include <vector>

#include "core/arena/elements.hpp"

namespace sms::layouts {

using Accept = std::function<bool(const Vec2&)>;

// Hexagonal lattice points (spacing s) around `center` within `radius`, nearest first.
std::vector<Vec2> hex_sites(const Vec2& center, double radius, double spacing);

// n robots on lattice sites, chosen by `pick`: 0 nearest the centre, 1 at random.
std::vector<RobotPose> on_sites(std::vector<Vec2> sites, int n, const Accept& accept, bool random_pick, std::uint64_t seed);

// n robots uniformly at random where `accept` holds (random sequential placement).
std::vector<RobotPose> random_packing(const Vec2& low, const Vec2& high, int n, const Accept& accept, std::uint64_t seed);

// n robots spread as far apart as possible (Mitchell's best-candidate sampling).
std::vector<RobotPose> spread(const Vec2& low, const Vec2& high, int n, const Accept& accept, std::uint64_t seed);

// n robots on concentric rings around `center`.
std::vector<RobotPose> rings(const Vec2& center, const std::vector<double>& radii, const std::vector<int>& counts);

}  // namespace sms::layouts
