#include "studio/cluster/wire.hpp"

#include <cstring>
#include <type_traits>

#include "core/formats/arena_json.hpp"

namespace sms::cluster {

namespace {

// Every message starts with this, so that ranks of different builds refuse each other.
// Version 2: the target carries its reality model and an experiment whether it runs in a
// pseudo-reality (robust design).
constexpr std::uint32_t kWireVersion = 2;

class Writer {
 public:
  Writer() { put(kWireVersion); }
  template <typename T>
  void put(T value) {
    static_assert(std::is_trivially_copyable_v<T>);
    append(&value, sizeof value);
  }
  void put(const std::string& text) {
    put(static_cast<std::uint64_t>(text.size()));
    append(text.data(), text.size());
  }
  Bytes take() { return std::move(bytes_); }

 private:
  // resize + memcpy rather than insert: GCC 12 warns falsely on insert into an empty vector.
  void append(const void* data, std::size_t size) {
    if (size == 0) return;
    const std::size_t at = bytes_.size();
    bytes_.resize(at + size);
    std::memcpy(bytes_.data() + at, data, size);
  }

  Bytes bytes_;
};

class Reader {
 public:
  Reader(const Bytes& bytes, const char* what) : bytes_(bytes), what_(what) {
    if (get<std::uint32_t>() != kWireVersion)
      throw WireError(std::string(what_) + ": the ranks run different studio builds (wire version mismatch)");
  }
  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof value);
    at_ += sizeof value;
    return value;
  }
  std::string text() {
    const auto size = get<std::uint64_t>();
    need(size);
    std::string s(bytes_.data() + at_, size);
    at_ += size;
    return s;
  }
  // A count read from the message, bounded by the bytes left, so a bad count cannot make a
  // huge allocation.
  std::size_t count(std::size_t min_bytes_each) {
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - at_) / min_bytes_each) fail();
    return static_cast<std::size_t>(n);
  }
  void end() const {
    if (at_ != bytes_.size()) fail();
  }

 private:
  void need(std::uint64_t size) const {
    if (size > bytes_.size() - at_) fail();
  }
  [[noreturn]] void fail() const { throw WireError(std::string(what_) + ": a truncated or malformed message"); }

  const Bytes& bytes_;
  const char* what_;
  std::size_t at_ = 0;
};

}  // namespace

Bytes encode(const TargetMessage& m) {
  Writer w;
  w.put(write_arena_json(m.target.arena));
  w.put(m.target.objective);
  w.put(static_cast<std::int32_t>(m.target.settings.robots));
  w.put(static_cast<std::int32_t>(m.target.settings.ticks));
  w.put(static_cast<std::int32_t>(m.target.settings.ticks_per_second));
  w.put(static_cast<std::int32_t>(m.target.settings.physics_substeps));
  w.put(static_cast<std::uint8_t>(m.target.settings.record_trace));
  w.put(static_cast<std::int32_t>(m.target.settings.position_samples));
  w.put(static_cast<std::uint8_t>(m.target.reality_model.has_value()));
  if (m.target.reality_model)
    for (const sim::RealitySpan& span : m.target.reality_model->spans) {
      w.put(span.low);
      w.put(span.high);
    }
  w.put(static_cast<std::int32_t>(m.threads));
  return w.take();
}

TargetMessage decode_target(const Bytes& bytes) {
  Reader r(bytes, "target message");
  const std::string arena_text = r.text();
  ArenaReadResult read = read_arena_json(arena_text);
  if (!read.arena) throw WireError("target message: the arena does not read back: " + read.problems.front().message);
  TargetMessage m;
  m.target.arena = std::move(*read.arena);
  m.target.objective = r.text();
  m.target.settings.robots = r.get<std::int32_t>();
  m.target.settings.ticks = r.get<std::int32_t>();
  m.target.settings.ticks_per_second = r.get<std::int32_t>();
  m.target.settings.physics_substeps = r.get<std::int32_t>();
  m.target.settings.record_trace = r.get<std::uint8_t>() != 0;
  m.target.settings.position_samples = r.get<std::int32_t>();
  if (r.get<std::uint8_t>() != 0) {
    // The sources stay on rank 0: a worker draws from the ranges alone.
    sim::RealityModel model;
    model.spans.resize(sim::kRealityParameters);
    for (sim::RealitySpan& span : model.spans) {
      span.low = r.get<double>();
      span.high = r.get<double>();
    }
    m.target.reality_model = std::move(model);
  }
  m.threads = r.get<std::int32_t>();
  r.end();
  return m;
}

