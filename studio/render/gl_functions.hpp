#pragma once
// The OpenGL 1.x entry points the renderer draws ImGui's triangles with, as a table. The desktop
// window fills it with the functions it links (libGL); the off-screen renderer with libOSMesa's,
// loaded when the first picture is drawn (osmesa_library.hpp), so that the commands that draw
// nothing never load OSMesa and the LLVM under it (about 70 ms of every start).
#include <GL/gl.h>

namespace sms::render {

struct GlFunctions {
  decltype(&glGenTextures) GenTextures = nullptr;
  decltype(&glBindTexture) BindTexture = nullptr;
  decltype(&glTexParameteri) TexParameteri = nullptr;
  decltype(&glPixelStorei) PixelStorei = nullptr;
  decltype(&glTexImage2D) TexImage2D = nullptr;
  decltype(&glDeleteTextures) DeleteTextures = nullptr;
  decltype(&glViewport) Viewport = nullptr;
  decltype(&glClearColor) ClearColor = nullptr;
  decltype(&glClear) Clear = nullptr;
  decltype(&glEnable) Enable = nullptr;
  decltype(&glDisable) Disable = nullptr;
  decltype(&glBlendFunc) BlendFunc = nullptr;
  decltype(&glEnableClientState) EnableClientState = nullptr;
  decltype(&glMatrixMode) MatrixMode = nullptr;
  decltype(&glLoadIdentity) LoadIdentity = nullptr;
  decltype(&glOrtho) Ortho = nullptr;
  decltype(&glScissor) Scissor = nullptr;
  decltype(&glVertexPointer) VertexPointer = nullptr;
  decltype(&glTexCoordPointer) TexCoordPointer = nullptr;
  decltype(&glColorPointer) ColorPointer = nullptr;
  decltype(&glDrawElements) DrawElements = nullptr;
  decltype(&glFinish) Finish = nullptr;
};

// The table of the GL this binary links (only a binary that links libGL may call it).
inline GlFunctions linked_gl_functions() {
  GlFunctions gl;
  gl.GenTextures = &glGenTextures;
  gl.BindTexture = &glBindTexture;
  gl.TexParameteri = &glTexParameteri;
  gl.PixelStorei = &glPixelStorei;
  gl.TexImage2D = &glTexImage2D;
  gl.DeleteTextures = &glDeleteTextures;
  gl.Viewport = &glViewport;
  gl.ClearColor = &glClearColor;
  gl.Clear = &glClear;
  gl.Enable = &glEnable;
  gl.Disable = &glDisable;
  gl.BlendFunc = &glBlendFunc;
  gl.EnableClientState = &glEnableClientState;
  gl.MatrixMode = &glMatrixMode;
  gl.LoadIdentity = &glLoadIdentity;
  gl.Ortho = &glOrtho;
  gl.Scissor = &glScissor;
  gl.VertexPointer = &glVertexPointer;
  gl.TexCoordPointer = &glTexCoordPointer;
  gl.ColorPointer = &glColorPointer;
  gl.DrawElements = &glDrawElements;
  gl.Finish = &glFinish;
  return gl;
}

}  // namespace sms::render
