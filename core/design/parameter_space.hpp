#pragma once
// An irace parameter space: integer, real (2 digits) and categorical parameters, each maybe
// conditional on others and, for integers, with a domain that depends on others (design-core.md
// section 1). Parameters are listed in dependency order: a parameter's condition and domain
// read only parameters before it.
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/random/rng.hpp"

namespace sms::design {

// One value per parameter; NaN where the parameter is inactive. Categorical values are the
// category's index.
using Configuration = std::vector<double>;

inline constexpr double kInactive = std::numeric_limits<double>::quiet_NaN();
inline bool is_active(double value) { return !std::isnan(value); }

enum class ParameterType { Integer, Real, Categorical };

struct Parameter {
  std::string name;
  ParameterType type = ParameterType::Integer;
  double lower = 0;
  double upper = 0;  // inclusive; for categorical: the number of categories - 1
  int digits = 2;    // reals are rounded to this many decimals
  // When the parameter is active, given the values of the parameters before it.
  std::function<bool(const Configuration&)> condition;
  // The upper bound when it depends on earlier parameters (integers only).
  std::function<double(const Configuration&)> dependent_upper;

  // The same, as irace's parameter file writes them (docs/design.md): the command-line switch,
  // the condition and the dependent upper bound in R syntax (empty when there is none).
  std::string flag{};
  std::string condition_text{};
  std::string upper_text{};

  double upper_for(const Configuration& c) const { return dependent_upper ? dependent_upper(c) : upper; }
  bool active_in(const Configuration& c) const { return !condition || condition(c); }
};

struct ParameterSpace {
  std::vector<Parameter> parameters;
  std::size_t size() const { return parameters.size(); }
};

// Sets every inactive parameter to NaN and clamps active ones to their (dependent) domain,
// in order, so that a configuration edited by a sampler is always valid.
void normalise(const ParameterSpace& space, Configuration& c);

// A value drawn uniformly from the parameter's domain given the earlier values (integers on
// their whole range, reals rounded to their digits, categories equally likely).
double uniform_value(const Parameter& p, const Configuration& c, Rng& rng);
// A configuration drawn uniformly, parameter by parameter in order, respecting conditions.
Configuration uniform_configuration(const ParameterSpace& space, Rng& rng);
// A real rounded to the parameter's digits, within its bounds.
double round_to_digits(const Parameter& p, double v);

// True when both have the same active parameters with the same values.
bool same_configuration(const Configuration& a, const Configuration& b);

}  // namespace sms::design
