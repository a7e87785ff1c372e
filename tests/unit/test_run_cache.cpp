// The run cache: what it keeps, how a batch goes through it, and its file.
#include <doctest/doctest.h>

#include <map>

#include "core/exec/caching_evaluator.hpp"
#include "core/exec/run_cache.hpp"
#include "core/formats/run_cache_file.hpp"

using namespace sms;

namespace {

// A deterministic stand-in for the simulator that counts what it is asked to run; `drift`
// makes its runs differ from what it gave before (a simulator that changed under the cache).
class CountingEvaluator final : public exec::Evaluator {
 public:
  std::vector<exec::Outcome> evaluate(const std::vector<exec::Experiment>& batch) override {
    std::vector<exec::Outcome> out;
    for (const exec::Experiment& e : batch) {
      ++runs;
      const double x = static_cast<double>(e.controller.size()) + static_cast<double>(e.seed % 97) + drift;
      out.push_back({x * 10, {Vec2(x, -x), Vec2(0.5, x / 3)}});
    }
    return out;
  }
  int parallelism() const override { return 1; }
  int runs = 0;
  double drift = 0;
};

exec::Experiment pfsm(const std::string& text, std::uint64_t seed) { return {exec::ControllerKind::Pfsm, text, seed}; }

}  // namespace

TEST_CASE("the run cache keeps each (controller, seed) once, in the order runs came") {
  exec::RunCache cache({"abc", 120, 2});
  CHECK(cache.find("a", 1) == nullptr);
  CHECK(cache.add("a", 1, {5, {Vec2(1, 2)}}) == 0);
  CHECK(cache.add("b", 1, {6, {}}) == 1);
  CHECK(cache.add("a", 2, {7, {}}) == 2);
  CHECK(cache.add("a", 1, {99, {}}) == 0);  // kept as first made
  REQUIRE(cache.size() == 3);
  CHECK(cache.find("a", 1)->score == 5);
  CHECK(cache.find("a", 1)->final_positions == std::vector<Vec2>{Vec2(1, 2)});
  CHECK(cache.find("b", 2) == nullptr);
  CHECK(cache.controllers() == std::vector<std::string>{"a", "b"});
  CHECK(cache.runs_of(*cache.controller_index("a")) == std::vector<std::size_t>{0, 2});
  CHECK(cache.entry(1).seed == 1);
  CHECK_FALSE(cache.controller_index("c"));
}

TEST_CASE("a batch through the cache simulates only what is new, each run once, and counts the rest as hits") {
  CountingEvaluator sim;
  exec::RunCache cache;
  exec::CachingEvaluator caching(sim, cache);
  const std::vector<exec::Experiment> first{pfsm("x", 1), pfsm("y", 1), pfsm("x", 1), pfsm("x", 2)};
  CHECK(caching.price(first) == 3);
  const auto a = caching.evaluate(first);
  CHECK(sim.runs == 3);
  CHECK(caching.counts().simulations == 3);
  CHECK(caching.counts().hits == 1);  // the repeat inside the batch
  CHECK(a[0].score == a[2].score);
  const std::vector<exec::Experiment> second{pfsm("x", 2), pfsm("z", 1)};
  CHECK(caching.price(second) == 1);
  const auto b = caching.evaluate(second);
  CHECK(sim.runs == 4);
  CHECK(caching.counts().simulations == 4);
  CHECK(caching.counts().hits == 2);
  CHECK(caching.counts().evaluations() == 6);
  CHECK(b[0].final_positions == a[3].final_positions);
  // The answers are what the simulator gives for each run, whatever the cache served.
  CountingEvaluator plain;
  CHECK(plain.evaluate(second)[0].score == b[0].score);
  CHECK(plain.evaluate(second)[1].final_positions == b[1].final_positions);
}

TEST_CASE("with hits not served every run is simulated and checked, and the counts are a serving cache's") {
  CountingEvaluator serving_sim, checking_sim;
  exec::RunCache serving_cache, checking_cache;
  exec::CachingEvaluator serving(serving_sim, serving_cache), checking(checking_sim, checking_cache, false);
  const std::vector<exec::Experiment> batch{pfsm("x", 1), pfsm("x", 1), pfsm("y", 3)};
  for (int round = 0; round < 2; ++round) {
    const auto s = serving.evaluate(batch);
    const auto c = checking.evaluate(batch);
    for (std::size_t k = 0; k < batch.size(); ++k) CHECK(s[k].final_positions == c[k].final_positions);
  }
  CHECK(serving.counts().simulations == checking.counts().simulations);
  CHECK(serving.counts().hits == checking.counts().hits);
  CHECK(serving_sim.runs == 2);
  CHECK(checking_sim.runs == 4);  // each distinct run, every time it is asked for
  checking_sim.drift = 0.5;
  CHECK_THROWS_WITH_AS(checking.evaluate(batch), doctest::Contains("disagrees with a simulation of 'x' on seed 1"), std::logic_error);
}

