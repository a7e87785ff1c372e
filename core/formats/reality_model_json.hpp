#pragma once
// The reality model file (docs/reality.md, formats.md): per parameter, the range a pseudo-reality
// draws it from and where the range comes from. A parameter the file leaves out keeps the
// design model's value in every pseudo-reality.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/sim/reality_model.hpp"

namespace sms {

struct RealityModelRead {
  std::optional<sim::RealityModel> model;
  std::vector<std::string> errors;  // "/parameters/rab_loss/low: a number is expected", ...
};

RealityModelRead read_reality_model_json(std::string_view text);
std::string write_reality_model_json(const sim::RealityModel& model);

// The model an arena names (Arena::reality_model_json), or the studio's when it names none.
sim::RealityModel reality_model_of(const Arena& arena);

// The design model's value of a parameter (what a file that leaves it out keeps).
double design_model_value(sim::RealityParameter p);

}  // namespace sms
