#pragma once
// A design run by the embedded core on a worker thread, for the desktop window: started on a
// copy of the arena, watched by polling snapshot() once a frame, cancelled at any time.
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/design/demonstration_cho.hpp"
#include "core/design/irace.hpp"
#include "core/exec/evaluator.hpp"

namespace sms::desktop {

struct DesignRequest {
  std::string method = "demo-cho";  // demo-cho, chocolate or evostick
  int budget = 500;                 // runs (demo-cho: per iteration)
  int iterations = 3;               // demo-cho
  design::RaceTest race_test = design::RaceTest::Friedman;  // demo-cho, chocolate: irace's test
  design::DemoChoProtocol protocol = design::DemoChoProtocol::Incremental;  // demo-cho
  std::uint64_t seed = 1;
  double length_s = 0;  // 0: the arena's
  bool robust = false;  // every run in the pseudo-reality its seed draws (docs/reality.md)
};

class DesignRunner {
 public:
  ~DesignRunner();

  // False (and `error` set) when the arena cannot run that method, or a design is running.
  bool start(const Arena& arena, const DesignRequest& request, std::string& error);
  void cancel();

  struct Snapshot {
    bool running = false;
    std::string status;         // "running", "finished", "cancelled", "failed: ..."
    std::vector<float> curve;   // t per iteration (demo-cho) or the best estimated score
    std::vector<double> simulations;  // the runs the design had used at each point of the curve
    int cache_hits = 0, evaluations = 0;  // incremental demo-cho: evaluations so far, and how many the run cache served
    std::string best;           // the best design so far: --fsm-config or weights
    int used = 0, planned = 0;  // simulation runs
    // Demonstration-Cho: its iterations as they ended (the reward map's weights come from them),
    // the feature map it learned with and the arena it ran on (the window's may have changed since).
    std::vector<design::DemoChoEvent> events;
    design::FeatureKind features = design::FeatureKind::PatchesObstaclesNeighbours;
    std::shared_ptr<const Arena> arena;
  };
  Snapshot snapshot() const;

  struct Shared;

 private:
  std::shared_ptr<Shared> shared_;
  std::thread worker_;
};

}  // namespace sms::desktop
