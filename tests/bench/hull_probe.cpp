// Where a Demonstration-Cho design's t stops falling: the search, or the reward? For every
// iteration of a design, the reward w it fitted, and the designs other runs on the same arena
// made (their recorded expected features): how many of them score above the design's support
// under w (each would have lowered t, section 4 of design-core.md), and the lowest t one of them
// would give. When other runs' designs would lower t, irace did not find what the grammar holds.
// With --controllers FILE (one --fsm-config a line, e.g. Objective-Cho's designs), each of them is
// also simulated on 10 runs with the target's feature timing, and the probe prints how far its
// expected features are from the demonstrations' and what t the hull of every design and
// controller together gives: how low t can go with the controllers known to do the mission well.
// Each iteration's line also gives its own design's distance to the demonstrations'
// features, ||mu_i - mu_E||, beside the hull's t.
// Usage: hull_probe [--controllers FILE] ARENA.json TARGET.json [OTHER.json ...]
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
#include "core/exec/thread_pool_evaluator.hpp"
#include "core/sim/run.hpp"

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

std::vector<std::string> lines_of(const std::string& path) {
  std::istringstream in(read_text(path));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  return lines;
}

// Each controller's expected features over 10 runs (seeds 1..10) with the target's timing, and
// its mean score on the arena's objective over those runs.
std::vector<std::pair<Candidate, double>> simulated(const Arena& arena, const design::FeatureMap& map, design::FeatureTiming timing,
                                                    const std::vector<std::string>& controllers) {
  constexpr int kRuns = 10;
  exec::SimulationTarget target{arena, arena.mission.objective, sim::settings_for(arena)};
  target.settings.position_samples = design::position_samples(timing);
  exec::ThreadPoolEvaluator pool(target, 0);
  std::vector<exec::Experiment> batch;
  for (const std::string& c : controllers)
    for (int r = 1; r <= kRuns; ++r) batch.push_back({exec::ControllerKind::Pfsm, c, static_cast<std::uint64_t>(r)});
  const std::vector<exec::Outcome> outcomes = pool.evaluate(batch);
  std::vector<std::pair<Candidate, double>> out;
  for (std::size_t k = 0; k < controllers.size(); ++k) {
    std::vector<Eigen::VectorXd> runs;
    double score = 0;
    for (int r = 0; r < kRuns; ++r) {
      const exec::Outcome& o = outcomes[k * kRuns + static_cast<std::size_t>(r)];
      runs.push_back(design::run_features(map, timing, o.final_positions, o.earlier_positions));
      score += o.score / kRuns;
    }
    out.push_back({{"controller " + std::to_string(k + 1), design::mean_features(runs)}, score});
  }
  return out;
}

// The controllers' distances to the demonstrations' features, in all and per block of n robot
// values (each patch's, then the neighbours': features.hpp), and the t of everything pooled.
void report_controllers(const Eigen::VectorXd& expert, std::size_t robots, const std::vector<std::pair<Candidate, double>>& controllers,
                        std::vector<Eigen::VectorXd> pooled) {
  const Eigen::Index n = static_cast<Eigen::Index>(robots);
  std::printf("%14s %12s %12s  per block\n", "controller", "score", "||mu - mu_E||");
  for (const auto& [c, score] : controllers) {
    const Eigen::VectorXd gap = c.features - expert;
    std::printf("%14s %12.1f %12.4f ", c.name.c_str(), score, gap.norm());
    for (Eigen::Index b = 0; n > 0 && (b + 1) * n <= gap.size(); ++b) std::printf(" %7.4f", gap.segment(b * n, n).norm());
    std::printf("\n");
    pooled.push_back(c.features);
  }
  std::printf("t of the hull of every design and controller: %.4f (%zu points)\n", design::max_margin(expert, pooled).t, pooled.size());
}

}  // namespace

int main(int argc, char** argv) try {
  std::string controllers_file;
  if (argc > 2 && std::string(argv[1]) == "--controllers") {
    controllers_file = argv[2];
    argv += 2;
    argc -= 2;
  }
  if (argc < 3) {
    std::cerr << "usage: hull_probe [--controllers FILE] ARENA.json TARGET.json [OTHER.json ...]\n";
    return 2;
  }
  const std::vector<std::string> controllers = controllers_file.empty() ? std::vector<std::string>{} : lines_of(controllers_file);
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

  std::printf("%s: %zu designs of %d other runs\n%9s %9s %14s %14s %10s  %s\n", argv[2], others.size(), argc - 3, "iteration", "t",
              "||mu_i - mu_E||", "better under w", "lowest t", "with");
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
    std::printf("%9d %9.4f %14.4f %14d %10.4f  %s\n", e.iteration, margin.t, (hull.back() - expert).norm(), better, lowest, with.c_str());
  }
  if (!controllers.empty()) {
    for (const Candidate& c : others) hull.push_back(c.features);
    report_controllers(expert, arena.demonstrations[0].robots.size(), simulated(arena, map, target.settings.features_over, controllers), hull);
  }
  return 0;
} catch (const std::exception& e) {
  std::cerr << "hull_probe: " << e.what() << "\n";
  return 1;
}
