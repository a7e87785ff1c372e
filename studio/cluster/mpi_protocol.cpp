#include "studio/cluster/mpi_protocol.hpp"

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
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &found, &status);
    if (found) return status;
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    backoff.pause();
  }
}

Bytes receive(const MPI_Status& probed) {
  int size = 0;
  MPI_Get_count(&probed, MPI_BYTE, &size);
  Bytes bytes(static_cast<std::size_t>(size));
  MPI_Recv(bytes.data(), size, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return bytes;
}

void wait(MPI_Request& request) {
  Backoff backoff;
  for (;;) {
    int done = 0;
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    backoff.pause();
  }
}

void send(const Bytes& bytes, int destination, int tag) {
  MPI_Request request;
  MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, destination, tag, MPI_COMM_WORLD, &request);
  wait(request);
}

}  // namespace sms::cluster::protocol
