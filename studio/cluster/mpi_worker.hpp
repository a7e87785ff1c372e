#pragma once
// What the ranks other than 0 do: wait for a target, build a thread pool for it (the arena
// compiled once per thread), run the chunks rank 0 sends and send back their outcomes, until
// rank 0 says it is done. The command line of a worker rank is not read.
#include "studio/cluster/mpi_world.hpp"

namespace sms::cluster {

// Returns the process's exit code.
int run_worker(MpiWorld& world);

// The cores this process may run on (mpirun may bind a rank to one core).
int usable_cores();

}  // namespace sms::cluster
