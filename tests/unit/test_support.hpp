#pragma once
// Small helpers shared by the unit tests.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/arena/presets.hpp"
#include "core/arena/problem.hpp"
#include "core/control/fsm_config.hpp"
#include "core/exec/simulation_target.hpp"
#include "tests/support/test_paths.hpp"

namespace sms::test {

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

inline bool has_problem_at(const Problems& problems, const std::string& path, Severity severity = Severity::Error) {
  return std::any_of(problems.begin(), problems.end(),
                     [&](const Problem& p) { return p.path == path && p.severity == severity; });
}

inline std::string all(const Problems& problems) {
  std::string text;
  for (const auto& p : problems) text += describe(p) + "\n";
  return text;
}

inline int error_count(const Problems& problems) {
  return static_cast<int>(std::count_if(problems.begin(), problems.end(), [](const Problem& p) { return p.severity == Severity::Error; }));
}

// The AAC preset scored on its objective, with runs of `seconds`: designs that take moments.
inline exec::SimulationTarget short_aac(double seconds) {
  exec::SimulationTarget t{*make_preset("aac"), "AAC", {}};
  t.arena.mission.length_s = seconds;
  t.settings = sim::settings_for(t.arena);
  return t;
}

// A --fsm-config the test knows to be valid, as a PFSM description (the test fails otherwise).
inline control::PfsmDescription parsed_pfsm(const std::string& text) {
  const FsmConfigParse parsed = parse_fsm_config(text);
  if (!parsed.pfsm) throw std::invalid_argument("not a valid --fsm-config: " + text);
  return *parsed.pfsm;
}

}  // namespace sms::test