Bytes encode(const Chunk& c) {
  Writer w;
  w.put(c.first);
  w.put(static_cast<std::uint64_t>(c.experiments.size()));
  for (const exec::Experiment& e : c.experiments) {
    w.put(static_cast<std::uint8_t>(e.kind == exec::ControllerKind::Evostick));
    w.put(static_cast<std::uint8_t>(e.in_pseudo_reality));
    w.put(e.seed);
    w.put(e.controller);
  }
  return w.take();
}

Chunk decode_chunk(const Bytes& bytes) {
  Reader r(bytes, "work message");
  Chunk c;
  c.first = r.get<std::uint64_t>();
  c.experiments.resize(r.count(1 + 1 + 8 + 8));
  for (exec::Experiment& e : c.experiments) {
    e.kind = r.get<std::uint8_t>() ? exec::ControllerKind::Evostick : exec::ControllerKind::Pfsm;
    e.in_pseudo_reality = r.get<std::uint8_t>() != 0;
    e.seed = r.get<std::uint64_t>();
    e.controller = r.text();
  }
  r.end();
  return c;
}

namespace {

void put_positions(Writer& w, const std::vector<Vec2>& positions) {
  w.put(static_cast<std::uint64_t>(positions.size()));
  for (const Vec2& p : positions) {
    w.put(p.x());
    w.put(p.y());
  }
}

void get_positions(Reader& r, std::vector<Vec2>& positions) {
  positions.resize(r.count(16));
  for (Vec2& p : positions) {
    p.x() = r.get<double>();
    p.y() = r.get<double>();
  }
}

}  // namespace

Bytes encode(const ChunkOutcomes& c) {
  Writer w;
  w.put(c.first);
  w.put(static_cast<std::uint64_t>(c.outcomes.size()));
  for (const exec::Outcome& o : c.outcomes) {
    w.put(o.score);
    put_positions(w, o.final_positions);
    put_positions(w, o.earlier_positions);
    w.put(static_cast<std::uint64_t>(o.trips.size()));
    for (int t : o.trips) w.put(static_cast<std::int32_t>(t));
    put_positions(w, o.moment_positions);
  }
  return w.take();
}

ChunkOutcomes decode_outcomes(const Bytes& bytes) {
  Reader r(bytes, "result message");
  ChunkOutcomes c;
  c.first = r.get<std::uint64_t>();
  c.outcomes.resize(r.count(8 + 8 + 8 + 8 + 8));
  for (exec::Outcome& o : c.outcomes) {
    o.score = r.get<double>();
    get_positions(r, o.final_positions);
    get_positions(r, o.earlier_positions);
    o.trips.resize(r.count(4));
    for (int& t : o.trips) t = r.get<std::int32_t>();
    get_positions(r, o.moment_positions);
  }
  r.end();
  return c;
}

Bytes encode(const WorkerFailure& f) {
  Writer w;
  w.put(static_cast<std::uint8_t>(f.invalid_argument));
  w.put(f.message);
  return w.take();
}

WorkerFailure decode_failure(const Bytes& bytes) {
  Reader r(bytes, "failure message");
  WorkerFailure f;
  f.invalid_argument = r.get<std::uint8_t>() != 0;
  f.message = r.text();
  r.end();
  return f;
}

}  // namespace sms::cluster
