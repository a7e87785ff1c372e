#include "core/formats/irace_parameters.hpp"

#include "core/formats/number_text.hpp"

namespace sms {

namespace {

std::string domain(const design::Parameter& p) {
  using design::ParameterType;
  if (p.type == ParameterType::Categorical) {
    std::string values;
    for (int v = 0; v <= static_cast<int>(p.upper); ++v) values += (v ? ", \"" : "\"") + std::to_string(v) + "\"";
    return "c (" + values + ")";
  }
  const std::string upper = p.upper_text.empty() ? format_number(p.upper) : p.upper_text;
  return std::string(p.type == ParameterType::Integer ? "i" : "r") + " (" + format_number(p.lower) + ", " + upper + ")";
}

std::string padded(std::string text, std::size_t width) {
  if (text.size() < width) text.append(width - text.size(), ' ');
  return text + " ";
}

}  // namespace

std::string write_irace_parameters(const design::ParameterSpace& space) {
  std::string out = "# name            switch        type and domain        | condition\n";
  for (const design::Parameter& p : space.parameters) {
    std::string line = padded(p.name, 17) + padded("\"" + p.flag + "\"", 13) + padded(domain(p), 22);
    if (!p.condition_text.empty()) line += "| " + p.condition_text;
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

}  // namespace sms
