#pragma once
// What each fuzz target does with one input: read it as the studio would, and when the reader
// takes it, write it back and read that again, which must give the same text. Shared by the
// libFuzzer drivers (fuzz_main.cpp) and the unit tests, which replay every input kept under
// tests/data/fuzz/TARGET/ (the crashes found, fixed, and kept).
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sms::fuzz {

// A reader took an input and then broke its own promise (a round trip that differs).
struct InvariantBroken : std::logic_error {
  using std::logic_error::logic_error;
};

struct Target {
  const char* name;
  void (*run)(std::string_view input);
};

// arena_json, argos, fsm_config, weights, demo_cho_result, experiment, charts.
const std::vector<Target>& targets();
const Target* target_named(std::string_view name);

}  // namespace sms::fuzz
