#pragma once
// PNG in memory with libpng: what the renderer hands out and the tests read back.
#include <optional>
#include <string>

#include "studio/render/image.hpp"

namespace sms::render {

// Fast compression (zlib level 1 with the "up" filter): an 800 x 800 scene in a few ms.
std::string encode_png(const Image& image);
// nullopt (and `error` set) for anything that is not a PNG libpng can read.
std::optional<Image> decode_png(const std::string& bytes, std::string& error);

}  // namespace sms::render
