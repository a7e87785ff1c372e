#pragma once
// What drawing code receives: an ImGui draw list of the image's size and the studio's fonts.
// The same drawing functions serve the off-screen renderer and the desktop window.
#include <imgui.h>

namespace sms::render {

struct Fonts {
  ImFont* body = nullptr;   // labels, legends (about 16 px)
  ImFont* title = nullptr;  // titles (about 22 px)
  ImFont* small = nullptr;  // robot ids, tick labels (about 13 px)
};

struct Canvas {
  ImDrawList& draw;
  const Fonts& fonts;
  float width = 0, height = 0;
};

}  // namespace sms::render
