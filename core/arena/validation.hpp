#pragma once
#include "core/arena/arena.hpp"
#include "core/arena/problem.hpp"

namespace sms {

// Every problem of the arena at once, each with the JSON pointer of the field it concerns.
// Errors make the arena unusable for a run; warnings are worth a look.
Problems validate(const Arena& arena);

}  // namespace sms
