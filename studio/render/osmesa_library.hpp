#pragma once
// libOSMesa, loaded (dlopen) when the first picture is drawn rather than linked: OSMesa brings
// LLVM, whose loading and static initialisers cost about 70 ms of every start of a command
// that draws nothing (docs/benchmarks.md, "Start-up").
#include <GL/osmesa.h>

#include "studio/render/gl_functions.hpp"

namespace sms::render {

struct OsmesaLibrary {
  decltype(&OSMesaCreateContextExt) CreateContextExt = nullptr;
  decltype(&OSMesaMakeCurrent) MakeCurrent = nullptr;
  decltype(&OSMesaPixelStore) PixelStore = nullptr;
  decltype(&OSMesaDestroyContext) DestroyContext = nullptr;
  GlFunctions gl;
  void* handle = nullptr;  // dlopen's: kept (never closed), as contexts live until the process ends
};

// Loaded once, on the first call, and kept; throws RenderError saying what could not be
// loaded (the library, or a function it lacks).
const OsmesaLibrary& osmesa_library();

}  // namespace sms::render
