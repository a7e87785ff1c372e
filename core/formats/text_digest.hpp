#pragma once
// A short fingerprint of a text (64-bit FNV-1a, as 16 hex digits): enough to tell that a file
// written earlier was about the same input, not a cryptographic hash.
#include <cstdint>
#include <string>
#include <string_view>

namespace sms {

inline std::string text_digest(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) out[static_cast<std::size_t>(i)] = kHex[h & 0xf];
  return out;
}

}  // namespace sms
