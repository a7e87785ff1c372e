#pragma once
// The reward map (issue 21, view 1): the arena with H(p) over its floor in a diverging colour
// map centred on 0, the patches outlined on top, a demonstration's robots, a colour bar in
// reward units and the weights summed per feature group.
#include <string>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/design/reward_map.hpp"
#include "studio/render/canvas.hpp"

namespace sms::render {

struct RewardPicture {
  std::string caption;
  design::RewardMap map;
  std::vector<design::WeightGroup> groups;
  std::vector<RobotPose> robots;  // the demonstration shown
};

void draw_reward_picture(Canvas& canvas, const Arena& arena, const RewardPicture& picture);

}  // namespace sms::render
