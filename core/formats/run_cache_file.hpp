#pragma once
// The run cache of a Demonstration-Cho design as a file beside its result (docs/formats.md):
// a header with the runs' scope, then records appended after every iteration -- a controller's
// text the first time a run uses it, then each run: controller, seed, score, final positions,
// and a checksum. Only whole records count; a resumed design reads exactly the runs its
// result's last iteration recorded and drops the rest.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "core/exec/run_cache.hpp"

namespace sms {

// How much of a cache a file holds already: what the next append starts after.
struct RunCacheCursor {
  std::size_t runs = 0;
  std::size_t controllers = 0;
};

std::string encode_run_cache_header(const exec::RunScope& scope);
// The records of the cache's runs after `cursor` (the controllers they bring first), and the
// cursor moved to the end of the cache.
std::string encode_run_cache_runs(const exec::RunCache& cache, RunCacheCursor& cursor);

struct RunCacheRead {
  std::optional<exec::RunCache> cache;
  std::size_t bytes = 0;  // where the last run read ends: what a file cut there holds
  std::string error;      // what is wrong and at which byte, when cache is empty
};
// The first `runs` runs of a file written by the encoders; an error when it holds fewer or
// another scope (it belongs to another design, or was damaged).
RunCacheRead decode_run_cache(std::string_view bytes, std::size_t runs, const exec::RunScope& expected);

}  // namespace sms