TEST_CASE("a stopped batch keeps nothing in the cache") {
  struct Stopping final : exec::Evaluator {
    std::vector<exec::Outcome> evaluate(const std::vector<exec::Experiment>&) override { throw exec::Cancelled(); }
    int parallelism() const override { return 1; }
  } stopping;
  exec::RunCache cache;
  exec::CachingEvaluator caching(stopping, cache);
  CHECK_THROWS_AS(caching.evaluate({pfsm("x", 1)}), exec::Cancelled);
  CHECK(cache.size() == 0);
  CHECK(caching.counts().evaluations() == 0);
}

TEST_CASE("the run cache file reads back its first runs exactly, cut where the design recorded") {
  const exec::RunScope scope{"digest-1", 180, 2};
  exec::RunCache cache(scope);
  cache.add("--nstates 1 --s0 0 --rwm0 5", 11, {1.5, {Vec2(0.1, -0.2), Vec2(1.0 / 3, 2e-300)}});
  cache.add("--nstates 1 --s0 1", 11, {-2.25, {Vec2(4, 5), Vec2(6, 7)}});
  RunCacheCursor cursor;
  std::string file = encode_run_cache_header(scope) + encode_run_cache_runs(cache, cursor);
  CHECK(cursor.runs == 2);
  CHECK(cursor.controllers == 2);
  const std::size_t after_two = file.size();
  cache.add("--nstates 1 --s0 0 --rwm0 5", 12, {3, {Vec2(8, 9), Vec2(10, 11)}});
  cache.add("--nstates 1 --s0 4", 12, {4, {Vec2(12, 13), Vec2(14, 15)}});
  file += encode_run_cache_runs(cache, cursor);  // an append brings only the new runs
  CHECK(cursor.runs == 4);
  CHECK(cursor.controllers == 3);

  const RunCacheRead all = decode_run_cache(file, 4, scope);
  REQUIRE(all.cache);
  REQUIRE(all.cache->size() == 4);
  CHECK(all.bytes == file.size());
  for (std::size_t k = 0; k < 4; ++k) {
    CAPTURE(k);
    const auto& e = cache.entry(k);
    const exec::Outcome* back = all.cache->find(cache.controllers()[e.controller], e.seed);
    REQUIRE(back);
    CHECK(back->score == e.outcome.score);
    CHECK(back->final_positions == e.outcome.final_positions);  // to the last bit
  }
  const RunCacheRead two = decode_run_cache(file, 2, scope);
  REQUIRE(two.cache);
  CHECK(two.cache->size() == 2);
  CHECK(two.bytes == after_two);
  CHECK(two.cache->controllers().size() == 2);
  // A torn tail after the recorded runs does not matter; one inside them does.
  CHECK(decode_run_cache(file.substr(0, file.size() - 3), 3, scope).cache);
  CHECK_FALSE(decode_run_cache(file.substr(0, file.size() - 3), 4, scope).cache);
}

TEST_CASE("a run cache that keeps earlier moments reads them back exactly, and is another setting than one that does not") {
  const exec::RunScope scope{"digest-1", 180, 2, 3};
  exec::RunCache cache(scope);
  cache.add("a", 1, {1.5, {Vec2(0.1, -0.2), Vec2(1.0 / 3, 2e-300)}, {Vec2(1, 2), Vec2(3, 4), Vec2(-5, 6e-310), Vec2(7, 8)}});
  cache.add("b", 2, {2, {Vec2(4, 5), Vec2(6, 7)}, {Vec2(0, 0), Vec2(1, 1), Vec2(2, 2), Vec2(3, 3)}});
  RunCacheCursor cursor;
  const std::string file = encode_run_cache_header(scope) + encode_run_cache_runs(cache, cursor);
  CHECK(file.substr(0, 8) == "SMSRUNS5");
  const RunCacheRead back = decode_run_cache(file, 2, scope);
  REQUIRE(back.cache);
  CHECK(back.cache->scope() == scope);
  for (const auto& [controller, seed] : {std::pair<const char*, std::uint64_t>{"a", 1}, {"b", 2}}) {
    CAPTURE(controller);
    CHECK(back.cache->find(controller, seed)->earlier_positions == cache.find(controller, seed)->earlier_positions);
    CHECK(back.cache->find(controller, seed)->final_positions == cache.find(controller, seed)->final_positions);
  }
  const RunCacheRead end_only = decode_run_cache(file, 2, {"digest-1", 180, 2});
  CHECK_FALSE(end_only.cache);
  CHECK(end_only.error.find("3 moments a run") != std::string::npos);
  const exec::RunScope plain{"digest-1", 180, 2};
  CHECK_FALSE(decode_run_cache(encode_run_cache_header(plain), 0, scope).cache);
  CHECK(decode_run_cache(encode_run_cache_header(plain), 0, plain).cache);
}

