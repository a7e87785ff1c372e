#include "studio/render/text_fit.hpp"

namespace sms::render {

namespace {

float width_of(ImFont* font, const std::string& text) { return font->CalcTextSizeA(font->FontSize, 1e9f, 0, text.c_str()).x; }

bool continues_character(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

}  // namespace

std::string fit_text(ImFont* font, const std::string& text, float max_width) {
  if (width_of(font, text) <= max_width) return text;
  std::size_t keep = text.size();
  while (keep > 0) {
    --keep;
    while (keep > 0 && continues_character(text[keep])) --keep;
    const std::string candidate = text.substr(0, keep) + "...";
    if (width_of(font, candidate) <= max_width) return candidate;
  }
  return "...";
}

}  // namespace sms::render
