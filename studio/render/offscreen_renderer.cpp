#include "studio/render/offscreen_renderer.hpp"

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "studio/render/draw_data_gl.hpp"
#include "studio/render/fonts.hpp"
#include "studio/render/osmesa_library.hpp"

namespace sms::render {

struct OffscreenRenderer::State {
  const OsmesaLibrary& osmesa = osmesa_library();
  OSMesaContext context = nullptr;
  ImGuiContext* imgui = nullptr;
  Fonts fonts;
  std::vector<std::uint8_t> buffer;
  unsigned int font_texture = 0;
};

OffscreenRenderer::OffscreenRenderer() : state_(std::make_unique<State>()) {
  state_->context = state_->osmesa.CreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!state_->context) throw RenderError("OSMesa could not create an off-screen OpenGL context");
  state_->imgui = ImGui::CreateContext();
  ImGui::SetCurrentContext(state_->imgui);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini written next to the user's files
  io.LogFilename = nullptr;
  io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
  for (int key = 0; key < ImGuiKey_COUNT; ++key) io.KeyMap[key] = key;
  state_->fonts = load_fonts(io);
}

OffscreenRenderer::~OffscreenRenderer() {
  if (state_->font_texture) {
    delete_texture(state_->osmesa.gl, state_->font_texture);
  }
  ImGui::DestroyContext(state_->imgui);
  state_->osmesa.DestroyContext(state_->context);
}

Image OffscreenRenderer::render(int width, int height, const DrawFunction& draw, const InputFunction& input) {
  if (width < kMinImageSide || height < kMinImageSide || width > kMaxImageSide || height > kMaxImageSide)
    throw RenderError("an image must be " + std::to_string(kMinImageSide) + " to " + std::to_string(kMaxImageSide) +
                      " pixels on each side, not " + std::to_string(width) + " x " + std::to_string(height));
  State& s = *state_;
  s.buffer.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  if (!s.osmesa.MakeCurrent(s.context, s.buffer.data(), GL_UNSIGNED_BYTE, width, height))
    throw RenderError("OSMesa could not bind a " + std::to_string(width) + " x " + std::to_string(height) + " buffer");
  s.osmesa.PixelStore(OSMESA_Y_UP, 0);  // row 0 at the top, as PNG wants
  ImGui::SetCurrentContext(s.imgui);
  if (!s.font_texture) s.font_texture = upload_font_atlas(s.osmesa.gl, *ImGui::GetIO().Fonts);

  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 60.0f;
  if (input) input(io);
  ImGui::NewFrame();
  Canvas canvas{*ImGui::GetBackgroundDrawList(), s.fonts, static_cast<float>(width), static_cast<float>(height)};
  draw(canvas);
  ImGui::Render();
  render_draw_data(s.osmesa.gl, *ImGui::GetDrawData(), width, height);

  Image image;
  image.width = width;
  image.height = height;
  image.pixels = s.buffer;
  return image;
}

}  // namespace sms::render
