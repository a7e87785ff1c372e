#pragma once
// Draws ImGui's triangles with OpenGL 1.x client arrays: what llvmpipe (OSMesa) and any
// desktop context run without a function loader. Honours VtxOffset, so a draw list may hold
// more than 65,535 vertices with ImGui's 16-bit indices (the packaged OpenGL2 backend aborts).
#include <imgui.h>

#include "studio/render/gl_functions.hpp"

namespace sms::render {

unsigned int upload_font_atlas(const GlFunctions& gl, ImFontAtlas& atlas);
void delete_texture(const GlFunctions& gl, unsigned int texture);
void render_draw_data(const GlFunctions& gl, const ImDrawData& data, int width, int height);

}  // namespace sms::render
