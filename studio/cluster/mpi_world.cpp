#include "studio/cluster/mpi_world.hpp"

#include <mpi.h>

#include <cstdlib>
#include <stdexcept>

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
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("MPI did not start (MPI_Init_thread failed)");
  if (provided < MPI_THREAD_SERIALIZED) {
    MPI_Finalize();
    throw std::runtime_error("this MPI library cannot be called from more than the main thread (MPI_THREAD_SERIALIZED)");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  g_world = this;
}

MpiWorld::~MpiWorld() {
  g_world = nullptr;
  if (broken_) MPI_Abort(MPI_COMM_WORLD, 4);  // the studio's exit code for failed runs
  if (rank_ == 0)
    for (int rank = 1; rank < size_; ++rank) protocol::send({}, rank, protocol::kShutdown);
  MPI_Finalize();
}

MpiWorld* active_world() { return g_world; }

std::unique_ptr<MpiWorld> start_world_if_launched() {
  if (!launched_by_mpi()) return nullptr;
  return std::make_unique<MpiWorld>();
}

}  // namespace sms::cluster
