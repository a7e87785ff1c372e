#include "core/formats/reality_model_json.hpp"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/formats/json_parse.hpp"

namespace sms {

namespace {

using json = nlohmann::ordered_json;
constexpr const char* kFormat = "swarm-mission-studio/reality-model";

std::optional<sim::RealityParameter> parameter_named(const std::string& name) {
  for (int k = 0; k < sim::kRealityParameters; ++k)
    if (name == sim::reality_parameter_name(static_cast<sim::RealityParameter>(k))) return static_cast<sim::RealityParameter>(k);
  return std::nullopt;
}

std::string known_names() {
  std::string out;
  for (int k = 0; k < sim::kRealityParameters; ++k) out += (k ? ", " : "") + std::string(sim::reality_parameter_name(static_cast<sim::RealityParameter>(k)));
  return out;
}

void read_span(const json& value, const std::string& at, sim::RealitySpan& span, std::vector<std::string>& errors) {
  if (!value.is_object()) {
    errors.push_back(at + ": an object {\"low\": ..., \"high\": ..., \"source\": \"...\"} is expected");
    return;
  }
  for (const auto& [key, field] : value.items()) {
    if (key == "low" || key == "high") {
      if (!field.is_number()) errors.push_back(at + "/" + key + ": a number is expected");
      else (key == "low" ? span.low : span.high) = field.get<double>();
    } else if (key == "source") {
      if (!field.is_string()) errors.push_back(at + "/source: a string is expected");
      else span.source = field.get<std::string>();
    } else {
      errors.push_back(at + "/" + key + ": unknown field (a range has low, high and source)");
    }
  }
  if (!value.contains("low") || !value.contains("high")) errors.push_back(at + ": both low and high are needed");
}

}  // namespace

double design_model_value(sim::RealityParameter p) {
  return p == sim::RealityParameter::WheelGain ? 1.0 : sim::reality_value(sim::RunReality::design_model(), p);
}

RealityModelRead read_reality_model_json(std::string_view text) {
  RealityModelRead out;
  const auto parsed = json_parse::parse<json>(text);
  if (!parsed.value) {
    out.errors.push_back(parsed.described());
    return out;
  }
  const json& doc = *parsed.value;
  if (!doc.is_object()) {
    out.errors.push_back("the document: an object is expected");
    return out;
  }
  if (doc.value("format", std::string()) != kFormat) out.errors.push_back(std::string("/format: \"") + kFormat + "\" is expected");
  if (!doc.contains("version") || !doc["version"].is_number_integer() || doc["version"].get<int>() != 1)
    out.errors.push_back("/version: 1 is expected (the only version there is)");
  sim::RealityModel model;
  for (int k = 0; k < sim::kRealityParameters; ++k) {
    const double fixed = design_model_value(static_cast<sim::RealityParameter>(k));
    model.spans.push_back({fixed, fixed, "the design model (the file leaves it out)"});
  }
  for (const auto& [key, value] : doc.items())
    if (key != "format" && key != "version" && key != "parameters") out.errors.push_back("/" + key + ": unknown field");
  if (!doc.contains("parameters") || !doc["parameters"].is_object()) {
    out.errors.push_back("/parameters: an object of ranges is expected");
    return out;
  }
  for (const auto& [name, value] : doc["parameters"].items()) {
    const auto p = parameter_named(name);
    if (!p) {
      out.errors.push_back("/parameters/" + name + ": unknown parameter (known: " + known_names() + ")");
      continue;
    }
    read_span(value, "/parameters/" + name, model.spans[static_cast<std::size_t>(*p)], out.errors);
  }
  for (const std::string& fault : sim::reality_model_faults(model)) out.errors.push_back("/parameters/" + fault);
  if (out.errors.empty()) out.model = std::move(model);
  return out;
}

std::string write_reality_model_json(const sim::RealityModel& model) {
  json doc;
  doc["format"] = kFormat;
  doc["version"] = 1;
  json parameters = json::object();
  for (int k = 0; k < sim::kRealityParameters; ++k) {
    const auto p = static_cast<sim::RealityParameter>(k);
    const sim::RealitySpan& s = model.span(p);
    parameters[sim::reality_parameter_name(p)] = {{"low", s.low}, {"high", s.high}, {"source", s.source}};
  }
  doc["parameters"] = std::move(parameters);
  return doc.dump(2) + "\n";
}

sim::RealityModel reality_model_of(const Arena& arena) {
  if (arena.reality_model_json.empty()) return sim::default_reality_model();
  RealityModelRead read = read_reality_model_json(arena.reality_model_json);
  // The arena's reader keeps only a model that reads; one set otherwise is a bug.
  if (!read.model) throw std::logic_error("the arena's reality model does not read: " + read.errors.front());
  return std::move(*read.model);
}

}  // namespace sms
