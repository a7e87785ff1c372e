// The REST fuzz target's libFuzzer driver (tests/fuzz/rest_target.hpp).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tests/fuzz/rest_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sms::fuzz::rest(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
