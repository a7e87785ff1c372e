#include "core/formats/run_cache_file.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace sms {

namespace {

// Version 1 keeps the end of each run; version 2 (runs that keep earlier moments too, for
// features over the run) adds the moment count to the header and the positions to each run;
// version 3 (runs that count trips on demonstrated flows) adds the route count after the moment
// count and each run's trips after its positions; version 4 (runs that keep the positions at
// demonstrated moments) adds the count of their ticks after the route count (which may then be 0)
// and each run's positions at them after its trips. Version 5, the only one written now, starts
// with the simulator model the runs were made with, then has every count of version 4; its
// records are those of the versions before for the same scope. Runs read from versions 1 - 4
// were made with a model before the revision was recorded. Version 6, written for a robust
// design's runs alone (so that other caches stay those of version 5), is version 5 with the
// reality model's digest after the simulator model.
constexpr std::string_view kMagic = "SMSRUNS1";
constexpr std::string_view kMagicWithModel = "SMSRUNS5";
constexpr std::string_view kMagicWithReality = "SMSRUNS6";
constexpr std::size_t kLongestModelName = 256;
constexpr std::string_view kMagicWithMoments = "SMSRUNS2";
constexpr std::string_view kMagicWithTrips = "SMSRUNS3";
constexpr std::string_view kMagicWithDemonstratedMoments = "SMSRUNS4";
// A route or moment-tick count beyond these is a damaged header.
constexpr int kMostRoutes = 10'000;
constexpr int kMostMomentTicks = 1'000'000;
constexpr char kController = 'C';
constexpr char kRun = 'R';
// A final-position count beyond this is a damaged record, not a swarm.
constexpr std::uint32_t kMostRobots = 1'000'000;

static_assert(std::endian::native == std::endian::little, "the run cache file is written little-endian, as the machine stores numbers");

template <typename T>
void put(std::string& out, T value) {
  static_assert(std::is_trivially_copyable_v<T>);
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

void put_text(std::string& out, std::string_view text) {
  put(out, static_cast<std::uint32_t>(text.size()));
  out.append(text);
}

// FNV-1a over a record's bytes: a damaged run is refused, never taken for a real one.
std::uint32_t checksum(std::string_view bytes) {
  std::uint32_t h = 2166136261u;
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
  return h;
}

class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  template <typename T>
  bool get(T& value) {
    if (bytes_.size() - at_ < sizeof(T)) return false;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  bool text(std::string& out) {
    std::uint32_t size = 0;
    if (!get(size) || bytes_.size() - at_ < size) return false;
    out.assign(bytes_.substr(at_, size));
    at_ += size;
    return true;
  }
  std::size_t at() const { return at_; }
  bool done() const { return at_ == bytes_.size(); }
  std::string_view since(std::size_t from) const { return bytes_.substr(from, at_ - from); }

 private:
  std::string_view bytes_;
  std::size_t at_ = 0;
};

bool read_header(Reader& in, exec::RunScope& scope) {
  std::string magic(kMagic.size(), '\0');
  for (char& c : magic)
    if (!in.get(c)) return false;
  if (magic != kMagic && magic != kMagicWithMoments && magic != kMagicWithTrips && magic != kMagicWithDemonstratedMoments &&
      magic != kMagicWithModel && magic != kMagicWithReality)
    return false;
  scope.model.clear();
  scope.reality.clear();
  const bool with_model = magic == kMagicWithModel || magic == kMagicWithReality;
  if (with_model && (!in.text(scope.model) || scope.model.size() > kLongestModelName)) return false;
  if (magic == kMagicWithReality && (!in.text(scope.reality) || scope.reality.empty() || scope.reality.size() > kLongestModelName))
    return false;
  if (!in.text(scope.arena_digest) || !in.get(scope.length_s) || !in.get(scope.robots)) return false;
  scope.position_samples = 1;
  scope.flow_routes = 0;
  scope.moment_samples = 0;
  if (magic == kMagic) return true;
  if (with_model)
    return in.get(scope.position_samples) && scope.position_samples >= 1 && in.get(scope.flow_routes) && scope.flow_routes >= 0 &&
           scope.flow_routes <= kMostRoutes && in.get(scope.moment_samples) && scope.moment_samples >= 0 &&
           scope.moment_samples <= kMostMomentTicks;
  if (magic == kMagicWithMoments) return in.get(scope.position_samples) && scope.position_samples > 1;
  if (!in.get(scope.position_samples) || scope.position_samples < 1 || !in.get(scope.flow_routes)) return false;
  if (magic == kMagicWithTrips) return scope.flow_routes > 0 && scope.flow_routes <= kMostRoutes;
  return scope.flow_routes >= 0 && scope.flow_routes <= kMostRoutes && in.get(scope.moment_samples) && scope.moment_samples > 0 &&
         scope.moment_samples <= kMostMomentTicks;
}

bool keeps_trips(const exec::RunScope& scope) { return scope.flow_routes > 0; }
bool keeps_moment_positions(const exec::RunScope& scope) { return scope.moment_samples > 0; }
// Versions 3 and 4 write the moments of every run, even one alone.
bool keeps_moments(const exec::RunScope& scope) { return scope.position_samples > 1 || keeps_trips(scope) || keeps_moment_positions(scope); }

std::string describe(const exec::RunScope& s) {
  return "simulator model " + (s.model.empty() ? std::string("before 2026-12-24") : s.model) +
         (s.reality.empty() ? std::string() : ", in the pseudo-realities of reality model " + s.reality) + ", arena " +
         (s.arena_digest.empty() ? std::string("(no digest)") : s.arena_digest) + ", " + std::to_string(s.robots) +
         " robots, " + std::to_string(s.length_s) + " s" +
         (keeps_moments(s) ? ", " + std::to_string(s.position_samples) + " moments a run" : std::string()) +
         (keeps_trips(s) ? ", trips on " + std::to_string(s.flow_routes) + " flow routes" : std::string()) +
         (keeps_moment_positions(s) ? ", positions at " + std::to_string(s.moment_samples) + " ticks of demonstrated moments" : std::string());
}

void put_positions(std::string& out, const std::vector<Vec2>& positions) {
  for (const Vec2& p : positions) {
    put(out, p.x());
    put(out, p.y());
  }
}

bool get_positions(Reader& in, std::uint32_t count, std::vector<Vec2>& out) {
  for (std::uint32_t k = 0; k < count; ++k) {
    double x = 0, y = 0;
    if (!in.get(x) || !in.get(y)) return false;
    out.emplace_back(x, y);
  }
  return true;
}

}  // namespace

std::string encode_run_cache_header(const exec::RunScope& scope) {
  std::string out(scope.reality.empty() ? kMagicWithModel : kMagicWithReality);
  put_text(out, scope.model);
  if (!scope.reality.empty()) put_text(out, scope.reality);
  put_text(out, scope.arena_digest);
  put(out, scope.length_s);
  put(out, scope.robots);
  put(out, scope.position_samples);
  put(out, scope.flow_routes);
  put(out, scope.moment_samples);
  return out;
}

std::string encode_run_cache_runs(const exec::RunCache& cache, RunCacheCursor& cursor) {
  std::string out;
  for (; cursor.runs < cache.size(); ++cursor.runs) {
    const exec::RunCache::Entry& e = cache.entry(cursor.runs);
    // Controllers are numbered as runs first use them, so a run brings at most the next one.
    if (e.controller >= cursor.controllers) {
      const std::size_t start = out.size();
      out.push_back(kController);
      put_text(out, cache.controllers()[e.controller]);
      put(out, checksum(std::string_view(out).substr(start)));
      cursor.controllers = e.controller + 1u;
    }
    const std::size_t start = out.size();
    out.push_back(kRun);
    put(out, e.controller);
    put(out, e.seed);
    put(out, e.outcome.score);
    put(out, static_cast<std::uint32_t>(e.outcome.final_positions.size()));
    put_positions(out, e.outcome.final_positions);
    if (keeps_moments(cache.scope())) {
      put(out, static_cast<std::uint32_t>(e.outcome.earlier_positions.size()));
      put_positions(out, e.outcome.earlier_positions);
    }
    if (keeps_trips(cache.scope())) {
      put(out, static_cast<std::uint32_t>(e.outcome.trips.size()));
      for (const int t : e.outcome.trips) put(out, static_cast<std::int32_t>(t));
    }
    if (keeps_moment_positions(cache.scope())) {
      put(out, static_cast<std::uint32_t>(e.outcome.moment_positions.size()));
      put_positions(out, e.outcome.moment_positions);
    }
    put(out, checksum(std::string_view(out).substr(start)));
  }
  return out;
}

RunCacheRead decode_run_cache(std::string_view bytes, std::size_t runs, const exec::RunScope& expected) {
  RunCacheRead out;
  Reader in(bytes);
  exec::RunScope scope;
  if (!read_header(in, scope)) {
    out.error = "not a run cache of the studio (it does not start with a " + std::string(kMagic) + " header)";
    return out;
  }
  if (!(scope == expected)) {
    out.error = "its runs were made in another setting (" + describe(scope) + ", not " + describe(expected) + ")";
    return out;
  }
  exec::RunCache cache(scope);
  std::vector<std::string> controllers;
  const auto damaged = [&](std::size_t at, const std::string& what) {
    out.error = "byte " + std::to_string(at) + ": " + what + " (after " + std::to_string(cache.size()) + " of the " +
                std::to_string(runs) + " runs the design recorded)";
    return out;
  };
  while (cache.size() < runs) {
    const std::size_t start = in.at();
    char type = 0;
    if (!in.get(type)) return damaged(start, "the file ends");
    std::uint32_t sum = 0;
    if (type == kController) {
      std::string text;
      if (!in.text(text)) return damaged(start, "a controller record is cut short");
      const std::uint32_t expected_sum = checksum(in.since(start));
      if (!in.get(sum) || sum != expected_sum) return damaged(start, "a controller record is damaged");
      controllers.push_back(std::move(text));
      continue;
    }
    if (type != kRun) return damaged(start, "an unknown record");
    std::uint32_t controller = 0, robots = 0;
    exec::Outcome outcome;
    std::uint64_t seed = 0;
    if (!in.get(controller) || !in.get(seed) || !in.get(outcome.score) || !in.get(robots) || robots > kMostRobots)
      return damaged(start, "a run record is cut short");
    if (!get_positions(in, robots, outcome.final_positions)) return damaged(start, "a run record is cut short");
    if (keeps_moments(scope)) {
      std::uint32_t earlier = 0;
      if (!in.get(earlier) || std::uint64_t{earlier} > std::uint64_t{kMostRobots} * static_cast<std::uint64_t>(scope.position_samples) ||
          !get_positions(in, earlier, outcome.earlier_positions))
        return damaged(start, "a run record is cut short");
    }
    if (keeps_trips(scope)) {
      std::uint32_t routes = 0;
      if (!in.get(routes) || routes != static_cast<std::uint32_t>(scope.flow_routes)) return damaged(start, "a run record is cut short");
      for (std::uint32_t k = 0; k < routes; ++k) {
        std::int32_t trips = 0;
        if (!in.get(trips)) return damaged(start, "a run record is cut short");
        outcome.trips.push_back(trips);
      }
    }
    if (keeps_moment_positions(scope)) {
      std::uint32_t count = 0;
      if (!in.get(count) || std::uint64_t{count} != std::uint64_t{robots} * static_cast<std::uint64_t>(scope.moment_samples) ||
          !get_positions(in, count, outcome.moment_positions))
        return damaged(start, "a run record is cut short");
    }
    const std::uint32_t expected_sum = checksum(in.since(start));
    if (!in.get(sum) || sum != expected_sum) return damaged(start, "a run record is damaged");
    if (controller >= controllers.size()) return damaged(start, "a run names a controller the file has not given");
    const std::size_t before = cache.size();
    cache.add(controllers[controller], seed, std::move(outcome));
    if (cache.size() == before) return damaged(start, "a run is there twice");
  }
  out.bytes = in.at();
  out.cache = std::move(cache);
  return out;
}

}  // namespace sms
