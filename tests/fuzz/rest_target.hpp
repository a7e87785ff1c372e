#pragma once
// The REST fuzz target: one HTTP request's bytes (method, path, query, headers and body, as a
// client sends them), answered in process by a studio server through the same parsing, access
// checks, routes and error answers a connection gets (StudioServer::answer). Its promise: no
// answer is a 5xx. Shared by the libFuzzer driver (rest_main.cpp) and the server tests, which
// replay every input kept under tests/data/fuzz/rest/.
#include <string_view>

namespace sms::fuzz {

// Throws InvariantBroken (tests/fuzz/fuzz_targets.hpp) for an answer of 5xx, naming the request.
void rest(std::string_view request);

}  // namespace sms::fuzz