TEST_CASE("a run cache names the simulator model of its runs, and one of an earlier model is another setting") {
  const exec::RunScope scope{"digest-1", 180, 2};
  CHECK(scope.model == sim::kModelRevision);
  const std::string header = encode_run_cache_header(scope);
  CHECK(header.substr(0, 8) == "SMSRUNS5");
  CHECK(header.find(std::string(sim::kModelRevision)) == 12);  // after the magic and its length
  // A version-1 file, as the studio wrote them before (the end of each run alone): still read,
  // as runs of a model before the revision was recorded.
  std::string old_header = "SMSRUNS1";
  const auto put = [&](const auto& value) { old_header.append(reinterpret_cast<const char*>(&value), sizeof value); };
  put(std::uint32_t{8});
  old_header += "digest-1";
  put(180.0);
  put(std::int32_t{2});
  const RunCacheRead today = decode_run_cache(old_header, 0, scope);
  CHECK_FALSE(today.cache);
  CHECK(today.error.find("simulator model before 2026-12-24") != std::string::npos);
  exec::RunScope earlier = scope;
  earlier.model.clear();
  CHECK(decode_run_cache(old_header, 0, earlier).cache);
  exec::RunScope other = scope;
  other.model = "2030-01-01";
  CHECK(decode_run_cache(header, 0, other).error.find("simulator model " + std::string(sim::kModelRevision)) != std::string::npos);
}

TEST_CASE("a robust design's run cache names its reality model, and is another setting than the design model's") {
  exec::RunScope plain{"digest-1", 180, 2};
  exec::RunScope robust = plain;
  robust.reality = "37a12d3a459c4257";
  CHECK(encode_run_cache_header(plain).substr(0, 8) == "SMSRUNS5");  // other caches stay version 5
  const std::string header = encode_run_cache_header(robust);
  CHECK(header.substr(0, 8) == "SMSRUNS6");
  const RunCacheRead back = decode_run_cache(header, 0, robust);
  REQUIRE_MESSAGE(back.cache, back.error);
  CHECK(back.cache->scope() == robust);
  const RunCacheRead as_plain = decode_run_cache(header, 0, plain);
  CHECK_FALSE(as_plain.cache);
  CHECK(as_plain.error.find("in the pseudo-realities of reality model 37a12d3a459c4257") != std::string::npos);
  CHECK_FALSE(decode_run_cache(encode_run_cache_header(plain), 0, robust).cache);
}

TEST_CASE("a run cache of runs that count trips keeps them exactly, and is another setting than one that does not") {
  const exec::RunScope scope{"digest-1", 250, 2, 1, 2};
  exec::RunCache cache(scope);
  cache.add("a", 1, {4, {Vec2(0.1, -0.2), Vec2(0.3, 0.4)}, {}, {3, 1}});
  cache.add("b", 2, {0, {Vec2(4, 5), Vec2(6, 7)}, {}, {0, 2147483647}});
  RunCacheCursor cursor;
  const std::string file = encode_run_cache_header(scope) + encode_run_cache_runs(cache, cursor);
  CHECK(file.substr(0, 8) == "SMSRUNS5");
  const RunCacheRead back = decode_run_cache(file, 2, scope);
  REQUIRE(back.cache);
  CHECK(back.cache->scope() == scope);
  CHECK(back.cache->find("a", 1)->trips == std::vector<int>{3, 1});
  CHECK(back.cache->find("b", 2)->trips == std::vector<int>{0, 2147483647});
  CHECK(back.cache->find("b", 2)->final_positions == cache.find("b", 2)->final_positions);
  const RunCacheRead no_trips = decode_run_cache(file, 2, {"digest-1", 250, 2});
  CHECK_FALSE(no_trips.cache);
  CHECK(no_trips.error.find("trips on 2 flow routes") != std::string::npos);
  // With moments too.
  const exec::RunScope both{"digest-1", 250, 2, 3, 1};
  exec::RunCache moments(both);
  moments.add("c", 5, {1, {Vec2(1, 1), Vec2(2, 2)}, {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(1, 1)}, {7}});
  RunCacheCursor again;
  const RunCacheRead read = decode_run_cache(encode_run_cache_header(both) + encode_run_cache_runs(moments, again), 1, both);
  REQUIRE(read.cache);
  CHECK(read.cache->find("c", 5)->earlier_positions == moments.find("c", 5)->earlier_positions);
  CHECK(read.cache->find("c", 5)->trips == std::vector<int>{7});
}

