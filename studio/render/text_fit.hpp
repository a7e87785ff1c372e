#pragma once
// Titles and captions come from users (arena, demonstration and mission names): one too long
// for the picture is cut at a character boundary and ends in "...", rather than run off the edge.
#include <imgui.h>

#include <string>

namespace sms::render {

// `text` if it fits in `max_width` pixels at the font's size, else its longest prefix that
// fits with "..." after it (never splitting a UTF-8 character).
std::string fit_text(ImFont* font, const std::string& text, float max_width);

}  // namespace sms::render
