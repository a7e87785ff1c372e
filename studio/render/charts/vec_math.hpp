#pragma once
// ImGui 1.86's ImVec2 has no arithmetic: the few operations the diagrams need.
#include <cmath>

#include <imgui.h>

namespace sms::render::vec_math {

inline ImVec2 operator+(ImVec2 a, ImVec2 b) { return {a.x + b.x, a.y + b.y}; }
inline ImVec2 operator-(ImVec2 a, ImVec2 b) { return {a.x - b.x, a.y - b.y}; }
inline ImVec2 operator*(ImVec2 a, float s) { return {a.x * s, a.y * s}; }
inline float length(ImVec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
// The direction of a; (1, 0) for the zero vector.
inline ImVec2 unit(ImVec2 a) {
  const float l = length(a);
  return l > 0 ? a * (1.0f / l) : ImVec2(1, 0);
}

}  // namespace sms::render::vec_math
