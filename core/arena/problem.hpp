#pragma once
#include <string>
#include <vector>

namespace sms {

enum class Severity { Error, Warning };

// One thing wrong with an input. `path` is a JSON pointer into the arena's JSON form
// ("/patches/2/diameter") or, for .argos files, an XPath-like location; `line` is the
// 1-based source line when known (0 otherwise).
struct Problem {
  std::string path;
  std::string message;
  Severity severity = Severity::Error;
  int line = 0;
  bool operator==(const Problem&) const = default;
};

using Problems = std::vector<Problem>;

bool has_errors(const Problems& problems);
// "line 12: /patches/2/diameter: must be positive (warning)" -- one line, for terminals.
std::string describe(const Problem& problem);

}  // namespace sms
