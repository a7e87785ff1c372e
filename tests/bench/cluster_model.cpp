// What one design would take on P cores spread over MPI ranks (docs/cluster.md), from what it
// does here: the batches an Objective-Cho design hands its evaluator (the race's structure
// bounds the parallelism: a batch of n runs keeps at most n cores busy), the measured time of
// one run on one core, the optimiser's own time between batches, and the bytes a run costs on
// the wire (studio/cluster/wire). The model: each batch takes ceil(n / P) run times plus two
// message latencies (its first chunks out, its last outcomes back; the rest overlap runs).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/bench/calibration_settings.hpp"
#include "core/design/objective_design.hpp"
#include "core/exec/thread_pool_evaluator.hpp"
#include "studio/cluster/wire.hpp"
#include "tests/bench/baseline_workload.hpp"

namespace {

using namespace sms;
using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// The thread pool, noting each batch's size and the time the optimiser spent between batches.
class RecordingEvaluator final : public exec::Evaluator {
 public:
  RecordingEvaluator(const exec::SimulationTarget& target, int threads) : pool_(target, threads), last_return_(Clock::now()) {}
  std::vector<exec::Outcome> evaluate(const std::vector<exec::Experiment>& batch) override {
    const auto start = Clock::now();
    optimiser_seconds_ += seconds_between(last_return_, start);
    auto outcomes = pool_.evaluate(batch);
    last_return_ = Clock::now();
    batches_.push_back(batch.size());
    if (sample_.experiments.empty() && !batch.empty()) sample_ = {0, {batch.front()}};
    if (sample_outcome_.outcomes.empty() && !outcomes.empty()) sample_outcome_ = {0, {outcomes.front()}};
    return outcomes;
  }
  int parallelism() const override { return pool_.parallelism(); }

  const std::vector<std::size_t>& batches() const { return batches_; }
  double optimiser_seconds() const { return optimiser_seconds_; }
  double busy_seconds() const { return pool_.busy_seconds(); }
  const cluster::Chunk& sample() const { return sample_; }
  const cluster::ChunkOutcomes& sample_outcome() const { return sample_outcome_; }

 private:
  exec::ThreadPoolEvaluator pool_;
  Clock::time_point last_return_;
  std::vector<std::size_t> batches_;
  double optimiser_seconds_ = 0;
  cluster::Chunk sample_;
  cluster::ChunkOutcomes sample_outcome_;
};

double modelled_seconds(const std::vector<std::size_t>& batches, int cores, double run_s, double latency_s, double optimiser_s) {
  double total = optimiser_s;
  for (std::size_t n : batches) total += std::ceil(static_cast<double>(n) / cores) * run_s + 2 * latency_s;
  return total;
}

}  // namespace

int main(int argc, char** argv) {
  int budget = 2000;
  double latency_us = 100;  // a round trip on gigabit Ethernet with Open MPI's TCP transport
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--budget" && i + 1 < argc) budget = std::atoi(argv[++i]);
    else if (a == "--latency-us" && i + 1 < argc) latency_us = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: cluster_model [--budget B] [--latency-us L]\n");
      return 2;
    }
  }
  const double base = bench::baseline_ms();
  const exec::SimulationTarget target = bench::calibration_target("aac");
  RecordingEvaluator recorder(target, 0);
  const auto start = Clock::now();
  const design::DesignResult result = design::design_chocolate(recorder, {budget, 1, missions::Direction::Maximise}, nullptr);
  const double wall = seconds_between(start, Clock::now());
  const double run_s = recorder.busy_seconds() / result.budget_used;
  const auto& batches = recorder.batches();
  const std::size_t largest = *std::max_element(batches.begin(), batches.end());
  const std::size_t runs = static_cast<std::size_t>(result.budget_used);
  const double out_bytes = static_cast<double>(cluster::encode(recorder.sample()).size());
  const double back_bytes = static_cast<double>(cluster::encode(recorder.sample_outcome()).size());

  std::printf("baseline workload: %.1f ms\n", base);
  std::printf("Objective-Cho on AAC (20 robots, 120 s), budget %d: %zu runs in %zu batches (mean %.1f, largest %zu)\n", budget, runs,
              batches.size(), static_cast<double>(runs) / static_cast<double>(batches.size()), largest);
  std::printf("here: %.1f s on %d threads; one run %.1f ms of one core (%.2f baselines); optimiser %.2f s (%.2f%% of the wall time)\n",
              wall, recorder.parallelism(), run_s * 1000, run_s * 1000 / base, recorder.optimiser_seconds(),
              100 * recorder.optimiser_seconds() / wall);
  std::printf("wire: %.0f bytes out and %.0f back per run (one-run chunk; a chunk of k runs shares its 20-byte header)\n\n", out_bytes,
              back_bytes);
  std::printf("expected wall time with a %.0f-us message latency (model: ceil(n/P) runs per batch + 2 latencies):\n", latency_us);
  std::printf("%8s %12s %10s %12s\n", "cores P", "wall (s)", "speed-up", "efficiency");
  const double one = modelled_seconds(batches, 1, run_s, 0, recorder.optimiser_seconds());
  for (int cores : {1, 2, 4, 8, 16, 32, 64, 128, 256}) {
    const double t = modelled_seconds(batches, cores, run_s, cores == 1 ? 0 : latency_us * 1e-6, recorder.optimiser_seconds());
    std::printf("%8d %12.1f %10.1f %11.0f%%\n", cores, t, one / t, 100 * one / t / cores);
  }
  return EXIT_SUCCESS;
}
