#pragma once
// Where the tests find the checkout and the studio they test. The paths are compiled into
// test_paths.cpp alone: a path in every test's compile line would make each clone of the
// repository (CI makes a fresh one) miss ccache for all of them.
#include <filesystem>

namespace sms::test {

std::filesystem::path source_dir();
// The `studio` executable of this build tree.
std::filesystem::path studio_binary();

}  // namespace sms::test
