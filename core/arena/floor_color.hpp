#pragma once
#include <optional>
#include <string_view>

namespace sms {

enum class FloorColor { Black, White, Gray };

std::string_view to_string(FloorColor color);
// Accepts "black", "white", "gray" and "grey" (any case).
std::optional<FloorColor> parse_floor_color(std::string_view text);
// The grey level a ground sensor reads: black 0, grey 127/255, white 1.
double grey_level(FloorColor color);

}  // namespace sms
