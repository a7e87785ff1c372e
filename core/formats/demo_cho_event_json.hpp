#pragma once
// One Demonstration-Cho event as a JSON object, and back: shared by the design result and the
// experiment files, which both keep t-curves. Only for the formats' sources.
#include <nlohmann/json.hpp>
#include <string>

#include "core/design/demonstration_cho.hpp"

namespace sms {

nlohmann::ordered_json demo_cho_event_to_json(const design::DemoChoEvent& event);
// False with `error` naming the field below `where` (a JSON pointer) when `e` is no event.
bool demo_cho_event_from_json(const nlohmann::json& e, const std::string& where, design::DemoChoEvent& out, std::string& error);

}  // namespace sms
