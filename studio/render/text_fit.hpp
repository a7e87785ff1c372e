#pragma once
// Titles and captions come from users (arena, demonstration and mission names): one too long
// for the picture is cut at a character boundary and ends in "...", rather than run off the edge.
#include <imgui.h>

#include <string>
#include <vector>

namespace sms::render {

// `text` if it fits in `max_width` pixels at the font's size, else its longest prefix that
// fits with "..." after it (never splitting a UTF-8 character).
std::string fit_text(ImFont* font, const std::string& text, float max_width);

// `text` broken at spaces into lines of at most `max_width` pixels, at most `max_lines` of them
// (the last one cut as fit_text cuts); a word wider than a line is cut the same way.
std::vector<std::string> wrap_text(ImFont* font, const std::string& text, float max_width, int max_lines);

}  // namespace sms::render
