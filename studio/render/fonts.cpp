#include "studio/render/fonts.hpp"

#include <filesystem>

namespace sms::render {

namespace {

// DejaVu Sans (Debian's fonts-dejavu-core) when installed; ImGui's own bitmap font otherwise.
constexpr const char* kFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

}  // namespace

Fonts load_fonts(ImGuiIO& io) {
  Fonts fonts;
  if (std::filesystem::exists(kFontFile)) {
    ImFontConfig config;
    config.OversampleH = 2;
    fonts.body = io.Fonts->AddFontFromFileTTF(kFontFile, 16.0f, &config);
    fonts.small = io.Fonts->AddFontFromFileTTF(kFontFile, 13.0f, &config);
    fonts.title = io.Fonts->AddFontFromFileTTF(kFontFile, 22.0f, &config);
  }
  if (!fonts.body || !fonts.small || !fonts.title) {
    io.Fonts->Clear();
    ImFont* fallback = io.Fonts->AddFontDefault();
    fonts = {fallback, fallback, fallback};
  }
  return fonts;
}


}  // namespace sms::render
