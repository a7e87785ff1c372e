#include "core/arena/floor_color.hpp"

#include <algorithm>
#include <cctype>
#include <string>

namespace sms {

std::string_view to_string(FloorColor color) {
  switch (color) {
    case FloorColor::Black: return "black";
    case FloorColor::White: return "white";
    case FloorColor::Gray: return "gray";
  }
  return "gray";
}

std::optional<FloorColor> parse_floor_color(std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower == "black") return FloorColor::Black;
  if (lower == "white") return FloorColor::White;
  if (lower == "gray" || lower == "grey") return FloorColor::Gray;
  return std::nullopt;
}

double grey_level(FloorColor color) {
  switch (color) {
    case FloorColor::Black: return 0.0;
    case FloorColor::White: return 1.0;
    case FloorColor::Gray: return 127.0 / 255.0;
  }
  return 127.0 / 255.0;
}

}  // namespace sms
