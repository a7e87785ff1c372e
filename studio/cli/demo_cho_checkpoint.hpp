#pragma once
// A Demonstration-Cho design of hours keeps its result file up to date: after every iteration,
// -o holds the result so far, marked "stopped", so that `studio design --resume` can go on from
// it even after a crash or a kill that left no time to write the partial result.
#include <chrono>
#include <filesystem>
#include <string>

#include "core/design/demonstration_cho.hpp"
#include "core/formats/design_json.hpp"

namespace sms::cli {

class DemoChoCheckpoint final : public design::DemoChoObserver {
 public:
  // Forwards everything to `next`. `earlier`: the events a resumed design starts from.
  // An empty path saves nothing.
  DemoChoCheckpoint(design::DemoChoObserver& next, std::filesystem::path path, const design::DemoChoSettings& settings,
                    DesignContext context, design::DemoChoResult earlier);

  void on_event(const design::DemoChoEvent& event) override;
  void on_progress(int used, int planned) override { next_.on_progress(used, planned); }

 private:
  design::DemoChoObserver& next_;
  std::filesystem::path path_;
  const design::DemoChoSettings& settings_;
  DesignContext context_;
  design::DemoChoResult so_far_;
  double earlier_seconds_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  bool warned_ = false;
};

}  // namespace sms::cli
