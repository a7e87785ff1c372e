#pragma once
// Renders ImGui draw lists without a window or a display: an OSMesa (llvmpipe) context
// drawing into our own buffer, then read back as an Image. Not thread-safe (ImGui's context
// and OpenGL's current context are per thread): RenderThread gives it a thread of its own.
#include <functional>
#include <memory>
#include <stdexcept>

#include "studio/render/canvas.hpp"
#include "studio/render/image.hpp"

namespace sms::render {

inline constexpr int kMinImageSide = 16;
inline constexpr int kMaxImageSide = 4096;

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using DrawFunction = std::function<void(Canvas&)>;
// Sets the frame's input (mouse, keys) before ImGui starts it: how tests drive a UI headless.
// io.KeyMap maps every ImGuiKey to its own index, so io.KeysDown[ImGuiKey_Delete] presses Delete.
using InputFunction = std::function<void(ImGuiIO&)>;

class OffscreenRenderer {
 public:
  OffscreenRenderer();  // throws RenderError when OSMesa cannot make a context
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Throws RenderError for a size outside kMinImageSide .. kMaxImageSide.
  // One ImGui frame; the context (windows, focus, the mouse's history) persists between calls.
  Image render(int width, int height, const DrawFunction& draw, const InputFunction& input = {});

  struct State;

 private:
  std::unique_ptr<State> state_;
};

}  // namespace sms::render
