#pragma once
// The reward map: the arena with H(p) over its floor in a diverging colour
// map centred on 0, the patches outlined on top, a demonstration's robots, a colour bar in
// reward units and the weights summed per feature group.
#include <string>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/design/demonstration_cho.hpp"
#include "core/design/reward_map.hpp"
#include "studio/render/canvas.hpp"
#include "studio/render/scene/flow_drawing.hpp"
#include "studio/render/scene/view_transform.hpp"

namespace sms::render {

struct RewardPicture {
  std::string caption;
  design::RewardMap map;
  std::vector<design::WeightGroup> groups;
  std::vector<RobotPose> robots;  // the demonstration shown
  std::vector<FlowArrow> flows;   // each demonstrated flow route, labelled with its learned weight
};

void draw_reward_picture(Canvas& canvas, const Arena& arena, const RewardPicture& picture);
// The map's cells, the patch and obstacle outlines and the demonstration's robots over an arena
// already drawn with `view` (the desktop's arena canvas).
void draw_reward_overlay(ImDrawList& draw, const Fonts& fonts, const Arena& arena, const RewardPicture& picture, const ViewTransform& view);

// The picture of the reward a Demonstration-Cho design had learned after `iteration` of its
// events, over demonstration `demo` (from 1) and the demonstrations of its moment, captioned
// "`who` reward after iteration I[, at 120 s] (t = ..)";
// without a map when no demonstration places robots, with each flow's weight on its arrow.
// Throws std::invalid_argument as design::margin_after and design::reward_map do, and for a
// demonstration the arena does not have.
RewardPicture reward_picture(const Arena& arena, design::FeatureKind kind, const std::vector<design::DemoChoEvent>& events,
                             std::size_t iteration, int demo, const std::string& who, double cell = 0.02);

}  // namespace sms::render
