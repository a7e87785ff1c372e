#pragma once
// Libraries opened with dlopen when they are first needed rather than linked (OSMesa for the
// first picture, MPI under mpirun): what their loaders share.
#include <dlfcn.h>

#include <mutex>
#include <optional>

namespace sms {

// dlsym's address as a typed function pointer; false when the library has no such symbol.
template <typename Function>
bool find_symbol(void* handle, const char* name, Function& out) {
  void* address = dlsym(handle, name);
  if (!address) return false;
  out = reinterpret_cast<Function>(address);
  return true;
}

// What `load` returns, made on the first call and kept for the process. Not a function-local
// static initialised by load(): a load that failed must throw on every call, not only the first.
template <typename Library>
const Library& load_once(Library (*load)()) {
  static std::mutex mutex;
  static std::optional<Library> loaded;
  const std::lock_guard lock(mutex);
  if (!loaded) loaded = load();
  return *loaded;
}

}  // namespace sms