TEST_CASE("a run cache of runs that keep positions at demonstrated moments keeps them exactly, with or without trips") {
  const exec::RunScope scope{"digest-2", 120, 2, 1, 0, 3};
  exec::RunCache cache(scope);
  cache.add("a", 1, {4, {Vec2(0.1, -0.2), Vec2(0.3, 0.4)}, {}, {}, {Vec2(1, 2), Vec2(3, 4), Vec2(5, 6), Vec2(7, 8), Vec2(9, 10), Vec2(11, 0.125)}});
  RunCacheCursor cursor;
  const std::string file = encode_run_cache_header(scope) + encode_run_cache_runs(cache, cursor);
  CHECK(file.substr(0, 8) == "SMSRUNS5");
  const RunCacheRead back = decode_run_cache(file, 1, scope);
  REQUIRE_MESSAGE(back.cache, back.error);
  CHECK(back.cache->find("a", 1)->moment_positions == cache.find("a", 1)->moment_positions);
  const RunCacheRead without = decode_run_cache(file, 1, {"digest-2", 120, 2});
  CHECK_FALSE(without.cache);
  CHECK(without.error.find("positions at 3 ticks of demonstrated moments") != std::string::npos);
  // A record whose positions are not robots x ticks is damaged.
  exec::RunCache short_cache(scope);
  short_cache.add("b", 2, {0, {Vec2(0, 0), Vec2(1, 1)}, {}, {}, {Vec2(1, 2)}});
  RunCacheCursor c2;
  CHECK_FALSE(decode_run_cache(encode_run_cache_header(scope) + encode_run_cache_runs(short_cache, c2), 1, scope).cache);
  // With trips too.
  const exec::RunScope both{"digest-2", 120, 2, 1, 1, 1};
  exec::RunCache with_trips(both);
  with_trips.add("c", 3, {2, {Vec2(0, 0), Vec2(1, 1)}, {}, {5}, {Vec2(2, 2), Vec2(3, 3)}});
  RunCacheCursor c3;
  const RunCacheRead read = decode_run_cache(encode_run_cache_header(both) + encode_run_cache_runs(with_trips, c3), 1, both);
  REQUIRE_MESSAGE(read.cache, read.error);
  CHECK(read.cache->find("c", 3)->trips == std::vector<int>{5});
  CHECK(read.cache->find("c", 3)->moment_positions == with_trips.find("c", 3)->moment_positions);
}

TEST_CASE("a damaged, foreign or short run cache file is refused with where and why") {
  const exec::RunScope scope{"digest-1", 180, 1};
  exec::RunCache cache(scope);
  cache.add("a", 1, {1, {Vec2(1, 1)}});
  cache.add("a", 2, {2, {Vec2(2, 2)}});
  RunCacheCursor cursor;
  const std::string file = encode_run_cache_header(scope) + encode_run_cache_runs(cache, cursor);
  CHECK(decode_run_cache("not a cache", 0, scope).error.find("not a run cache") != std::string::npos);
  CHECK(decode_run_cache(file, 2, {"digest-2", 180, 1}).error.find("another setting") != std::string::npos);
  CHECK(decode_run_cache(file, 2, {"digest-1", 120, 1}).error.find("another setting") != std::string::npos);
  const RunCacheRead short_read = decode_run_cache(file, 3, scope);
  CHECK_FALSE(short_read.cache);
  CHECK(short_read.error.find("the file ends (after 2 of the 3 runs") != std::string::npos);
  for (std::size_t at = encode_run_cache_header(scope).size(); at < file.size(); ++at) {
    CAPTURE(at);
    std::string damaged = file;
    damaged[at] = static_cast<char>(damaged[at] ^ 0x5a);
    const RunCacheRead read = decode_run_cache(damaged, 2, scope);
    CHECK_FALSE(read.cache);
    CHECK(read.error.find("byte ") == 0);
  }
  CHECK(decode_run_cache(file, 0, scope).cache->size() == 0);
}
