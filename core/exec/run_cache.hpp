#pragma once
// The runs a design has made, by (controller text, seed): a run is a pure function of the
// arena, the run length, the robot count, the controller and the seed, so a controller run
// again on a seed it has run on can be answered without simulating. Demonstration-Cho's
// rewards change every iteration while a run's final state does not (docs/design.md).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/exec/experiment.hpp"
#include "core/sim/model_revision.hpp"

namespace sms::exec {

// What every cached run shares; runs made in another scope are other runs.
struct RunScope {
  std::string arena_digest;  // text_digest of the arena's JSON as the runs saw it
  double length_s = 0;
  int robots = 0;
  int position_samples = 1;  // sim::RunSettings::position_samples of every run
  int flow_routes = 0;       // the demonstrated flow routes each run counts trips on
  int moment_samples = 0;    // the ticks of demonstrated moments each run keeps positions at
  // The simulator model the runs were made with (sim::kModelRevision; empty: a model before
  // run caches recorded it).
  std::string model{sim::kModelRevision};
  // Where the runs were made: empty for the design model; for a robust design's runs, each in
  // the pseudo-reality its seed draws, the text_digest of the reality model's JSON.
  std::string reality{};
  bool operator==(const RunScope&) const = default;
};

class RunCache {
 public:
  struct Entry {
    std::uint32_t controller = 0;  // index into controllers()
    std::uint64_t seed = 0;
    Outcome outcome;
  };

  explicit RunCache(RunScope scope = {}) : scope_(std::move(scope)) {}

  const RunScope& scope() const { return scope_; }
  // The run of `controller` on `seed`, or null when it was never made.
  const Outcome* find(std::string_view controller, std::uint64_t seed) const;
  std::optional<std::size_t> index_of(std::string_view controller, std::uint64_t seed) const;
  // Keeps the run (a run already kept is left as it is); returns its entry's index.
  std::size_t add(std::string_view controller, std::uint64_t seed, Outcome outcome);

  // A design resumed from its cache is replayed from its start: every run it made comes again,
  // in the order it was first made, and is answered from the cache instead of simulated. The
  // runs below the horizon are those the replay has come to (all of them, unless replaying).
  std::size_t horizon() const { return horizon_; }
  bool replaying() const { return horizon_ < entries_.size(); }
  void rewind() { horizon_ = 0; }
  // The replay comes to entry `index`; false when that is not the next one (the design made
  // its runs in another order: it is not the design the cache belongs to).
  bool pass(std::size_t index);

  // Runs in the order they were added: a cache cut to its first n runs is the cache as it was.
  std::size_t size() const { return entries_.size(); }
  const Entry& entry(std::size_t index) const { return entries_[index]; }
  const std::vector<std::string>& controllers() const { return controllers_; }
  // The entries of one controller, in the order they were added.
  const std::vector<std::size_t>& runs_of(std::uint32_t controller) const { return runs_by_controller_[controller]; }
  std::optional<std::uint32_t> controller_index(std::string_view controller) const;

 private:
  struct TextHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  struct RunKey {
    std::uint32_t controller;
    std::uint64_t seed;
    bool operator==(const RunKey&) const = default;
  };
  struct RunKeyHash {
    std::size_t operator()(const RunKey& k) const { return std::hash<std::uint64_t>{}(k.seed * 0x9e3779b97f4a7c15ULL ^ k.controller); }
  };

  RunScope scope_;
  std::vector<std::string> controllers_;
  std::unordered_map<std::string, std::uint32_t, TextHash, std::equal_to<>> controller_ids_;
  std::vector<std::vector<std::size_t>> runs_by_controller_;
  std::vector<Entry> entries_;
  std::unordered_map<RunKey, std::size_t, RunKeyHash> index_;
  std::size_t horizon_ = 0;
};

}  // namespace sms::exec
