#include "studio/cluster/worker_pool.hpp"

#include <stdexcept>

namespace sms::cluster {

WorkerPool::WorkerPool(const exec::SimulationTarget& target, int threads) : target_(target) {
  exec::TargetWorker check(target_);  // a bad objective fails here, before any thread starts
  for (int i = 0; i < std::max(1, threads); ++i) threads_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  work_ready_.notify_all();
  for (auto& t : threads_) t.join();
}

void WorkerPool::submit(Chunk chunk) {
  std::lock_guard lock(mutex_);
  const std::uint64_t id = next_submission_++;
  Pending& p = pending_[id];
  p.finished.first = chunk.first;
  p.finished.outcomes.resize(chunk.experiments.size());
  p.remaining = chunk.experiments.size();
  p.experiments = std::move(chunk.experiments);
  if (p.remaining == 0) {
    done_.push_back(id);
    chunk_done_.notify_all();
    return;
  }
  for (std::size_t i = 0; i < p.experiments.size(); ++i) runs_.emplace_back(id, i);
  work_ready_.notify_all();
}

std::optional<WorkerPool::Finished> WorkerPool::take_finished(std::chrono::microseconds wait) {
  std::unique_lock lock(mutex_);
  if (!chunk_done_.wait_for(lock, wait, [&] { return !done_.empty(); })) return std::nullopt;
  const std::uint64_t id = done_.front();
  done_.pop_front();
  Finished finished = std::move(pending_[id].finished);
  pending_.erase(id);
  return finished;
}

bool WorkerPool::busy() const {
  std::lock_guard lock(mutex_);
  return !pending_.empty();
}

void WorkerPool::work() {
  exec::TargetWorker worker(target_);
  std::unique_lock lock(mutex_);
  for (;;) {
    work_ready_.wait(lock, [&] { return stopping_ || !runs_.empty(); });
    if (stopping_) return;
    const auto [id, index] = runs_.front();
    runs_.pop_front();
    Pending& p = pending_.at(id);  // std::map: the reference survives other insertions
    std::optional<exec::Outcome> outcome;
    std::optional<WorkerFailure> failure;
    if (!p.finished.failure) {
      const exec::Experiment experiment = p.experiments[index];
      lock.unlock();
      try {
        outcome = worker.run(experiment);
      } catch (const std::invalid_argument& e) {
        failure = WorkerFailure{true, e.what()};
      } catch (const std::exception& e) {
        failure = WorkerFailure{false, e.what()};
      }
      lock.lock();
    }
    if (outcome) p.finished.outcomes[index] = std::move(*outcome);
    if (failure && !p.finished.failure) p.finished.failure = std::move(failure);
    if (--p.remaining == 0) {
      done_.push_back(id);
      chunk_done_.notify_all();
    }
  }
}

}  // namespace sms::cluster
