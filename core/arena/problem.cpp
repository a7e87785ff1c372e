#include "core/arena/problem.hpp"

#include <algorithm>

namespace sms {

bool has_errors(const Problems& problems) {
  return std::any_of(problems.begin(), problems.end(), [](const Problem& p) { return p.severity == Severity::Error; });
}

std::string describe(const Problem& problem) {
  std::string text;
  if (problem.line > 0) text += "line " + std::to_string(problem.line) + ": ";
  if (!problem.path.empty()) text += problem.path + ": ";
  text += problem.message;
  if (problem.severity == Severity::Warning) text += " (warning)";
  return text;
}

}  // namespace sms
