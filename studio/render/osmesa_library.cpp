#include "studio/render/osmesa_library.hpp"

#include <string>

#include "studio/dynamic_library.hpp"
#include "studio/render/offscreen_renderer.hpp"

namespace sms::render {

namespace {

// The runtime name first (what Debian's libosmesa6 installs), then the development link.
constexpr const char* kLibraryNames[] = {"libOSMesa.so.8", "libOSMesa.so"};

void* open_library() {
  std::string errors;
  for (const char* name : kLibraryNames) {
    if (void* handle = dlopen(name, RTLD_NOW | RTLD_LOCAL)) return handle;
    errors += std::string(errors.empty() ? "" : "; ") + dlerror();
  }
  throw RenderError("the off-screen renderer needs OSMesa, which could not be loaded (" + errors + "; scripts/setup.sh installs libosmesa6)");
}

template <typename Function>
void find(void* handle, const char* name, Function& out) {
  if (!find_symbol(handle, name, out)) throw RenderError(std::string("libOSMesa has no ") + name);
}

OsmesaLibrary load() {
  OsmesaLibrary lib;
  void* handle = lib.handle = open_library();
  find(handle, "OSMesaCreateContextExt", lib.CreateContextExt);
  find(handle, "OSMesaMakeCurrent", lib.MakeCurrent);
  find(handle, "OSMesaPixelStore", lib.PixelStore);
  find(handle, "OSMesaDestroyContext", lib.DestroyContext);
  GlFunctions& gl = lib.gl;
  find(handle, "glGenTextures", gl.GenTextures);
  find(handle, "glBindTexture", gl.BindTexture);
  find(handle, "glTexParameteri", gl.TexParameteri);
  find(handle, "glPixelStorei", gl.PixelStorei);
  find(handle, "glTexImage2D", gl.TexImage2D);
  find(handle, "glDeleteTextures", gl.DeleteTextures);
  find(handle, "glViewport", gl.Viewport);
  find(handle, "glClearColor", gl.ClearColor);
  find(handle, "glClear", gl.Clear);
  find(handle, "glEnable", gl.Enable);
  find(handle, "glDisable", gl.Disable);
  find(handle, "glBlendFunc", gl.BlendFunc);
  find(handle, "glEnableClientState", gl.EnableClientState);
  find(handle, "glMatrixMode", gl.MatrixMode);
  find(handle, "glLoadIdentity", gl.LoadIdentity);
  find(handle, "glOrtho", gl.Ortho);
  find(handle, "glScissor", gl.Scissor);
  find(handle, "glVertexPointer", gl.VertexPointer);
  find(handle, "glTexCoordPointer", gl.TexCoordPointer);
  find(handle, "glColorPointer", gl.ColorPointer);
  find(handle, "glDrawElements", gl.DrawElements);
  find(handle, "glFinish", gl.Finish);
  return lib;
}

}  // namespace

const OsmesaLibrary& osmesa_library() { return load_once(load); }

}  // namespace sms::render
