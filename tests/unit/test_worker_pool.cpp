// A worker rank's pool (studio/cluster/worker_pool), without MPI: chunks in, each chunk's
// outcomes out once all its runs are done, equal to the thread pool's; errors per chunk.
#include <doctest/doctest.h>

#include <chrono>
#include <set>

#include "core/exec/thread_pool_evaluator.hpp"
#include "studio/cluster/worker_pool.hpp"
#include "test_support.hpp"

using namespace sms;
using sms::test::short_aac;

namespace {

cluster::WorkerPool::Finished take(cluster::WorkerPool& pool) {
  for (int tries = 0; tries < 600; ++tries)
    if (auto f = pool.take_finished(std::chrono::milliseconds(100))) return std::move(*f);
  FAIL("no chunk finished within a minute");
  return {};
}

}  // namespace

TEST_CASE("the worker pool returns every chunk with the thread pool's outcomes, whatever thread ran what") {
  const auto target = short_aac(5);
  std::vector<exec::Experiment> all;
  for (std::uint64_t seed = 1; seed <= 14; ++seed)
    all.push_back({exec::ControllerKind::Pfsm, seed % 3 ? "--nstates 1 --s0 0 --rwm0 10" : "--nstates 1 --s0 2", seed});
  exec::ThreadPoolEvaluator reference(target, 1);
  const auto expected = reference.evaluate(all);

  cluster::WorkerPool pool(target, 3);
  CHECK(pool.threads() == 3);
  CHECK_FALSE(pool.busy());
  // Chunks of 5, 0 (an empty one) and the rest, all in flight at once.
  pool.submit({0, {all.begin(), all.begin() + 5}});
  pool.submit({5, {}});
  pool.submit({5, {all.begin() + 5, all.end()}});
  CHECK(pool.busy());
  std::set<std::uint64_t> firsts;
  std::size_t outcomes = 0;
  for (int k = 0; k < 3; ++k) {
    const auto f = take(pool);
    CHECK_FALSE(f.failure);
    firsts.insert(f.first);
    for (std::size_t i = 0; i < f.outcomes.size(); ++i) {
      CHECK(f.outcomes[i].score == expected[f.first + i].score);
      CHECK(f.outcomes[i].final_positions == expected[f.first + i].final_positions);
    }
    outcomes += f.outcomes.size();
  }
  CHECK(outcomes == all.size());
  CHECK(firsts == std::set<std::uint64_t>{0, 5});
  CHECK_FALSE(pool.busy());
  CHECK_FALSE(pool.take_finished(std::chrono::milliseconds(1)));
}

TEST_CASE("a run that fails fails its chunk with the error's kind, and the other chunks go on") {
  cluster::WorkerPool pool(short_aac(5), 2);
  pool.submit({0, {{exec::ControllerKind::Pfsm, "--nstates 1 --s0 0 --rwm0 10", 1}, {exec::ControllerKind::Pfsm, "--nstates banana", 2}}});
  pool.submit({2, {{exec::ControllerKind::Pfsm, "--nstates 1 --s0 2", 3}}});
  int failed = 0, good = 0;
  for (int k = 0; k < 2; ++k) {
    const auto f = take(pool);
    if (f.failure) {
      ++failed;
      CHECK(f.first == 0);
      CHECK(f.failure->invalid_argument);
      CHECK(f.failure->message.find("fsm-config") != std::string::npos);
    } else {
      ++good;
      CHECK(f.first == 2);
    }
  }
  CHECK(failed == 1);
  CHECK(good == 1);
}

TEST_CASE("a worker pool refuses a target it cannot run, before any thread starts") {
  auto target = short_aac(5);
  target.objective = "no-such-objective";
  CHECK_THROWS_AS(cluster::WorkerPool(target, 2), std::invalid_argument);
}
