#include "studio/cluster/mpi_library.hpp"

#include <stdexcept>
#include <string>

#include "studio/dynamic_library.hpp"

namespace sms::cluster {

namespace {

void* open_library() {
  // RTLD_GLOBAL: Open MPI's own components, which it loads as plugins, resolve its symbols.
  if (void* handle = dlopen(SMS_MPI_LIBRARY, RTLD_NOW | RTLD_GLOBAL)) return handle;
  throw std::runtime_error(std::string("MPI could not be loaded (") + dlerror() + "; scripts/setup.sh installs Open MPI)");
}

[[noreturn]] void lacks(const char* name) { throw std::runtime_error(std::string("the MPI library ") + SMS_MPI_LIBRARY + " has no " + name); }

template <typename Function>
void find(void* handle, const char* name, Function& out) {
  if (!find_symbol(handle, name, out)) lacks(name);
}

// Open MPI's predefined handles are the addresses of its globals.
template <typename Handle>
void find_handle(void* handle, const char* name, Handle& out) {
  void* address = dlsym(handle, name);
  if (!address) lacks(name);
  out = static_cast<Handle>(address);
}

MpiLibrary load() {
  MpiLibrary lib;
  void* handle = open_library();
  find(handle, "MPI_Init_thread", lib.Init_thread);
  find(handle, "MPI_Finalize", lib.Finalize);
  find(handle, "MPI_Abort", lib.Abort);
  find(handle, "MPI_Comm_rank", lib.Comm_rank);
  find(handle, "MPI_Comm_size", lib.Comm_size);
  find(handle, "MPI_Iprobe", lib.Iprobe);
  find(handle, "MPI_Get_count", lib.Get_count);
  find(handle, "MPI_Recv", lib.Recv);
  find(handle, "MPI_Isend", lib.Isend);
  find(handle, "MPI_Test", lib.Test);
#ifdef OPEN_MPI
  find_handle(handle, "ompi_mpi_comm_world", lib.comm_world);
  find_handle(handle, "ompi_mpi_byte", lib.byte);
  find_handle(handle, "ompi_request_null", lib.request_null);
#else
  // MPICH and its kin define the handles as integer constants: no symbol behind them.
  lib.comm_world = MPI_COMM_WORLD;
  lib.byte = MPI_BYTE;
  lib.request_null = MPI_REQUEST_NULL;
#endif
  return lib;
}

}  // namespace

const MpiLibrary& mpi() { return load_once(load); }

}  // namespace sms::cluster
