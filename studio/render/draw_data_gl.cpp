#include "studio/render/draw_data_gl.hpp"

#include <cstddef>
#include <cstdint>

namespace sms::render {

unsigned int upload_font_atlas(const GlFunctions& gl, ImFontAtlas& atlas) {
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  atlas.GetTexDataAsRGBA32(&pixels, &width, &height);
  GLuint texture = 0;
  gl.GenTextures(1, &texture);
  gl.BindTexture(GL_TEXTURE_2D, texture);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  atlas.SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture)));
  return texture;
}

void delete_texture(const GlFunctions& gl, unsigned int texture) {
  const GLuint t = texture;
  gl.DeleteTextures(1, &t);
}

void render_draw_data(const GlFunctions& gl, const ImDrawData& data, int width, int height) {
  gl.Viewport(0, 0, width, height);
  gl.ClearColor(1, 1, 1, 1);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.Disable(GL_CULL_FACE);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_LIGHTING);
  gl.Enable(GL_SCISSOR_TEST);
  gl.Enable(GL_TEXTURE_2D);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  // ImGui's y grows downwards: its top edge maps to the top of the window.
  gl.Ortho(data.DisplayPos.x, data.DisplayPos.x + data.DisplaySize.x, data.DisplayPos.y + data.DisplaySize.y, data.DisplayPos.y, -1, 1);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();

  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList* list = data.CmdLists[n];
    const ImDrawVert* vertices = list->VtxBuffer.Data;
    const ImDrawIdx* indices = list->IdxBuffer.Data;
    for (const ImDrawCmd& cmd : list->CmdBuffer) {
      if (cmd.UserCallback) {
        cmd.UserCallback(list, &cmd);
        continue;
      }
      const ImVec4 clip = cmd.ClipRect;
      const float x0 = clip.x - data.DisplayPos.x, y0 = clip.y - data.DisplayPos.y;
      const float x1 = clip.z - data.DisplayPos.x, y1 = clip.w - data.DisplayPos.y;
      if (x1 <= x0 || y1 <= y0) continue;
      // The scissor box is in window coordinates with y up, whatever the projection says.
      gl.Scissor(static_cast<GLint>(x0), static_cast<GLint>(static_cast<float>(height) - y1), static_cast<GLsizei>(x1 - x0),
                static_cast<GLsizei>(y1 - y0));
      const ImDrawVert* base = vertices + cmd.VtxOffset;
      const auto* bytes = reinterpret_cast<const std::uint8_t*>(base);
      gl.VertexPointer(2, GL_FLOAT, sizeof(ImDrawVert), bytes + offsetof(ImDrawVert, pos));
      gl.TexCoordPointer(2, GL_FLOAT, sizeof(ImDrawVert), bytes + offsetof(ImDrawVert, uv));
      gl.ColorPointer(4, GL_UNSIGNED_BYTE, sizeof(ImDrawVert), bytes + offsetof(ImDrawVert, col));
      gl.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<std::intptr_t>(cmd.GetTexID())));
      gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(cmd.ElemCount), sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT,
                     indices + cmd.IdxOffset);
    }
  }
  gl.Disable(GL_SCISSOR_TEST);
  gl.Finish();
}

}  // namespace sms::render
