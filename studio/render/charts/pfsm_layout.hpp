#pragma once
// Where everything of a PFSM picture goes, worked out before anything is drawn: the title and
// key wrapped to the width, the states on an ellipse with their names inside their circles,
// each transition's diamond, and each label beside its diamond where it covers nothing else, or
// else as a numbered note under the picture. Pure geometry, so tests can check that nothing is
// cut off and that no label sits on another at any size.
#include <string>
#include <vector>

#include <imgui.h>

#include "core/control/pfsm_description.hpp"
#include "core/control/pfsm_usage.hpp"
#include "studio/render/canvas.hpp"

namespace sms::render {

struct LayoutBox {
  ImVec2 min, max;
  bool overlaps(const LayoutBox& o) const { return min.x < o.max.x && o.min.x < max.x && min.y < o.max.y && o.min.y < max.y; }
  bool inside(ImVec2 lo, ImVec2 hi) const { return min.x >= lo.x && min.y >= lo.y && max.x <= hi.x && max.y <= hi.y; }
};

struct StateLayout {
  ImVec2 centre;
  float radius = 0;
  int number = 0;             // the state's number in the PFSM as run (a simplified PFSM keeps the original's)
  std::vector<std::string> name;        // "exploration"; "anti-" "phototaxis" where one line would not fit
  std::string parameter, header;        // "rwm 50", "S2: 55.1% of robot-ticks"
  ImFont* name_font = nullptr;          // the body font, or the small one where the name would not fit
  LayoutBox header_box;
};

struct TransitionLayout {
  std::size_t from = 0, to = 0, index = 0;  // state indices in the picture, the transition's index in its state
  ImVec2 start, diamond, end;
  float width = 2;  // the line's width (by firings, with usage)
  std::string code;                         // "B", "IN"
  std::string label;                        // "p 0.5, 3.2 per run"
  ImVec2 label_centre;
  LayoutBox label_box;
  bool leader = false;  // the label stands off its diamond: a thin line joins them
  int note = 0;         // > 0: no free place beside the diamond; the label is note `note` under the picture
};

struct PfsmLayout {
  float width = 0, height = 0;
  std::vector<std::string> title_lines;
  float title_top = 8;
  float diamond = 14;  // the diamonds' half-diagonal
  std::vector<StateLayout> states;
  std::vector<TransitionLayout> transitions;
  std::vector<std::string> footer_lines;  // notes, the usage line and the key, wrapped
  float footer_top = 0;
};

// `state_numbers`: each state's number as runs name it (empty: 0, 1, ...).
PfsmLayout layout_pfsm(const Fonts& fonts, float width, float height, const control::PfsmDescription& pfsm, const std::string& title,
                       const control::PfsmUsage* usage, const std::vector<int>& state_numbers);

}  // namespace sms::render
