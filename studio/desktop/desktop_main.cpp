// studio-desktop: the builder in a window (GLFW + OpenGL + Dear ImGui). `studio desktop`
// runs it. Drawing goes through the same GL 1.x path as the off-screen renderer.
#include <CLI/CLI.hpp>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include <GL/gl.h>

#include "core/arena/arena.hpp"
#include "core/formats/arena_argos.hpp"
#include "core/formats/arena_json.hpp"
#include "studio/desktop/builder_ui.hpp"
#include "studio/desktop/input_script.hpp"
#include "studio/render/draw_data_gl.hpp"
#include "studio/render/fonts.hpp"
#include "studio/render/png_codec.hpp"

namespace {

using namespace sms;

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::optional<Arena> load(const std::string& path) {
  const auto text = read_file(path);
  if (!text) {
    std::cerr << "studio desktop: cannot read " << path << "\n";
    return std::nullopt;
  }
  const bool argos = text->find_first_not_of(" \t\r\n") != std::string::npos && (*text)[text->find_first_not_of(" \t\r\n")] == '<';
  if (argos) {
    auto read = read_arena_argos(*text);
    for (const auto& p : read.problems) std::cerr << path << ": " << describe(p) << "\n";
    return read.arena;
  }
  auto read = read_arena_json(*text);
  for (const auto& p : read.problems) std::cerr << path << ": " << describe(p) << "\n";
  return read.arena;
}

// Writes through a temporary file and a rename, so a failed write leaves the old file.
bool write_atomically(const std::filesystem::path& path, const std::string& text) {
  const auto temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    if (!(out << text)) return false;
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  return !ec;
}

// The frame just drawn, read back from the window's back buffer (rows bottom-up in GL).
void save_screenshot(const std::string& path, int width, int height) {
  render::Image image;
  image.width = width;
  image.height = height;
  image.pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  std::vector<std::uint8_t> rows(image.pixels.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::copy_n(rows.data() + static_cast<std::size_t>(height - 1 - y) * stride, stride, image.pixels.data() + static_cast<std::size_t>(y) * stride);
  if (write_atomically(path, render::encode_png(image))) std::cout << "studio desktop: wrote " << path << std::endl;
  else std::cerr << "studio desktop: cannot write " << path << "\n";
}

void on_glfw_error(int code, const char* text) { std::cerr << "studio desktop: GLFW error " << code << ": " << text << "\n"; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Swarm Mission Studio's desktop builder (a window; studio render-ui draws it off-screen)", "studio desktop"};
  std::string file, script_file, out_dir = ".", screenshot;
  int width = 1280, height = 800;
  app.add_option("FILE", file, "An arena to open (.json or .argos); default an empty dodecagon");
  app.add_option("--script", script_file, "Replay scripted input (docs/desktop.md) and close when it ends");
  app.add_option("--out", out_dir, "Directory that Build (NAME.argos) and Save JSON (NAME.json) write into")->capture_default_str();
  app.add_option("--screenshot", screenshot, "With --script: write the window's last frame as PNG when the script ends");
  app.add_option("--width", width, "Window width")->check(CLI::Range(320, 8192))->capture_default_str();
  app.add_option("--height", height, "Window height")->check(CLI::Range(240, 8192))->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  Arena arena;
  arena.shape = standard_dodecagon();
  if (!file.empty()) {
    auto loaded = load(file);
    if (!loaded) return 1;
    arena = *loaded;
  }
  std::optional<desktop::InputScript> script;
  if (!script_file.empty()) {
    std::string error;
    const auto text = read_file(script_file);
    if (text) script = desktop::InputScript::parse(*text, error);
    if (!script) {
      std::cerr << "studio desktop: " << script_file << ": " << (text ? error : "cannot read it") << "\n";
      return 1;
    }
  }

  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) {
    std::cerr << "studio desktop: no display to open a window on (DISPLAY is " << (std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "unset")
              << "); `studio render-ui` draws the builder off-screen\n";
    return 1;
  }
  GLFWwindow* window = glfwCreateWindow(width, height, "Swarm Mission Studio", nullptr, nullptr);
  if (!window) {
    std::cerr << "studio desktop: the window could not be created (no OpenGL?)\n";
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
  const render::Fonts fonts = render::load_fonts(io);
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  const render::GlFunctions gl = render::linked_gl_functions();
  const unsigned int font_texture = render::upload_font_atlas(gl, *io.Fonts);

  desktop::BuilderUi ui(arena);
  int exit_code = 0;
  ui.on_build = [&](const std::string& name, const Arena& a) {
    const auto path = std::filesystem::path(out_dir) / (name + ".argos");
    if (write_atomically(path, write_arena_argos(a))) {
      std::cout << "studio desktop: wrote " << path.string() << std::endl;
    } else {
      std::cerr << "studio desktop: cannot write " << path.string() << "\n";
      exit_code = 3;
    }
  };
  ui.on_save = [&](const std::string& name, const Arena& a) {
    const auto path = std::filesystem::path(out_dir) / (name + ".json");
    if (write_atomically(path, write_arena_json(a))) {
      std::cout << "studio desktop: wrote " << path.string() << std::endl;
    } else {
      std::cerr << "studio desktop: cannot write " << path.string() << "\n";
      exit_code = 3;
    }
  };
  while (!glfwWindowShouldClose(window)) {
    glfwPollEvents();
    ImGui_ImplGlfw_NewFrame();
    if (script && !script->step(io, ui)) glfwSetWindowShouldClose(window, 1);
    ImGui::NewFrame();
    ui.frame(fonts, io.DisplaySize);
    ImGui::Render();
    int fb_width = 0, fb_height = 0;
    glfwGetFramebufferSize(window, &fb_width, &fb_height);
    render::render_draw_data(gl, *ImGui::GetDrawData(), fb_width, fb_height);
    if (!screenshot.empty() && glfwWindowShouldClose(window)) save_screenshot(screenshot, fb_width, fb_height);
    glfwSwapBuffers(window);
  }
  render::delete_texture(gl, font_texture);
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return exit_code;
}
