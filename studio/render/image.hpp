#pragma once
// An RGBA image, 8 bits per channel, rows top to bottom.
#include <cstdint>
#include <vector>

namespace sms::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba&) const = default;
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4

  Rgba at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
    return {pixels[i], pixels[i + 1], pixels[i + 2], pixels[i + 3]};
  }
};

}  // namespace sms::render
