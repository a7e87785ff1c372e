#include "studio/store/run_cache_store.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace sms::store {

namespace fs = std::filesystem;

fs::path run_cache_path_for(const fs::path& result) {
  if (result.extension() == ".runs") return result.string() + ".runs";
  fs::path cache = result;
  return cache.replace_extension(".runs");
}

namespace {

bool write_bytes(const fs::path& path, const std::string& bytes, std::ios::openmode mode, std::string& error) {
  std::ofstream out(path, std::ios::binary | mode);
  if (out) {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
  }
  if (!out) error = "cannot write the run cache " + path.string() + ": " + std::strerror(errno);
  return static_cast<bool>(out);
}

}  // namespace

bool RunCacheFile::start(const exec::RunCache& cache, std::string& error) {
  cursor_ = {};
  const std::string bytes = encode_run_cache_header(cache.scope()) + encode_run_cache_runs(cache, cursor_);
  const fs::path temporary = path_.string() + ".tmp-studio";
  if (!write_bytes(temporary, bytes, std::ios::trunc, error)) return false;
  std::error_code ec;
  fs::rename(temporary, path_, ec);
  if (ec) {
    error = "cannot write the run cache " + path_.string() + ": " + ec.message();
    fs::remove(temporary, ec);
    return false;
  }
  started_ = true;
  return true;
}

bool RunCacheFile::append(const exec::RunCache& cache, std::string& error) {
  if (!started_) return start(cache, error);
  RunCacheCursor next = cursor_;
  const std::string bytes = encode_run_cache_runs(cache, next);
  if (bytes.empty()) return true;
  if (!write_bytes(path_, bytes, std::ios::app, error)) {
    started_ = false;  // a part may be written: the next save starts the file over
    return false;
  }
  cursor_ = next;
  return true;
}

std::optional<exec::RunCache> read_run_cache_file(const fs::path& path, std::size_t runs, const exec::RunScope& scope, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot read the run cache " + path.string() + ": " + std::strerror(errno);
    return std::nullopt;
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  RunCacheRead read = decode_run_cache(bytes.str(), runs, scope);
  if (!read.cache) {
    error = path.string() + ": " + read.error;
    return std::nullopt;
  }
  return std::move(read.cache);
}

}  // namespace sms::store
