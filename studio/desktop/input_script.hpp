#pragma once
// Scripted input for the desktop window, frame by frame: how the window is tested under Xvfb
// with the real GLFW + OpenGL path, and how a session can be replayed. One command a line:
//   tool Disk | click X Y | drag X1 Y1 X2 Y2 | key Delete|Escape|Ctrl+Z|Ctrl+Shift+Z
//   demo NAME | build NAME | save NAME | wait FRAMES | quit
// Coordinates are metres in the arena; '#' starts a comment.
#include <deque>
#include <functional>
#include <optional>
#include <string>

#include <imgui.h>

#include "studio/desktop/builder_ui.hpp"

namespace sms::desktop {

class InputScript {
 public:
  // nullopt with `error` naming the line and what is wrong.
  static std::optional<InputScript> parse(const std::string& text, std::string& error);
  // Sets this frame's input; false once the script has ended (quit or no more commands).
  bool step(ImGuiIO& io, BuilderUi& ui);

 private:
  using FrameAction = std::function<void(ImGuiIO&, BuilderUi&)>;
  std::deque<FrameAction> frames_;
  ImVec2 mouse_{-1, -1};
  bool down_ = false;
  bool quit_ = false;
};

}  // namespace sms::desktop
