#pragma once
// Runs each batch on a fixed set of threads, each with its own TargetWorker (its own compiled
// arena and objective). Which thread runs which experiment varies; the results do not.
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "core/exec/evaluator.hpp"
#include "core/exec/simulation_target.hpp"

namespace sms::exec {

class ThreadPoolEvaluator final : public Evaluator {
 public:
  // threads <= 0: one per hardware thread.
  ThreadPoolEvaluator(const SimulationTarget& target, int threads);
  ~ThreadPoolEvaluator() override;
  ThreadPoolEvaluator(const ThreadPoolEvaluator&) = delete;
  ThreadPoolEvaluator& operator=(const ThreadPoolEvaluator&) = delete;

  std::vector<Outcome> evaluate(const std::vector<Experiment>& batch) override;
  int parallelism() const override { return static_cast<int>(threads_.size()); }
  // Seconds the threads have spent inside simulation runs, summed over threads.
  double busy_seconds() const { return static_cast<double>(busy_nanoseconds_.load()) * 1e-9; }

 private:
  void work(int index);

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::vector<Experiment>* batch_ = nullptr;
  std::vector<Outcome>* results_ = nullptr;
  std::size_t next_ = 0, finished_ = 0;
  std::exception_ptr failure_;
  std::uint64_t generation_ = 0;
  bool shutting_down_ = false;
  SimulationTarget target_;
  std::atomic<std::uint64_t> busy_nanoseconds_{0};
};

}  // namespace sms::exec
