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

double round_to_digits(const Parameter& p, double v) {
  const double scale = std::pow(10.0, p.digits);
  return std::clamp(std::round(v * scale) / scale, p.lower, p.upper);
}

double uniform_value(const Parameter& p, const Configuration& c, Rng& rng) {
  const double upper = p.upper_for(c);
  switch (p.type) {
    case ParameterType::Integer: return std::min(upper, std::floor(rng.uniform(p.lower, upper + 1)));
    case ParameterType::Real: return round_to_digits(p, rng.uniform(p.lower, upper));
    case ParameterType::Categorical: return static_cast<double>(rng.below(static_cast<std::uint64_t>(p.upper + 1)));
  }
  return p.lower;
}

Configuration uniform_configuration(const ParameterSpace& space, Rng& rng) {
  Configuration c(space.size(), kInactive);
  for (std::size_t i = 0; i < space.size(); ++i) {
    const Parameter& p = space.parameters[i];
    if (p.active_in(c)) c[i] = uniform_value(p, c, rng);
  }
  return c;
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
