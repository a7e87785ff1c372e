#pragma once
// The fixed workload every benchmark times in its own process, so that figures can be given
// as ratios that survive a shared, noisy machine: 10 million generator draws, best of 5.
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "core/random/rng.hpp"

namespace sms::bench {

inline double baseline_ms() {
  double best = 1e9;
  for (int repeat = 0; repeat < 5; ++repeat) {
    const auto start = std::chrono::steady_clock::now();
    Rng rng(42);
    double sink = 0;
    for (int i = 0; i < 10'000'000; ++i) sink += rng.uniform() * 0.5;
    if (sink < 0) std::printf("impossible\n");
    best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

}  // namespace sms::bench
