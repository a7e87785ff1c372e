#pragma once
// A Demonstration-Cho design's run cache on disk (core/formats/run_cache_file): started with
// the runs a design goes on from, then grown after every iteration, before the result that
// counts those runs is saved. What `studio design`, `studio experiment` and the server's jobs
// keep beside their results, so that a resumed design finds its runs again.
#include <filesystem>
#include <optional>
#include <string>

#include "core/exec/run_cache.hpp"
#include "core/formats/run_cache_file.hpp"

namespace sms::store {

// RESULT with its extension replaced by .runs (RESULT.runs when it already ends in .runs).
std::filesystem::path run_cache_path_for(const std::filesystem::path& result);

class RunCacheFile {
 public:
  explicit RunCacheFile(std::filesystem::path path) : path_(std::move(path)) {}
  const std::filesystem::path& path() const { return path_; }

  // Writes the file anew, atomically, with every run the cache holds.
  bool start(const exec::RunCache& cache, std::string& error);
  // Appends the runs added since the last write (start() first, unless the file is there).
  bool append(const exec::RunCache& cache, std::string& error);

 private:
  std::filesystem::path path_;
  RunCacheCursor cursor_;
  bool started_ = false;
};

// The first `runs` runs of the cache file at `path`, or nullopt with `error` saying what is
// wrong (missing, of another scope, damaged, too short).
std::optional<exec::RunCache> read_run_cache_file(const std::filesystem::path& path, std::size_t runs, const exec::RunScope& scope,
                                                  std::string& error);

}  // namespace sms::store
