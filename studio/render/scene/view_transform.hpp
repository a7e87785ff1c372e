#pragma once
// Metres (y up, the arena's frame) to pixels (y down), to scale.
#include <imgui.h>

#include "core/geometry/vec2.hpp"

namespace sms::render {

struct ViewTransform {
  float pixels_per_metre = 100;
  ImVec2 origin{0, 0};  // the pixel of the world's (0, 0)

  ImVec2 to_screen(const Vec2& p) const {
    return {origin.x + pixels_per_metre * static_cast<float>(p.x()), origin.y - pixels_per_metre * static_cast<float>(p.y())};
  }
  float length(double metres) const { return pixels_per_metre * static_cast<float>(metres); }

  // The largest scale that shows the world box [-half_x, half_x] x [-half_y, half_y] inside the
  // pixel box [min, max], centred.
  static ViewTransform fit(double half_x, double half_y, ImVec2 min, ImVec2 max) {
    const float w = max.x - min.x, h = max.y - min.y;
    const float scale = std::min(w / static_cast<float>(2 * half_x), h / static_cast<float>(2 * half_y));
    return {scale, ImVec2((min.x + max.x) / 2, (min.y + max.y) / 2)};
  }
};

}  // namespace sms::render
