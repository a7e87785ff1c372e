#pragma once
// A Demonstration-Cho design of hours keeps its result file up to date: after every iteration,
// -o holds the result so far, marked "stopped", so that `studio design --resume` can go on from
// it even after a crash or a kill that left no time to write the partial result. The
// incremental protocol's run cache is saved first, so the result never counts runs it lacks.
#include <chrono>
#include <filesystem>
#include <string>

#include "core/design/demonstration_cho.hpp"
#include "core/formats/design_json.hpp"
#include "studio/store/run_cache_store.hpp"

namespace sms::cli {

class DemoChoCheckpoint final : public design::DemoChoObserver {
 public:
  // Forwards everything to `next`. `earlier`: the events a resumed design starts from, and the
  // epsilon it ends at (design::demo_cho_epsilon), which the saved result records.
  // An empty path saves nothing.
  // `cache`, when given, is saved to `cache_file` before each save of the result.
  DemoChoCheckpoint(design::DemoChoObserver& next, std::filesystem::path path, const design::DemoChoSettings& settings,
                    DesignContext context, design::DemoChoResult earlier, const exec::RunCache* cache = nullptr,
                    store::RunCacheFile* cache_file = nullptr);

  void on_event(const design::DemoChoEvent& event) override;
  void on_progress(int used, int planned) override { next_.on_progress(used, planned); }

 private:
  design::DemoChoObserver& next_;
  std::filesystem::path path_;
  const design::DemoChoSettings& settings_;
  DesignContext context_;
  design::DemoChoResult so_far_;
  const exec::RunCache* cache_;
  store::RunCacheFile* cache_file_;
  double earlier_seconds_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  bool warned_ = false;
};

}  // namespace sms::cli
