#pragma once
// The messages between rank 0 and its workers (MPI tags) and the waits both sides use.
// Internal to studio/cluster.
#include <mpi.h>

#include <chrono>
#include <optional>

#include "studio/cluster/wire.hpp"

namespace sms::cluster::protocol {

// rank 0 -> worker
inline constexpr int kTarget = 1;    // TargetMessage: build a pool for it, answer kReady or kFailed
inline constexpr int kWork = 2;      // Chunk: run it, answer kOutcomes or kFailed
inline constexpr int kRelease = 3;   // empty: drop the pool
inline constexpr int kShutdown = 4;  // empty: leave the worker loop
// worker -> rank 0
inline constexpr int kReady = 11;    // int32: the worker's thread count
inline constexpr int kOutcomes = 12; // ChunkOutcomes
inline constexpr int kFailed = 13;   // WorkerFailure

// Open MPI's blocking calls spin a core while they wait; on a machine where the workers'
// threads need every core, the waiting rank must sleep instead. These poll with a short
// backoff (1 ms at most: a run takes tens of milliseconds).
class Backoff {
 public:
  void pause();  // yields at first, then sleeps 20 us doubling up to 1 ms
  void reset() { *this = Backoff{}; }

 private:
  int spins_ = 0;
  std::chrono::microseconds sleep_{20};
};

MPI_Status probe(int source, int tag);
// The same with a deadline: nullopt when nothing came by then.
std::optional<MPI_Status> probe_until(int source, int tag, std::chrono::steady_clock::time_point deadline);
Bytes receive(const MPI_Status& probed);
void wait(MPI_Request& request);
void send(const Bytes& bytes, int destination, int tag);  // waits until the buffer is free

}  // namespace sms::cluster::protocol
