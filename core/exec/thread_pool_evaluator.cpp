#include "core/exec/thread_pool_evaluator.hpp"

#include <algorithm>
#include <chrono>

namespace sms::exec {

ThreadPoolEvaluator::ThreadPoolEvaluator(const SimulationTarget& target, int threads) : target_(target) {
  TargetWorker check(target_);  // a bad objective fails here, on the caller's thread
  const int count = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 0; i < count; ++i) threads_.emplace_back([this, i] { work(i); });
}

ThreadPoolEvaluator::~ThreadPoolEvaluator() {
  {
    std::lock_guard lock(mutex_);
    shutting_down_ = true;
  }
  wake_.notify_all();
  for (auto& t : threads_) t.join();
}

std::vector<Outcome> ThreadPoolEvaluator::evaluate(const std::vector<Experiment>& batch) {
  if (stop_requested()) throw Cancelled();
  std::vector<Outcome> results(batch.size());
  if (batch.empty()) return results;
  std::unique_lock lock(mutex_);
  batch_ = &batch;
  results_ = &results;
  next_ = finished_ = 0;
  failure_ = nullptr;
  ++generation_;
  wake_.notify_all();
  done_.wait(lock, [&] { return finished_ == batch.size(); });
  batch_ = nullptr;
  results_ = nullptr;
  if (failure_) std::rethrow_exception(failure_);
  if (stop_requested()) throw Cancelled();
  return results;
}

// Each worker takes the next experiment of the current batch until none is left. After a
// failure or a stop request the remaining experiments are counted as finished, not run.
void ThreadPoolEvaluator::work(int) {
  TargetWorker worker(target_);
  std::uint64_t seen = 0;
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return shutting_down_ || (batch_ && generation_ != seen && next_ < batch_->size()); });
    if (shutting_down_) return;
    while (batch_ && next_ < batch_->size()) {
      const std::size_t index = next_++;
      if (failure_ || stop_requested()) {
        if (++finished_ == batch_->size()) done_.notify_all();
        continue;
      }
      const Experiment& experiment = (*batch_)[index];
      lock.unlock();
      Outcome outcome;
      std::exception_ptr error;
      const auto start = std::chrono::steady_clock::now();
      try {
        outcome = worker.run(experiment);
      } catch (...) {
        error = std::current_exception();
      }
      busy_nanoseconds_ += static_cast<std::uint64_t>(
          std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start).count());
      lock.lock();
      if (error && !failure_) failure_ = error;
      (*results_)[index] = std::move(outcome);
      if (++finished_ == batch_->size()) done_.notify_all();
    }
    seen = generation_;
  }
}

}  // namespace sms::exec
