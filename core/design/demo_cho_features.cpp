// The features Demonstration-Cho compares (demo_cho_features.hpp).
#include "core/design/demo_cho_features.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/arena/moments.hpp"
#include "core/sim/run.hpp"

namespace sms::design {

std::vector<Vec2> positions_of(const Demonstration& d) {
  std::vector<Vec2> p;
  for (const RobotPose& r : d.robots) p.push_back(r.position);
  return p;
}

bool demonstrates_positions(const Arena& arena) {
  return std::any_of(arena.demonstrations.begin(), arena.demonstrations.end(), [](const Demonstration& d) { return !d.robots.empty(); });
}

std::vector<PositionBlock> position_blocks(const Arena& arena) {
  std::vector<PositionBlock> blocks;
  PositionBlock untimed;
  for (std::size_t i = 0; i < arena.demonstrations.size(); ++i)
    if (!arena.demonstrations[i].robots.empty() && !arena.demonstrations[i].moment) untimed.demonstrations.push_back(i);
  if (!untimed.demonstrations.empty()) blocks.push_back(untimed);
  for (const Moment& m : demonstrated_moments(arena)) {
    PositionBlock b{m, {}};
    for (std::size_t i = 0; i < arena.demonstrations.size(); ++i)
      if (!arena.demonstrations[i].robots.empty() && arena.demonstrations[i].moment == m) b.demonstrations.push_back(i);
    blocks.push_back(std::move(b));
  }
  return blocks;
}

std::string block_label(const PositionBlock& block) { return block.moment ? describe_moment(*block.moment) : std::string(); }

namespace {

// The mean of the values given, per part; parts no demonstration gives stay empty.
Eigen::VectorXd mean_of_given(const std::vector<std::optional<Eigen::VectorXd>>& parts) {
  std::vector<Eigen::VectorXd> given;
  for (const auto& p : parts)
    if (p) given.push_back(*p);
  return given.empty() ? Eigen::VectorXd() : mean_features(given);
}

// Per part, per demonstration: its value, or the part's mean where it gives none.
std::vector<Eigen::VectorXd> side_by_side(const std::vector<std::vector<std::optional<Eigen::VectorXd>>>& parts, std::size_t demonstrations) {
  std::vector<Eigen::VectorXd> means;
  for (const auto& p : parts) means.push_back(mean_of_given(p));
  std::vector<Eigen::VectorXd> out;
  for (std::size_t i = 0; i < demonstrations; ++i) {
    std::vector<double> values;
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const Eigen::VectorXd& v = parts[k][i] ? *parts[k][i] : means[k];
      values.insert(values.end(), v.data(), v.data() + v.size());
    }
    out.push_back(Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size())));
  }
  return out;
}

}  // namespace

FeatureMap block_feature_map(const Arena& arena, FeatureKind kind, const PositionBlock& block) {
  return FeatureMap(arena, kind, block.demonstrations.empty() ? std::vector<Vec2>{} : positions_of(arena.demonstrations[block.demonstrations.front()]));
}

FeatureMap feature_map(const Arena& arena, FeatureKind kind) {
  const std::vector<PositionBlock> blocks = position_blocks(arena);
  return blocks.empty() ? FeatureMap(arena, kind, {}) : block_feature_map(arena, kind, blocks.front());
}

std::vector<Eigen::VectorXd> demonstration_features(const Arena& arena, FeatureKind kind) {
  const std::size_t count = arena.demonstrations.size();
  std::vector<std::vector<std::optional<Eigen::VectorXd>>> parts;
  for (const PositionBlock& b : position_blocks(arena)) {
    const FeatureMap map = block_feature_map(arena, kind, b);
    auto& part = parts.emplace_back(count);
    for (const std::size_t i : b.demonstrations) part[i] = map.features(positions_of(arena.demonstrations[i]));
  }
  const FlowFeatures flows(arena);
  const std::size_t first_route = parts.size();
  parts.resize(first_route + static_cast<std::size_t>(flows.size()), std::vector<std::optional<Eigen::VectorXd>>(count));
  for (std::size_t i = 0; i < count; ++i) {
    const auto asked = flows.of_demonstration(arena.demonstrations[i]);
    for (std::size_t k = 0; k < asked.size(); ++k)
      if (asked[k]) parts[first_route + k][i] = Eigen::VectorXd::Constant(1, *asked[k]);
  }
  return side_by_side(parts, count);
}

