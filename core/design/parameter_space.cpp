#include "core/design/parameter_space.hpp"

#include <algorithm>

namespace sms::design {

void normalise(const ParameterSpace& space, Configuration& c) {
  c.resize(space.size(), kInactive);
  for (std::size_t i = 0; i < space.size(); ++i) {
    const Parameter& p = space.parameters[i];
    if (!p.active_in(c)) {
      c[i] = kInactive;
      continue;
    }
    if (!is_active(c[i])) c[i] = p.lower;
    c[i] = std::clamp(c[i], p.lower, std::max(p.lower, p.upper_for(c)));
    if (p.type != ParameterType::Real) c[i] = std::round(c[i]);
  }
}

bool same_configuration(const Configuration& a, const Configuration& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (is_active(a[i]) != is_active(b[i])) return false;
    if (is_active(a[i]) && a[i] != b[i]) return false;
  }
  return true;
}

}  // namespace sms::design
