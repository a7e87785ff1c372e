#pragma once
// A demonstrated flow drawn over the arena: an arrow from each area of its first region to the
// nearest area of its second, across the gap between them, labelled (its rate, or the weight a
// reward gives it).
#include <string>
#include <vector>

#include "core/arena/arena.hpp"
#include "studio/render/canvas.hpp"
#include "studio/render/scene/view_transform.hpp"

namespace sms::render {

struct FlowArrow {
  Flow flow;
  std::string label;
};

// "as often as they can", "0.5 trips a robot a minute".
std::string flow_rate_text(const Flow& flow);
void draw_flows(ImDrawList& draw, const Fonts& fonts, const Arena& arena, const std::vector<FlowArrow>& flows, const ViewTransform& view);

}  // namespace sms::render
