#include "studio/cluster/mpi_evaluator.hpp"

#include <algorithm>
#include <cstring>
#include <list>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "studio/cluster/mpi_library.hpp"
#include "studio/cluster/mpi_protocol.hpp"

namespace sms::cluster {

namespace {

// Each worker holds three chunks: its threads take runs from all of them, so they stay busy
// while one chunk's outcomes travel back and the next chunk travels out.
constexpr int kChunksInFlight = 3;

// Half a worker's threads per chunk: small enough that the end of a batch is shared among
// the workers, and messages stay cheap next to a run (hundreds of bytes against tens of ms).
std::size_t chunk_size(int threads) { return static_cast<std::size_t>(std::max(1, (threads + 1) / 2)); }

std::string rank_name(int rank) { return "MPI rank " + std::to_string(rank); }

struct Reply {
  int rank = 0, tag = 0;
  Bytes bytes;
};

// The next answer of a worker, waiting at most `timeout` for it. `owing` counts what each
// rank still owes; a silence past the timeout marks the world broken and names them.
Reply next_reply(MpiWorld& world, const std::map<int, int>& owing, std::chrono::milliseconds timeout) {
  const auto status = protocol::probe_until(MPI_ANY_SOURCE, MPI_ANY_TAG, std::chrono::steady_clock::now() + timeout);
  if (!status) {
    world.mark_broken();
    std::string silent;
    for (const auto& [rank, count] : owing)
      if (count > 0) silent += (silent.empty() ? "" : ", ") + rank_name(rank);
    throw std::runtime_error(silent + " did not answer for " + std::to_string(timeout.count() / 1000) +
                             " s (--worker-timeout); the MPI job is ended");
  }
  return {status->MPI_SOURCE, status->MPI_TAG, protocol::receive(*status)};
}

[[noreturn]] void rethrow(WorkerFailure failure, int rank) {
  failure.message = rank_name(rank) + ": " + failure.message;
  if (failure.invalid_argument) throw std::invalid_argument(failure.message);
  throw std::runtime_error(failure.message);
}

struct PendingSend {
  Bytes bytes;
  MPI_Request request = mpi().request_null;
};

}  // namespace

MpiEvaluator::MpiEvaluator(MpiWorld& world, const exec::SimulationTarget& target, int threads_per_worker,
                           std::chrono::milliseconds answer_timeout)
    : world_(world), answer_timeout_(answer_timeout) {
  if (world_.rank() != 0) throw std::logic_error("MpiEvaluator runs on rank 0");
  if (world_.workers() < 1) throw std::invalid_argument("an MPI evaluator needs a worker rank (mpirun -n 2 or more)");
  const Bytes message = encode(TargetMessage{target, threads_per_worker});
  std::map<int, int> owing;
  for (int rank = 1; rank < world_.size(); ++rank) {
    protocol::send(message, rank, protocol::kTarget);
    owing[rank] = 1;
  }
  worker_threads_.assign(static_cast<std::size_t>(world_.workers()), 0);
  std::optional<std::pair<WorkerFailure, int>> refused;
  try {
    for (int answers = 0; answers < world_.workers(); ++answers) {
      const Reply reply = next_reply(world_, owing, answer_timeout_);
      owing[reply.rank] = 0;
      std::int32_t threads = 0;
      if (reply.tag == protocol::kReady && reply.bytes.size() == sizeof threads) {
        std::memcpy(&threads, reply.bytes.data(), sizeof threads);
        worker_threads_[static_cast<std::size_t>(reply.rank - 1)] = std::max(1, static_cast<int>(threads));
      } else if (reply.tag == protocol::kFailed) {
        if (!refused) refused.emplace(decode_failure(reply.bytes), reply.rank);
      } else {
        throw WireError(rank_name(reply.rank) + " answered a target with an unexpected message");
      }
    }
  } catch (const WireError&) {
    world_.mark_broken();
    throw;
  }
  if (refused) {
    for (int rank = 1; rank < world_.size(); ++rank) protocol::send({}, rank, protocol::kRelease);
    rethrow(refused->first, refused->second);
  }
  for (int t : worker_threads_) total_threads_ += t;
}

MpiEvaluator::~MpiEvaluator() {
  if (world_.broken()) return;  // nobody to tell: the world ends with MPI_Abort
  for (int rank = 1; rank < world_.size(); ++rank) protocol::send({}, rank, protocol::kRelease);
}

// Hands out chunks as workers free up and gathers the outcomes. After a failure or a stop
// request no new chunk goes out, but every chunk out is waited for, so the next batch starts
// with no message of this one in flight. Sends do not block: a worker may be sending its
// outcomes to us at the same moment.
std::vector<exec::Outcome> MpiEvaluator::evaluate(const std::vector<exec::Experiment>& batch) {
  try {
    return gather(batch);
  } catch (const WireError&) {
    world_.mark_broken();  // messages of this batch may still be in flight: no clean ending
    throw;
  }
}

std::vector<exec::Outcome> MpiEvaluator::gather(const std::vector<exec::Experiment>& batch) {
  if (stop_requested()) throw exec::Cancelled();
  std::vector<exec::Outcome> results(batch.size());
  if (batch.empty()) return results;
  std::size_t next = 0;
  std::map<int, int> owing;
  std::optional<std::pair<WorkerFailure, int>> failure;
  std::list<PendingSend> sends;  // a list: a request's buffer must not move
  auto hand_out = [&](int rank) {
    if (next >= batch.size() || failure || stop_requested()) return;
    const std::size_t size = chunk_size(worker_threads_[static_cast<std::size_t>(rank - 1)]);
    const std::size_t end = std::min(batch.size(), next + size);
    const Chunk chunk{next, {batch.begin() + static_cast<std::ptrdiff_t>(next), batch.begin() + static_cast<std::ptrdiff_t>(end)}};
    next = end;
    PendingSend& s = sends.emplace_back(PendingSend{encode(chunk)});
    mpi().Isend(s.bytes.data(), static_cast<int>(s.bytes.size()), mpi().byte, rank, protocol::kWork, mpi().comm_world, &s.request);
    ++owing[rank];
    ++traffic_.chunks;
    traffic_.bytes_sent += s.bytes.size();
  };
  auto outstanding = [&] {
    int total = 0;
    for (const auto& [rank, count] : owing) total += count;
    return total;
  };
  for (int round = 0; round < kChunksInFlight; ++round)
    for (int rank = 1; rank < world_.size(); ++rank) hand_out(rank);
  while (outstanding() > 0) {
    const Reply reply = next_reply(world_, owing, answer_timeout_);
    traffic_.bytes_received += reply.bytes.size();
    --owing[reply.rank];
    if (reply.tag == protocol::kOutcomes) {
      ChunkOutcomes done = decode_outcomes(reply.bytes);
      if (done.first + done.outcomes.size() > results.size())
        throw WireError(rank_name(reply.rank) + " returned outcomes outside the batch");
      std::move(done.outcomes.begin(), done.outcomes.end(), results.begin() + static_cast<std::ptrdiff_t>(done.first));
    } else if (reply.tag == protocol::kFailed) {
      if (!failure) failure.emplace(decode_failure(reply.bytes), reply.rank);
    } else {
      throw WireError(rank_name(reply.rank) + " sent an unexpected message during a batch");
    }
    hand_out(reply.rank);
    sends.remove_if([](PendingSend& s) {
      int done = 0;
      mpi().Test(&s.request, &done, MPI_STATUS_IGNORE);
      return done != 0;
    });
  }
  for (PendingSend& s : sends) protocol::wait(s.request);
  if (failure) rethrow(failure->first, failure->second);
  if (stop_requested()) throw exec::Cancelled();
  return results;
}

}  // namespace sms::cluster
