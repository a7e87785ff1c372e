#include "studio/render/draw_data_gl.hpp"

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>

namespace sms::render {

unsigned int upload_font_atlas(ImFontAtlas& atlas) {
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  atlas.GetTexDataAsRGBA32(&pixels, &width, &height);
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  atlas.SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture)));
  return texture;
}

void delete_texture(unsigned int texture) {
  const GLuint t = texture;
  glDeleteTextures(1, &t);
}

void render_draw_data(const ImDrawData& data, int width, int height) {
  glViewport(0, 0, width, height);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glEnable(GL_SCISSOR_TEST);
  glEnable(GL_TEXTURE_2D);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  // ImGui's y grows downwards: its top edge maps to the top of the window.
  glOrtho(data.DisplayPos.x, data.DisplayPos.x + data.DisplaySize.x, data.DisplayPos.y + data.DisplaySize.y, data.DisplayPos.y, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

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
      glScissor(static_cast<GLint>(x0), static_cast<GLint>(static_cast<float>(height) - y1), static_cast<GLsizei>(x1 - x0),
                static_cast<GLsizei>(y1 - y0));
      const ImDrawVert* base = vertices + cmd.VtxOffset;
      const auto* bytes = reinterpret_cast<const std::uint8_t*>(base);
      glVertexPointer(2, GL_FLOAT, sizeof(ImDrawVert), bytes + offsetof(ImDrawVert, pos));
      glTexCoordPointer(2, GL_FLOAT, sizeof(ImDrawVert), bytes + offsetof(ImDrawVert, uv));
      glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(ImDrawVert), bytes + offsetof(ImDrawVert, col));
      glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<std::intptr_t>(cmd.GetTexID())));
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(cmd.ElemCount), sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT,
                     indices + cmd.IdxOffset);
    }
  }
  glDisable(GL_SCISSOR_TEST);
  glFinish();
}

}  // namespace sms::render
