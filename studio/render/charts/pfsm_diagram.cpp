#include "studio/render/charts/pfsm_diagram.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "studio/render/charts/pfsm_layout.hpp"
#include "studio/render/charts/vec_math.hpp"
#include "studio/render/palette.hpp"

namespace sms::render {

namespace {

using control::Behaviour;
using control::Condition;

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

using namespace vec_math;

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
                     IM_COL32(255, 255, 255, 230), 3.0f);
  centred_text(draw, font, centre, colour, text);
}

// A state's colour: the one a playback gives robots in that state (web/studio.css, state-K).
ImU32 state_colour(int number) { return palette::series(static_cast<std::size_t>(number) % 4); }

// The state's colour mixed into white: `amount` 0 is white, 1 the colour itself.
ImU32 tint(ImU32 colour, double amount) {
  const double t = std::clamp(amount, 0.0, 1.0);
  const auto mix = [t](unsigned channel) { return static_cast<int>(255 + (static_cast<double>(channel) - 255) * t + 0.5); };
  return IM_COL32(mix(colour & 0xff), mix((colour >> 8) & 0xff), mix((colour >> 16) & 0xff), 255);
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

void draw_pfsm_diagram(Canvas& canvas, const control::PfsmDescription& pfsm, const std::string& title, const control::PfsmUsage* usage,
                       const std::vector<int>& state_numbers) {
  ImDrawList& draw = canvas.draw;
  const Fonts& f = canvas.fonts;
  draw.AddRectFilled(ImVec2(0, 0), ImVec2(canvas.width, canvas.height), palette::kBackground);
  const PfsmLayout l = layout_pfsm(f, canvas.width, canvas.height, pfsm, title, usage, state_numbers);
  for (std::size_t k = 0; k < l.title_lines.size(); ++k)
    draw.AddText(f.title, f.title->FontSize, ImVec2(12, l.title_top + static_cast<float>(k) * f.title->FontSize), palette::kText,
                 l.title_lines[k].c_str());
  const float d = l.diamond;
  for (const TransitionLayout& t : l.transitions) {
    draw.AddLine(t.start, t.diamond - unit(t.diamond - t.start) * d, palette::kAxis, t.width);
    arrow(draw, t.diamond + unit(t.end - t.diamond) * d, t.end, palette::kAxis, t.width);
    const ImVec2 rhombus[] = {t.diamond + ImVec2(0, -d), t.diamond + ImVec2(d, 0), t.diamond + ImVec2(0, d), t.diamond + ImVec2(-d, 0)};
    draw.AddConvexPolyFilled(rhombus, 4, IM_COL32(255, 246, 214, 255));
    draw.AddPolyline(rhombus, 4, palette::kLightRim, ImDrawFlags_Closed, 2.0f);
    centred_text(draw, f.body, t.diamond, palette::kText, t.code);
  }
  // Labels over the lines; one standing off its diamond is joined to it.
  for (const TransitionLayout& t : l.transitions) {
    if (t.leader) {
      const ImVec2 towards = unit(t.label_centre - t.diamond);
      draw.AddLine(t.diamond + towards * d, t.label_centre, palette::kTextMuted, 1.0f);
    }
    boxed_text(draw, f.small, t.label_centre, t.note > 0 ? palette::kText : palette::kTextMuted, t.note > 0 ? std::to_string(t.note) : t.label);
  }
  for (std::size_t i = 0; i < l.states.size(); ++i) {
    const StateLayout& s = l.states[i];
    const ImU32 colour = state_colour(s.number);
    const double share = usage ? usage->share(static_cast<int>(i)) : 0.25;
    draw.AddCircleFilled(s.centre, s.radius, tint(colour, usage ? 0.08 + 0.55 * share : 0.22), 64);
    draw.AddCircle(s.centre, s.radius, colour, 64, 3.0f);
    if (i == 0) {
      draw.AddCircle(s.centre, s.radius - 5, colour, 64, 1.5f);
      const float entry = std::min(40.0f, std::max(8.0f, s.centre.x - s.radius - 6));
      arrow(draw, s.centre - ImVec2(s.radius + entry, 0), s.centre - ImVec2(s.radius, 0), palette::kText, 2.0f);
    }
    // The name's lines and the parameter, centred together in the circle.
    const float line = s.name_font->FontSize;
    const float lines = static_cast<float>(s.name.size()) + (s.parameter.empty() ? 0.0f : 0.9f);
    float y = s.centre.y - line * lines / 2 + line / 2;
    for (const std::string& part : s.name) centred_text(draw, s.name_font, ImVec2(s.centre.x, y), palette::kText, part), y += line;
    if (!s.parameter.empty()) centred_text(draw, f.small, ImVec2(s.centre.x, y - line * 0.1f), palette::kText, s.parameter);
    const ImVec2 header((s.header_box.min.x + s.header_box.max.x) / 2, (s.header_box.min.y + s.header_box.max.y) / 2);
    draw.AddCircleFilled(ImVec2(s.header_box.min.x - 5, header.y), 4.5f, colour, 16);
    boxed_text(draw, f.small, header, palette::kText, s.header);
  }
  const float line = f.small->FontSize + 2;
  for (std::size_t k = 0; k < l.footer_lines.size(); ++k)
    draw.AddText(f.small, f.small->FontSize, ImVec2(12, l.footer_top + static_cast<float>(k) * line), palette::kTextMuted, l.footer_lines[k].c_str());
}

}  // namespace sms::render
