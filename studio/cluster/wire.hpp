#pragma once
// The bytes MPI carries between rank 0 and the workers: the simulation target, chunks of
// experiments and their outcomes. Kept apart from MPI so it can be tested without it, and
// exact: a double crosses as its 8 bytes, so a worker's runs equal the thread pool's.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/exec/experiment.hpp"
#include "core/exec/simulation_target.hpp"

namespace sms::cluster {

// Thrown when a message does not decode: a version mismatch between ranks, or a bug.
class WireError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using Bytes = std::vector<char>;

// What a worker needs to build its pool: the target and how many threads to run it on
// (0: one per core the worker may use).
struct TargetMessage {
  exec::SimulationTarget target;
  int threads = 0;
};

struct Chunk {
  std::uint64_t first = 0;  // the index of its first experiment in the batch
  std::vector<exec::Experiment> experiments;
};

struct ChunkOutcomes {
  std::uint64_t first = 0;
  std::vector<exec::Outcome> outcomes;
};

// A worker's answer when it cannot go on: which kind of error, so that rank 0 rethrows what
// the thread pool would have thrown (std::invalid_argument for a bad controller or objective).
struct WorkerFailure {
  bool invalid_argument = false;
  std::string message;
};

Bytes encode(const TargetMessage& message);
Bytes encode(const Chunk& chunk);
Bytes encode(const ChunkOutcomes& outcomes);
Bytes encode(const WorkerFailure& failure);

TargetMessage decode_target(const Bytes& bytes);
Chunk decode_chunk(const Bytes& bytes);
ChunkOutcomes decode_outcomes(const Bytes& bytes);
WorkerFailure decode_failure(const Bytes& bytes);

}  // namespace sms::cluster
