// Where a Demonstration-Cho design's t stops falling: the search, or the reward? For every
// iteration of a design, the reward w it fitted, and the designs other runs on the same arena
// made (their recorded expected features): how many of them score above the design's support
// under w (each would have lowered t, section 4 of design-core.md), and the lowest t one of them
// would give. When other runs' designs would lower t, irace did not find what the grammar holds.
// Usage: hull_probe ARENA.json TARGET.json [OTHER.json ...]
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/design/features.hpp"
#include "core/design/min_norm_point.hpp"
#include "core/formats/arena_json.hpp"
#include "core/formats/design_json.hpp"

using namespace sms;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

DemoChoFile read_result(const std::string& path) {
  std::string error;
  auto file = read_demo_cho_json(read_text(path), error);
  if (!file) throw std::runtime_error(path + ": " + error);
  return std::move(*file);
}

std::vector<Vec2> positions_of(const Demonstration& d) {
  std::vector<Vec2> p;
  for (const RobotPose& r : d.robots) p.push_back(r.position);
  return p;
}

Eigen::VectorXd features_of(const design::DemoChoEvent& e) { return Eigen::Map<const Eigen::VectorXd>(e.features.data(), static_cast<Eigen::Index>(e.features.size())); }

struct Candidate {
  std::string name;
  Eigen::VectorXd features;
};

}  // namespace

int main(int argc, char** argv) try {
  if (argc < 3) {
    std::cerr << "usage: hull_probe ARENA.json TARGET.json [OTHER.json ...]\n";
    return 2;
  }
  const ArenaReadResult read = read_arena_json(read_text(argv[1]));
  if (!read.arena || read.arena->demonstrations.empty()) throw std::runtime_error(std::string(argv[1]) + ": not an arena with demonstrations");
  const Arena& arena = *read.arena;
  const DemoChoFile target = read_result(argv[2]);
  const design::FeatureMap map(arena, target.settings.features, positions_of(arena.demonstrations[0]));
  std::vector<Eigen::VectorXd> demonstrations;
  for (const Demonstration& d : arena.demonstrations) demonstrations.push_back(map.features(positions_of(d)));
  const Eigen::VectorXd expert = design::mean_features(demonstrations);

  std::vector<Candidate> others;
  for (int k = 3; k < argc; ++k)
    for (const design::DemoChoEvent& e : read_result(argv[k]).result.events)
      if (e.iteration > 0 && e.features.size() == static_cast<std::size_t>(expert.size()))
        others.push_back({std::string(argv[k]) + ":" + std::to_string(e.iteration), features_of(e)});

  std::printf("%s: %zu designs of %d other runs\n%9s %9s %14s %10s  %s\n", argv[2], others.size(), argc - 3, "iteration", "t",
              "better under w", "lowest t", "with");
  std::vector<Eigen::VectorXd> hull;
  for (const design::DemoChoEvent& e : target.result.events) {
    if (e.features.size() != static_cast<std::size_t>(expert.size())) throw std::runtime_error(std::string(argv[2]) + " records no features (an older file)");
    hull.push_back(features_of(e));
    const design::MaxMargin margin = design::max_margin(expert, hull);
    double support = -std::numeric_limits<double>::infinity();
    for (const Eigen::VectorXd& h : hull) support = std::max(support, margin.w.dot(h));
    int better = 0;
    double lowest = margin.t;
    std::string with = "-";
    for (const Candidate& c : others) {
      if (margin.w.dot(c.features) > support + 1e-9) ++better;
      std::vector<Eigen::VectorXd> grown = hull;
      grown.push_back(c.features);
      if (const double t = design::max_margin(expert, grown).t; t < lowest) lowest = t, with = c.name;
    }
    std::printf("%9d %9.4f %14d %10.4f  %s\n", e.iteration, margin.t, better, lowest, with.c_str());
  }
  return 0;
} catch (const std::exception& e) {
  std::cerr << "hull_probe: " << e.what() << "\n";
  return 1;
}
