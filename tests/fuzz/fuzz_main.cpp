// One libFuzzer executable per target: SMS_FUZZ_TARGET names which (tests/fuzz/CMakeLists.txt).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string_view>

#include "tests/fuzz/fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const sms::fuzz::Target* target = sms::fuzz::target_named(SMS_FUZZ_TARGET);
  if (!target) {
    std::cerr << "no fuzz target " << SMS_FUZZ_TARGET << "\n";
    std::abort();
  }
  target->run(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
