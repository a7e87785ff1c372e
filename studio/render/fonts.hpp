#pragma once
// The studio's fonts in an ImGui atlas: DejaVu Sans at 16, 13 and 22 px (Debian's
// fonts-dejavu-core), or ImGui's own bitmap font when it is not installed. The first one
// added, the body font, is ImGui's default for widgets.
#include "studio/render/canvas.hpp"

namespace sms::render {

Fonts load_fonts(ImGuiIO& io);

}  // namespace sms::render
