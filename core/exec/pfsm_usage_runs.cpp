#include "core/exec/pfsm_usage_runs.hpp"

#include "core/control/pfsm.hpp"
#include "core/sim/compiled_arena.hpp"
#include "core/sim/run.hpp"

namespace sms::exec {

control::PfsmUsage measure_pfsm_usage(const Arena& arena, const control::PfsmDescription& pfsm, int runs, std::uint64_t first_seed) {
  const sim::CompiledArena compiled(arena);
  const control::PfsmFactory controllers(pfsm);
  const sim::RunSettings settings = sim::settings_for(arena);
  control::PfsmUsage usage(pfsm);
  for (int k = 0; k < runs; ++k) sim::run(compiled, controllers, nullptr, first_seed + static_cast<std::uint64_t>(k), settings, &usage);
  return usage;
}

}  // namespace sms::exec
