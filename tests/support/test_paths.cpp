#include "tests/support/test_paths.hpp"

namespace sms::test {

std::filesystem::path source_dir() { return SMS_SOURCE_DIR; }
std::filesystem::path studio_binary() { return STUDIO_BINARY; }

}  // namespace sms::test
