#pragma once
// The MPI library, loaded (dlopen) when mpirun started this process rather than linked: Open
// MPI brings hwloc, libevent, PMIx and udev, whose loading every other start of `studio` would
// pay (docs/benchmarks.md, "Start-up"). Internal to studio/cluster.
#include <mpi.h>

namespace sms::cluster {

struct MpiLibrary {
  decltype(&MPI_Init_thread) Init_thread = nullptr;
  decltype(&MPI_Finalize) Finalize = nullptr;
  decltype(&MPI_Abort) Abort = nullptr;
  decltype(&MPI_Comm_rank) Comm_rank = nullptr;
  decltype(&MPI_Comm_size) Comm_size = nullptr;
  decltype(&MPI_Iprobe) Iprobe = nullptr;
  decltype(&MPI_Get_count) Get_count = nullptr;
  decltype(&MPI_Recv) Recv = nullptr;
  decltype(&MPI_Isend) Isend = nullptr;
  decltype(&MPI_Test) Test = nullptr;
  // MPI_COMM_WORLD, MPI_BYTE and MPI_REQUEST_NULL: Open MPI's are addresses of its globals.
  MPI_Comm comm_world{};
  MPI_Datatype byte{};
  MPI_Request request_null{};
};

// Loaded once, on the first call, and kept; throws std::runtime_error saying what could not be
// loaded (the library, or a name it lacks).
const MpiLibrary& mpi();

}  // namespace sms::cluster
