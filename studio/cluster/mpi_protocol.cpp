#include "studio/cluster/mpi_protocol.hpp"
#include "studio/cluster/mpi_library.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

namespace sms::cluster::protocol {

void Backoff::pause() {
  if (spins_ < 64) {
    ++spins_;
    std::this_thread::yield();
    return;
  }
  std::this_thread::sleep_for(sleep_);
  sleep_ = std::min(sleep_ * 2, std::chrono::microseconds(1000));
}

MPI_Status probe(int source, int tag) { return *probe_until(source, tag, std::chrono::steady_clock::time_point::max()); }

std::optional<MPI_Status> probe_until(int source, int tag, std::chrono::steady_clock::time_point deadline) {
  Backoff backoff;
  MPI_Status status;
  for (;;) {
    int found = 0;
    mpi().Iprobe(source, tag, mpi().comm_world, &found, &status);
    if (found) return status;
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    backoff.pause();
  }
}

Bytes receive(const MPI_Status& probed) {
  int size = 0;
  mpi().Get_count(&probed, mpi().byte, &size);
  Bytes bytes(static_cast<std::size_t>(size));
  mpi().Recv(bytes.data(), size, mpi().byte, probed.MPI_SOURCE, probed.MPI_TAG, mpi().comm_world, MPI_STATUS_IGNORE);
  return bytes;
}

void wait(MPI_Request& request) {
  Backoff backoff;
  for (;;) {
    int done = 0;
    mpi().Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    backoff.pause();
  }
}

void send(const Bytes& bytes, int destination, int tag) {
  MPI_Request request;
  mpi().Isend(bytes.data(), static_cast<int>(bytes.size()), mpi().byte, destination, tag, mpi().comm_world, &request);
  wait(request);
}

}  // namespace sms::cluster::protocol
