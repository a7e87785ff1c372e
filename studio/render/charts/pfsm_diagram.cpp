#include "studio/render/charts/pfsm_diagram.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "studio/render/palette.hpp"
#include "studio/render/text_fit.hpp"

namespace sms::render {

namespace {

using control::Behaviour;
using control::Condition;

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

ImVec2 operator+(ImVec2 a, ImVec2 b) { return {a.x + b.x, a.y + b.y}; }
ImVec2 operator-(ImVec2 a, ImVec2 b) { return {a.x - b.x, a.y - b.y}; }
ImVec2 operator*(ImVec2 a, float s) { return {a.x * s, a.y * s}; }
float length(ImVec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
ImVec2 unit(ImVec2 a) {
  const float l = length(a);
  return l > 0 ? a * (1.0f / l) : ImVec2(1, 0);
}

void arrow(ImDrawList& draw, ImVec2 from, ImVec2 to, ImU32 colour, float thickness) {
  const ImVec2 d = unit(to - from), n(-d.y, d.x);
  const float head = 10;
  draw.AddLine(from, to - d * (head * 0.8f), colour, thickness);
  draw.AddTriangleFilled(to, to - d * head + n * (head * 0.45f), to - d * head - n * (head * 0.45f), colour);
}

void centred_text(ImDrawList& draw, ImFont* font, ImVec2 centre, ImU32 colour, const std::string& text) {
  const ImVec2 size = font->CalcTextSizeA(font->FontSize, 1e9f, 0, text.c_str());
  draw.AddText(font, font->FontSize, ImVec2(centre.x - size.x / 2, centre.y - size.y / 2), colour, text.c_str());
}

// A label over whatever lines pass behind it.
void boxed_text(ImDrawList& draw, ImFont* font, ImVec2 centre, ImU32 colour, const std::string& text) {
  const ImVec2 size = font->CalcTextSizeA(font->FontSize, 1e9f, 0, text.c_str());
  draw.AddRectFilled(ImVec2(centre.x - size.x / 2 - 3, centre.y - size.y / 2 - 1), ImVec2(centre.x + size.x / 2 + 3, centre.y + size.y / 2 + 1),
                     IM_COL32(255, 255, 255, 220), 3.0f);
  centred_text(draw, font, centre, colour, text);
}

// Where transition labels go: beside their diamond, at the first of the places touching it
// that covers no diamond, no state and no label placed before (else beside it on its side).
class LabelPlacer {
 public:
  struct Box {
    ImVec2 min, max;
    bool overlaps(const Box& o) const { return min.x < o.max.x && o.min.x < max.x && min.y < o.max.y && o.min.y < max.y; }
  };
  LabelPlacer(ImVec2 canvas_min, ImVec2 canvas_max) : min_(canvas_min), max_(canvas_max) {}
  void block(const Box& box) { taken_.push_back(box); }
  // The centre of a label of `size` beside a diamond of half-diagonal `diamond` at `at`,
  // preferring the side `side` points to.
  ImVec2 place(ImVec2 at, float diamond, ImVec2 side, ImVec2 size) {
    const float gap = 6;
    // Towards `side` (or away), the label's near edge or corner at the diamond.
    const auto beside = [&](ImVec2 s) { return at + s * (diamond + gap) + ImVec2(s.x * size.x / 2, s.y * size.y / 2); };
    // Only places touching the diamond: a label further off would seem another's.
    const ImVec2 candidates[] = {beside(side),                                 at + ImVec2(diamond + gap + size.x / 2, 0),
                                 at - ImVec2(diamond + gap + size.x / 2, 0),   beside(side * -1.0f),
                                 at + ImVec2(0, -(diamond + gap + size.y / 2)), at + ImVec2(0, diamond + gap + size.y / 2)};
    for (const ImVec2& c : candidates) {
      const Box box = around(c, size);
      const bool inside = box.min.x >= min_.x && box.min.y >= min_.y && box.max.x <= max_.x && box.max.y <= max_.y;
      if (inside && std::none_of(taken_.begin(), taken_.end(), [&](const Box& t) { return t.overlaps(box); })) return take(c, size);
    }
    return take(candidates[0], size);
  }
  static Box around(ImVec2 centre, ImVec2 size) { return {centre - size * 0.5f - ImVec2(3, 1), centre + size * 0.5f + ImVec2(3, 1)}; }

 private:
  ImVec2 take(ImVec2 centre, ImVec2 size) {
    taken_.push_back(around(centre, size));
    return centre;
  }
  ImVec2 min_, max_;
  std::vector<Box> taken_;
};

std::string condition_code(Condition c) {
  switch (c) {
    case Condition::BlackFloor: return "B";
    case Condition::GreyFloor: return "G";
    case Condition::WhiteFloor: return "W";
    case Condition::NeighbourCount: return "N";
    case Condition::InvertedNeighbourCount: return "IN";
    case Condition::FixedProbability: return "P";
  }
  return "?";
}

std::string one_decimal(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

std::string percent(double share) { return one_decimal(100 * share) + "%"; }

// A state's fill by its share of the robot-ticks: from near white (never) to a strong blue (all).
ImU32 usage_fill(double share) {
  const double t = std::clamp(share, 0.0, 1.0);
  const auto mix = [t](int from, int to) { return static_cast<int>(from + (to - from) * t + 0.5); };
  return IM_COL32(mix(246, 96), mix(249, 158), mix(252, 222), 255);
}

double most_firings_per_run(const control::PfsmDescription& pfsm, const control::PfsmUsage& usage) {
  double most = 0;
  for (std::size_t s = 0; s < pfsm.states.size() && s < usage.firings.size(); ++s)
    for (std::size_t k = 0; k < pfsm.states[s].transitions.size() && k < usage.firings[s].size(); ++k)
      most = std::max(most, usage.firings_per_run(static_cast<int>(s), static_cast<int>(k)));
  return most;
}

// States on a circle (one state in the middle), the first at the left, clockwise.
std::vector<ImVec2> state_positions(std::size_t n, ImVec2 centre, float radius) {
  if (n == 1) return {centre};
  std::vector<ImVec2> out;
  for (std::size_t k = 0; k < n; ++k) {
    const float a = 3.14159265f * (1.0f + 2.0f * static_cast<float>(k) / static_cast<float>(n));
    out.push_back(ImVec2(centre.x + radius * std::cos(a), centre.y - radius * std::sin(a)));
  }
  return out;
}

}  // namespace

std::string behaviour_name(Behaviour b) {
  switch (b) {
    case Behaviour::Exploration: return "exploration";
    case Behaviour::Stop: return "stop";
    case Behaviour::Phototaxis: return "phototaxis";
    case Behaviour::AntiPhototaxis: return "anti-phototaxis";
    case Behaviour::Attraction: return "attraction";
    case Behaviour::Repulsion: return "repulsion";
  }
  return "?";
}

std::string behaviour_parameter(const control::StateDescription& s) {
  if (!s.parameter) return "";
  switch (s.behaviour) {
    case Behaviour::Exploration: return "rwm " + number(*s.parameter);
    case Behaviour::Attraction: return "att " + number(*s.parameter);
    case Behaviour::Repulsion: return "rep " + number(*s.parameter);
    default: return number(*s.parameter);
  }
}

std::string condition_name(Condition c) {
  switch (c) {
    case Condition::BlackFloor: return "black floor";
    case Condition::GreyFloor: return "gray floor";
    case Condition::WhiteFloor: return "white floor";
    case Condition::NeighbourCount: return "neighbour count";
    case Condition::InvertedNeighbourCount: return "inverted neighbour count";
    case Condition::FixedProbability: return "fixed probability";
  }
  return "?";
}

std::string condition_parameters(const control::TransitionDescription& t) {
  if (control::uses_neighbour_count(t.condition)) return "xi " + number(t.p) + (t.w ? ", eta " + number(*t.w) : "");
  return "p " + number(t.p);
}

void draw_pfsm_diagram(Canvas& canvas, const control::PfsmDescription& pfsm, const std::string& title, const control::PfsmUsage* usage) {
  ImDrawList& draw = canvas.draw;
  const Fonts& f = canvas.fonts;
  draw.AddRectFilled(ImVec2(0, 0), ImVec2(canvas.width, canvas.height), palette::kBackground);
  draw.AddText(f.title, f.title->FontSize, ImVec2(12, 8), palette::kText, fit_text(f.title, title, canvas.width - 24).c_str());
  const std::size_t n = pfsm.states.size();
  if (n == 0) return;
  const float top = f.title->FontSize + 20;
  const ImVec2 centre(canvas.width / 2, (top + canvas.height) / 2);
  const float span = std::min(canvas.width, canvas.height - top);
  const float state_radius = std::clamp(span * 0.11f, 28.0f, 80.0f);
  const std::vector<ImVec2> at = state_positions(n, centre, n == 2 ? span * 0.30f : span * 0.33f);

  // Transitions first, under the states. Arrows between the same two states are spread
  // sideways, and each direction bends to its own right, so A->B and B->A never overlap.
  std::map<std::pair<std::size_t, std::size_t>, int> drawn;
  struct Label {
    ImVec2 diamond, side;
    std::string text;
  };
  std::vector<Label> labels;
  const float diamond = std::clamp(state_radius * 0.42f, 13.0f, 24.0f);
  const double most_firings = usage ? most_firings_per_run(pfsm, *usage) : 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& transitions = pfsm.states[i].transitions;
    for (std::size_t ti = 0; ti < transitions.size(); ++ti) {
      const control::TransitionDescription& t = transitions[ti];
      const auto d = static_cast<std::size_t>(control::destination_state(static_cast<int>(i), t.destination_index));
      if (d >= n) continue;
      const ImVec2 dir = unit(at[d] - at[i]), side(dir.y, -dir.x);
      const int k = drawn[{i, d}]++;
      const float offset = diamond * 1.2f + static_cast<float>(k) * diamond * 2.6f;
      // A little before the middle, so the diamonds of crossing diagonals do not meet.
      const ImVec2 mid = at[i] + (at[d] - at[i]) * 0.42f + side * offset;
      const ImVec2 start = at[i] + unit(mid - at[i]) * state_radius;
      const ImVec2 end = at[d] + unit(mid - at[d]) * state_radius;
      const ImU32 colour = palette::kAxis;
      // With usage, from 1 px (never fired) to 8 px (the most fired).
      const double fired = usage ? usage->firings_per_run(static_cast<int>(i), static_cast<int>(ti)) : 0;
      const float width = usage ? 1.0f + (most_firings > 0 ? 7.0f * static_cast<float>(fired / most_firings) : 0.0f) : 2.0f;
      draw.AddLine(start, mid - unit(mid - start) * diamond, colour, width);
      arrow(draw, mid + unit(end - mid) * diamond, end, colour, width);
      const ImVec2 rhombus[] = {mid + ImVec2(0, -diamond), mid + ImVec2(diamond, 0), mid + ImVec2(0, diamond), mid + ImVec2(-diamond, 0)};
      draw.AddConvexPolyFilled(rhombus, 4, IM_COL32(255, 246, 214, 255));
      draw.AddPolyline(rhombus, 4, palette::kLightRim, ImDrawFlags_Closed, 2.0f);
      centred_text(draw, f.body, mid, palette::kText, condition_code(t.condition));
      labels.push_back({mid, side, condition_parameters(t) + (usage ? ", " + one_decimal(fired) + " per run" : "")});
    }
  }
  // Once every diamond is known, so that no label is put over one; drawn over the lines.
  LabelPlacer placer(ImVec2(4, top), ImVec2(canvas.width - 4, canvas.height - (usage ? 2 : 1) * f.small->FontSize - 14));
  for (const Label& l : labels) placer.block({l.diamond - ImVec2(diamond, diamond), l.diamond + ImVec2(diamond, diamond)});
  for (const ImVec2& c : at) placer.block({c - ImVec2(state_radius, state_radius + 18), c + ImVec2(state_radius, state_radius)});
  for (const Label& l : labels) {
    const ImVec2 size = f.small->CalcTextSizeA(f.small->FontSize, 1e9f, 0, l.text.c_str());
    boxed_text(draw, f.small, placer.place(l.diamond, diamond, l.side, size), palette::kTextMuted, l.text);
  }

  for (std::size_t i = 0; i < n; ++i) {
    const control::StateDescription& s = pfsm.states[i];
    draw.AddCircleFilled(at[i], state_radius, usage ? usage_fill(usage->share(static_cast<int>(i))) : IM_COL32(222, 235, 250, 255), 64);
    draw.AddCircle(at[i], state_radius, palette::series(0), 64, 2.5f);
    if (i == 0) {
      draw.AddCircle(at[i], state_radius - 5, palette::series(0), 64, 1.5f);
      arrow(draw, at[i] - ImVec2(state_radius + 40, 0), at[i] - ImVec2(state_radius, 0), palette::kText, 2.0f);
    }
    const std::string parameter = behaviour_parameter(s);
    const float line = f.body->FontSize;
    centred_text(draw, f.body, at[i] - ImVec2(0, parameter.empty() ? 0 : line * 0.55f), palette::kText, behaviour_name(s.behaviour));
    if (!parameter.empty()) centred_text(draw, f.small, at[i] + ImVec2(0, line * 0.6f), palette::kTextMuted, parameter);
    centred_text(draw, f.small, at[i] - ImVec2(0, state_radius + 10), palette::kTextMuted,
                 "S" + std::to_string(i) + (usage ? ": " + percent(usage->share(static_cast<int>(i))) + " of robot-ticks" : ""));
  }

  // The key to the diamonds' letters.
  const std::string key = "B black floor   G gray floor   W white floor   N neighbour count   IN inverted   P fixed probability";
  if (usage) {
    const std::string how = "fill: the state's share of the robot-ticks; width: the transition's firings (summed over the swarm, per run; " +
                            std::to_string(usage->runs) + " runs)";
    draw.AddText(f.small, f.small->FontSize, ImVec2(12, canvas.height - 2 * f.small->FontSize - 12), palette::kTextMuted,
                 fit_text(f.small, how, canvas.width - 24).c_str());
  }
  draw.AddText(f.small, f.small->FontSize, ImVec2(12, canvas.height - f.small->FontSize - 8), palette::kTextMuted, key.c_str());
}

}  // namespace sms::render
