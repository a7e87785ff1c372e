#include "studio/cluster/mpi_world.hpp"

#include <mpi.h>

#include <cstdlib>
#include <stdexcept>

#include "studio/cluster/mpi_library.hpp"
#include "studio/cluster/mpi_protocol.hpp"

namespace sms::cluster {

namespace {
MpiWorld* g_world = nullptr;
}

bool launched_by_mpi() {
  // Open MPI's mpirun, PMIx launchers (Slurm's srun among them) and MPICH's Hydra set these.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

MpiWorld::MpiWorld() {
  int provided = 0;
  if (mpi().Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("MPI did not start (MPI_Init_thread failed)");
  if (provided < MPI_THREAD_SERIALIZED) {
    mpi().Finalize();
    throw std::runtime_error("this MPI library cannot be called from more than the main thread (MPI_THREAD_SERIALIZED)");
  }
  mpi().Comm_rank(mpi().comm_world, &rank_);
  mpi().Comm_size(mpi().comm_world, &size_);
  g_world = this;
}

MpiWorld::~MpiWorld() {
  g_world = nullptr;
  if (broken_) mpi().Abort(mpi().comm_world, 4);  // the studio's exit code for failed runs
  if (rank_ == 0)
    for (int rank = 1; rank < size_; ++rank) protocol::send({}, rank, protocol::kShutdown);
  mpi().Finalize();
}

MpiWorld* active_world() { return g_world; }

std::unique_ptr<MpiWorld> start_world_if_launched() {
  if (!launched_by_mpi()) return nullptr;
  return std::make_unique<MpiWorld>();
}

}  // namespace sms::cluster
