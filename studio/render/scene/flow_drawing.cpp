#include "studio/render/scene/flow_drawing.hpp"

#include <cmath>
#include <limits>

#include "core/arena/arena_queries.hpp"
#include "core/arena/flows.hpp"
#include "core/formats/number_text.hpp"
#include "studio/render/palette.hpp"

namespace sms::render {

namespace {

constexpr ImU32 kFlow = palette::rgb(213, 94, 0);
constexpr ImU32 kHalo = palette::rgb(255, 255, 255, 230);

void arrow(ImDrawList& draw, ImVec2 from, ImVec2 to, float width) {
  const float dx = to.x - from.x, dy = to.y - from.y, length = std::hypot(dx, dy);
  if (length < 1) return;
  const float ux = dx / length, uy = dy / length, head = std::min(length * 0.45f, 4 * width + 6);
  const ImVec2 base(to.x - ux * head, to.y - uy * head);
  const ImVec2 left(base.x - uy * head * 0.55f, base.y + ux * head * 0.55f), right(base.x + uy * head * 0.55f, base.y - ux * head * 0.55f);
  for (const auto& [colour, extra] : {std::pair{kHalo, 3.0f}, std::pair{kFlow, 0.0f}}) {
    draw.AddLine(from, base, colour, width + extra);
    draw.AddTriangleFilled(ImVec2(to.x + ux * extra, to.y + uy * extra), ImVec2(left.x - uy * extra, left.y + ux * extra),
                           ImVec2(right.x + uy * extra, right.y - ux * extra), colour);
  }
}

}  // namespace

std::string flow_rate_text(const Flow& flow) {
  return flow.rate_per_minute ? format_rounded(*flow.rate_per_minute, 2) + " trips a robot a minute" : "as often as they can";
}

void draw_flows(ImDrawList& draw, const Fonts& fonts, const Arena& arena, const std::vector<FlowArrow>& flows, const ViewTransform& view) {
  for (const FlowArrow& f : flows) {
    bool labelled = false;
    for (const Segment& segment : flow_segments(arena, f.flow)) {
      const ImVec2 s = view.to_screen(segment.a), e = view.to_screen(segment.b);
      arrow(draw, s, e, 3.0f);
      if (labelled || f.label.empty()) continue;
      // The label once, beside the first arrow's middle, on a white ground so any floor keeps it legible.
      const ImVec2 size = fonts.small->CalcTextSizeA(fonts.small->FontSize, 1e9f, 0, f.label.c_str());
      const ImVec2 at((s.x + e.x) / 2 + 8, (s.y + e.y) / 2 - size.y / 2);
      draw.AddRectFilled(ImVec2(at.x - 3, at.y - 1), ImVec2(at.x + size.x + 3, at.y + size.y + 1), kHalo, 3.0f);
      draw.AddText(fonts.small, fonts.small->FontSize, at, kFlow, f.label.c_str());
      labelled = true;
    }
  }
}

}  // namespace sms::render
