#pragma once
// A PFSM's states and transitions as runs in an arena use them (`studio render-fsm --usage`).
#include <cstdint>

#include "core/arena/arena.hpp"
#include "core/control/pfsm_description.hpp"
#include "core/control/pfsm_usage.hpp"

namespace sms::exec {

// Runs the PFSM on seeds first_seed .. first_seed + runs - 1 (on this thread; the arena's own
// robots and length) and counts where its robots spent their ticks and what fired. Throws
// sim::PlacementError when the robots cannot be placed.
control::PfsmUsage measure_pfsm_usage(const Arena& arena, const control::PfsmDescription& pfsm, int runs, std::uint64_t first_seed);

}  // namespace sms::exec
