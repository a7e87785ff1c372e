#pragma once
// A design's result as JSON (docs/formats.md): what `studio design -o` writes.
#include <cstdint>
#include <string>

#include "core/design/objective_design.hpp"

namespace sms {

struct DesignContext {
  std::string arena;      // the arena's mission name
  std::string objective;  // the objective designed for
  std::uint64_t seed = 0;
  double seconds = 0;  // wall time of the design
};

std::string write_design_json(const design::DesignResult& result, const DesignContext& context);

}  // namespace sms
