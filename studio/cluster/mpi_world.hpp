#pragma once
// The MPI session of a `studio` process started by mpirun: initialised once in main(), ended
// when main() returns. Rank 0 runs the command; the other ranks serve it (mpi_worker.hpp).
#include <memory>

namespace sms::cluster {

// True when this process was started by an MPI launcher (mpirun, srun, ...): only then is
// MPI initialised, so a plain `studio` never touches MPI.
bool launched_by_mpi();

class MpiWorld {
 public:
  // Initialises MPI (MPI_THREAD_SERIALIZED: one thread calls MPI at a time, not always the
  // main one). Throws std::runtime_error when MPI cannot start.
  MpiWorld();
  // On rank 0, tells the workers to end; then finalises MPI.
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  int workers() const { return size_ - 1; }
  // A worker stopped answering: the end is MPI_Abort (which ends every rank) instead of
  // MPI_Finalize (which would wait for the silent rank forever).
  void mark_broken() { broken_ = true; }
  bool broken() const { return broken_; }

 private:
  int rank_ = 0, size_ = 1;
  bool broken_ = false;
};

// The world main() started, or null outside mpirun.
MpiWorld* active_world();
// Starts the world when launched by MPI (and remembers it for active_world()).
std::unique_ptr<MpiWorld> start_world_if_launched();

}  // namespace sms::cluster
