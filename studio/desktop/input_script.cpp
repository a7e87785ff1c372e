#include "studio/desktop/input_script.hpp"

#include <sstream>
#include <vector>

namespace sms::desktop {

namespace {

std::optional<Tool> tool_named(const std::string& name) {
  for (Tool t : {Tool::Select, Tool::Disk, Tool::Quad, Tool::SpawnDisk, Tool::SpawnQuad, Tool::Obstacle, Tool::Light, Tool::Epuck})
    if (name == tool_name(t)) return t;
  return std::nullopt;
}

}  // namespace

std::optional<InputScript> InputScript::parse(const std::string& text, std::string& error) {
  InputScript script;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  auto& f = script.frames_;
  while (std::getline(lines, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string command;
    if (!(words >> command)) continue;
    const auto fail = [&](const std::string& what) {
      error = "line " + std::to_string(number) + ": " + what;
      return std::nullopt;
    };
    if (command == "tool") {
      std::string name;
      words >> name;
      const auto tool = tool_named(name);
      if (!tool) return fail("unknown tool '" + name + "' (Select, Disk, Quad, SpawnDisk, SpawnQuad, Obstacle, Light, E-puck)");
      f.push_back([t = *tool](ImGuiIO&, BuilderUi& ui) { ui.set_tool(t); });
    } else if (command == "click" || command == "drag") {
      std::vector<double> v(command == "click" ? 2 : 4);
      for (double& x : v)
        if (!(words >> x)) return fail(command + " needs " + std::to_string(v.size()) + " numbers (metres)");
      const auto at = [](double x, double y) {
        return FrameAction([x, y](ImGuiIO& io, BuilderUi& ui) { io.MousePos = ui.view().to_screen(Vec2(x, y)); });
      };
      const auto button = [](bool down) { return FrameAction([down](ImGuiIO& io, BuilderUi&) { io.MouseDown[0] = down; }); };
      f.push_back(at(v[0], v[1]));
      f.push_back(button(true));
      if (command == "drag")
        for (int k = 1; k <= 6; ++k) f.push_back(at(v[0] + (v[2] - v[0]) * k / 6, v[1] + (v[3] - v[1]) * k / 6));
      f.push_back(button(false));
    } else if (command == "key") {
      std::string key;
      words >> key;
      ImGuiKey code;
      bool ctrl = false, shift = false;
      if (key == "Delete") code = ImGuiKey_Delete;
      else if (key == "Escape") code = ImGuiKey_Escape;
      else if (key == "Ctrl+Z") code = ImGuiKey_Z, ctrl = true;
      else if (key == "Ctrl+Shift+Z") code = ImGuiKey_Z, ctrl = shift = true;
      else return fail("unknown key '" + key + "' (Delete, Escape, Ctrl+Z, Ctrl+Shift+Z)");
      f.push_back([code, ctrl, shift](ImGuiIO& io, BuilderUi&) {
        io.KeysDown[io.KeyMap[code]] = true;
        io.KeyCtrl = ctrl;
        io.KeyShift = shift;
      });
      f.push_back([code](ImGuiIO& io, BuilderUi&) {
        io.KeysDown[io.KeyMap[code]] = false;
        io.KeyCtrl = io.KeyShift = false;
      });
    } else if (command == "demo" || command == "build" || command == "save") {
      std::string name;
      std::getline(words >> std::ws, name);
      if (command != "demo" && name.empty()) return fail(command + " needs a file name");
      if (command == "demo") f.push_back([name](ImGuiIO&, BuilderUi& ui) { ui.set_demonstration_name(name); ui.save_demonstration(); });
      else if (command == "build") f.push_back([name](ImGuiIO&, BuilderUi& ui) { ui.set_file_name(name); ui.build(); });
      else f.push_back([name](ImGuiIO&, BuilderUi& ui) { ui.set_file_name(name); ui.save(); });
    } else if (command == "wait") {
      int frames = 0;
      if (!(words >> frames) || frames < 0 || frames > 100000) return fail("wait needs a number of frames");
      for (int k = 0; k < frames; ++k) f.push_back([](ImGuiIO&, BuilderUi&) {});
    } else if (command == "quit") {
      f.push_back([](ImGuiIO&, BuilderUi&) {});
      break;
    } else {
      return fail("unknown command '" + command + "' (tool, click, drag, key, demo, build, save, wait, quit)");
    }
    // A frame between commands, so that ImGui sees every press and release.
    f.push_back([](ImGuiIO&, BuilderUi&) {});
  }
  return script;
}

bool InputScript::step(ImGuiIO& io, BuilderUi& ui) {
  // The backend has just written the real mouse into io; the script's own state wins.
  io.MousePos = mouse_;
  io.MouseDown[0] = down_;
  if (frames_.empty()) return false;
  frames_.front()(io, ui);
  frames_.pop_front();
  mouse_ = io.MousePos;
  down_ = io.MouseDown[0];
  return true;
}

}  // namespace sms::desktop