RunFeatures::RunFeatures(const Arena& arena, FeatureKind kind, FeatureTiming timing) : flows_(arena), timing_(timing) {
  const sim::RunSettings run = sim::settings_for(arena);
  const std::vector<int> all = demonstrated_moment_ticks(arena, run.ticks_per_second, run.ticks);
  moment_ticks_ = all.size();
  for (const PositionBlock& b : position_blocks(arena)) {
    maps_.push_back(block_feature_map(arena, kind, b));
    auto& indices = ticks_.emplace_back();
    if (!b.moment) continue;
    for (const int t : moment_ticks(*b.moment, run.ticks_per_second, run.ticks))
      indices.push_back(static_cast<std::size_t>(std::lower_bound(all.begin(), all.end(), t) - all.begin()));
  }
}

Eigen::VectorXd RunFeatures::at_ticks(const FeatureMap& map, const std::vector<std::size_t>& ticks, const exec::Outcome& o) const {
  const std::size_t n = o.final_positions.size();
  if (n == 0 || o.moment_positions.size() != n * moment_ticks_)
    throw std::logic_error("features at demonstrated moments need the run's positions at their " + std::to_string(moment_ticks_) +
                           " ticks, and the run kept " + std::to_string(o.moment_positions.size()) + " positions for " + std::to_string(n) + " robots");
  std::vector<Vec2> at(n);
  Eigen::VectorXd sum;
  for (const std::size_t k : ticks) {
    std::copy_n(o.moment_positions.begin() + static_cast<std::ptrdiff_t>(k * n), n, at.begin());
    const Eigen::VectorXd f = map.features(at);
    sum = sum.size() ? Eigen::VectorXd(sum + f) : f;
  }
  return sum / static_cast<double>(ticks.size());
}

Eigen::VectorXd RunFeatures::operator()(const exec::Outcome& o) const {
  std::vector<Eigen::VectorXd> parts;
  for (std::size_t b = 0; b < maps_.size(); ++b)
    parts.push_back(ticks_[b].empty() ? run_features(maps_[b], timing_, o.final_positions, o.earlier_positions) : at_ticks(maps_[b], ticks_[b], o));
  parts.push_back(flows_.of_run(o.trips));  // none without flows, as the run counted none
  if (parts.size() == 1) return parts.front();
  Eigen::Index size = 0;
  for (const auto& p : parts) size += p.size();
  Eigen::VectorXd out(size);
  Eigen::Index at = 0;
  for (const auto& p : parts) {
    out.segment(at, p.size()) = p;
    at += p.size();
  }
  return out;
}

MaxMargin margin_after(const Arena& arena, FeatureKind kind, const std::vector<DemoChoEvent>& events, std::size_t iteration) {
  if (arena.demonstrations.empty()) throw std::invalid_argument("the arena has no demonstration");
  if (iteration >= events.size())
    throw std::invalid_argument(events.empty() ? std::string("the design has no iteration yet")
                                               : "there is no iteration " + std::to_string(iteration) + ": the design's last is " +
                                                     std::to_string(events.size() - 1));
  const Eigen::VectorXd expert = mean_features(demonstration_features(arena, kind));
  std::vector<Eigen::VectorXd> generated;
  for (std::size_t k = 0; k <= iteration; ++k) {
    const auto& f = events[k].features;
    if (f.size() != static_cast<std::size_t>(expert.size()))
      throw std::invalid_argument("iteration " + std::to_string(k) + " records " + std::to_string(f.size()) + " features where this arena's demonstrations have " +
                                  std::to_string(expert.size()) + " (another arena, feature kind, or a file of an older studio)");
    generated.push_back(Eigen::Map<const Eigen::VectorXd>(f.data(), expert.size()));
  }
  return max_margin(expert, generated);
}

}  // namespace sms::design
