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

std::vector<std::string> wrap_text(ImFont* font, const std::string& text, float max_width, int max_lines) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t space = text.find(' ', at);
    const std::string word = text.substr(at, space == std::string::npos ? std::string::npos : space - at);
    at = space == std::string::npos ? text.size() : space + 1;
    if (word.empty()) continue;
    const std::string longer = line.empty() ? word : line + " " + word;
    if (line.empty() || width_of(font, longer) <= max_width) {
      line = longer;
      continue;
    }
    lines.push_back(line);
    line = word;
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  if (static_cast<int>(lines.size()) > max_lines && max_lines > 0) {
    std::string rest = lines[static_cast<std::size_t>(max_lines - 1)];
    for (std::size_t k = static_cast<std::size_t>(max_lines); k < lines.size(); ++k) rest += " " + lines[k];
    lines.resize(static_cast<std::size_t>(max_lines));
    lines.back() = rest;
  }
  for (std::string& l : lines) l = fit_text(font, l, max_width);
  return lines;
}

}  // namespace sms::render
