#include "core/formats/chart_data.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "core/design/experiment.hpp"
#include "core/formats/json_fields.hpp"
#include "core/formats/retired_settings_json.hpp"

namespace sms {

namespace {

using nlohmann::json;
using json_fields::member;
using json_fields::parse_object;

std::string format_of(const json& doc) { return json_fields::string_or(doc, "format"); }

bool numbers(const json& array, std::vector<double>& out) {
  if (!array.is_array()) return false;
  for (const json& v : array) {
    if (!v.is_number()) return false;
    out.push_back(v.get<double>());
  }
  return true;
}

// "AAC", "AAC (homing)", and for a file made with settings this studio no longer runs
// "AAC (retired: fresh, epsilon)", short enough for a chart's title.
std::string title_of(const json& doc) {
  const std::string arena = json_fields::string_or(doc, "arena");
  const std::string objective = json_fields::string_or(doc, "objective");
  std::string title = objective.empty() || objective == arena ? arena : arena + " (" + objective + ")";
  std::vector<design::RetiredSetting> retired;
  std::string unread;
  if (!read_retired_settings(doc, retired, unread) || retired.empty()) return title;
  title += " (retired:";
  for (std::size_t k = 0; k < retired.size(); ++k)
    title += std::string(k ? ", " : " ") + (retired[k].option == "--stall-growth" ? "growth " : retired[k].option == "the best design" ? "best " : std::string()) +
             retired[k].value;
  return title + ")";
}

// Version 1 of experiment.json had one Demonstration-Cho, the thesis's loop, named demo-cho.
bool version_1(const json& doc) { return !doc.contains("version") || member(doc, "version") == 1; }

}  // namespace

SeriesRead read_t_curves(std::string_view text, TPlotAxis axis) {
  SeriesRead out;
  const auto doc = parse_object(text, out.error);
  if (!doc) return out;
  out.title = title_of(*doc);
  const bool simulations = axis == TPlotAxis::Simulations;
  const std::string format = format_of(*doc);
  if (format == "swarm-mission-studio/design") {
    if (doc->value("method", std::string()) != "demo-cho" || !member(*doc, "t_curve").is_array()) {
      out.error = "this design result has no t-curve (only Demonstration-Cho designs have one)";
      return out;
    }
    // Files without a protocol ran the thesis's loop.
    const std::string protocol = json_fields::string_or(*doc, "protocol", "thesis");
    NamedSeries curve{"design", {}, {}, protocol == "thesis" ? "demo-cho-thesis" : "demo-cho"};
    for (const json& event : member(*doc, "t_curve")) {
      if (!member(event, "t").is_number()) {
        out.error = "/t_curve: every event needs a number \"t\"";
        return out;
      }
      curve.values.push_back(member(event, "t").get<double>());
      if (!simulations) continue;
      if (!member(event, "runs_used").is_number()) {
        out.error = "/t_curve: every event needs a number \"runs_used\" to be drawn over simulations";
        return out;
      }
      curve.x.push_back(member(event, "runs_used").get<double>());
    }
    out.series.push_back(std::move(curve));
  } else if (format == "swarm-mission-studio/experiment") {
    const json& designs = member(*doc, "designs");
    for (std::size_t k = 0; designs.is_array() && k < designs.size(); ++k) {
      const json& d = designs[k];
      if (!d.is_object() || !d.contains("t_curve")) continue;
      std::string method = json_fields::string_or(d, "method", "demo-cho");
      if (version_1(*doc) && method == "demo-cho") method = "demo-cho-thesis";
      const int number = static_cast<int>(json_fields::integer_or(d, "design", static_cast<long long>(k) + 1));
      NamedSeries curve{method + " " + std::to_string(number), {}, {}, method};
      const std::string where = "/designs/" + std::to_string(k);
      if (!numbers(member(d, "t_curve"), curve.values)) {
        out.error = where + "/t_curve: must be an array of numbers";
        out.series.clear();
        return out;
      }
      if (simulations && (!numbers(member(d, "simulations"), curve.x) || curve.x.size() != curve.values.size())) {
        out.error = where + ": no simulations per iteration (an experiment written before they were recorded); draw it over iterations";
        out.series.clear();
        return out;
      }
      out.series.push_back(std::move(curve));
    }
    if (out.series.empty()) out.error = "the experiment has no Demonstration-Cho design with a t-curve";
  } else {
    out.error = "not a design result or an experiment of the studio (\"format\" is '" + format + "')";
  }
  return out;
}

namespace {

bool all_numbers(const json& v) { return v.is_array() && std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_number(); }); }

// assessment.json: per method, its designs' runs in the design model and (pooled) in the
// pseudo-realities, side by side and in one colour, as thesis figure 8 sets simulation beside reality.
SeriesRead read_assessed_scores(const json& doc) {
  SeriesRead out;
  out.title = title_of(doc) + " in " + std::to_string(member(doc, "realities").is_number_integer() ? member(doc, "realities").get<int>() : 0) +
              " pseudo-realities";
  const json& designs = member(doc, "designs");
  if (!designs.is_array() || designs.empty()) {
    out.error = "/designs: the assessment has no designs";
    return out;
  }
  for (std::size_t k = 0; k < designs.size(); ++k) {
    const json& d = designs[k];
    const json& design_model = member(member(d, "design_model"), "scores");
    const json& pseudo = member(member(d, "pseudo_reality"), "scores");
    if (!member(d, "method").is_string() || !all_numbers(design_model) || !pseudo.is_array() ||
        !std::all_of(pseudo.begin(), pseudo.end(), all_numbers)) {
      out.error = "/designs/" + std::to_string(k) +
                  ": needs a string \"method\", design_model.scores (numbers) and pseudo_reality.scores (arrays of numbers)";
      out.series.clear();
      return out;
    }
    const std::string method = member(d, "method").get<std::string>();
    const std::string title = design::method_title(method);
    auto it = std::find_if(out.series.begin(), out.series.end(), [&](const NamedSeries& s) { return s.group == method; });
    if (it == out.series.end()) {
      out.series.push_back({title + ", design model", {}, {}, method});
      out.series.push_back({title + ", pseudo-reality", {}, {}, method});
      it = out.series.end() - 2;
    }
    for (const json& v : design_model) it->values.push_back(v.get<double>());
    for (const json& reality : pseudo)
      for (const json& v : reality) (it + 1)->values.push_back(v.get<double>());
  }
  return out;
}

}  // namespace

SeriesRead read_method_scores(std::string_view text) {
  SeriesRead out;
  const auto doc = parse_object(text, out.error);
  if (!doc) return out;
  if (format_of(*doc) == "swarm-mission-studio/experiment-assessment") return read_assessed_scores(*doc);
  if (format_of(*doc) != "swarm-mission-studio/experiment") {
    out.error = "not an experiment of the studio (studio experiment writes experiment.json, and with --assess assessment.json)";
    return out;
  }
  out.title = title_of(*doc);
  const json& designs = member(*doc, "designs");
  if (!designs.is_array() || designs.empty()) {
    out.error = "/designs: the experiment has no designs";
    return out;
  }
  for (std::size_t k = 0; k < designs.size(); ++k) {
    const json& d = designs[k];
    if (!member(d, "method").is_string() || !member(d, "score").is_number()) {
      out.error = "/designs/" + std::to_string(k) + ": needs a string \"method\" and a number \"score\"";
      out.series.clear();
      return out;
    }
    std::string method = member(d, "method").get<std::string>();
    if (version_1(*doc) && method == "demo-cho") method = "demo-cho-thesis";
    auto it = std::find_if(out.series.begin(), out.series.end(), [&](const NamedSeries& s) { return s.label == method; });
    if (it == out.series.end()) it = out.series.insert(out.series.end(), NamedSeries{method, {}, {}, {}});
    it->values.push_back(member(d, "score").get<double>());
  }
  return out;
}

std::optional<TraceFile> read_trace_json(std::string_view text, std::string& error) {
  const auto doc = parse_object(text, error);
  if (!doc) return std::nullopt;
  if (format_of(*doc) != "swarm-mission-studio/trace") {
    error = "not a trace of the studio (studio simulate --trace writes one)";
    return std::nullopt;
  }
  const auto poses = [&](const json& list, const std::string& path, std::vector<RobotPose>& out) {
    if (!list.is_array()) {
      error = path + ": must be an array of [x, y, heading_deg]";
      return false;
    }
    for (std::size_t k = 0; k < list.size(); ++k) {
      const json& p = list[k];
      if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number()) {
        error = path + "/" + std::to_string(k) + ": must be [x, y, heading_deg]";
        return false;
      }
      out.push_back({Vec2(p[0].get<double>(), p[1].get<double>()), p[2].get<double>()});
    }
    return true;
  };
  TraceFile trace;
  trace.ticks_per_second = static_cast<int>(json_fields::integer_or(*doc, "ticks_per_second", 10));
  if (!poses(member(*doc, "start"), "/start", trace.start)) return std::nullopt;
  const json& ticks = member(*doc, "ticks");
  if (!ticks.is_array()) {
    error = "/ticks: must be an array";
    return std::nullopt;
  }
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    trace.ticks.emplace_back();
    if (!ticks[k].is_object() || !poses(member(ticks[k], "poses"), "/ticks/" + std::to_string(k) + "/poses", trace.ticks.back())) {
      if (error.empty()) error = "/ticks/" + std::to_string(k) + ": must be an object with \"poses\"";
      return std::nullopt;
    }
  }
  return trace;
}

}  // namespace sms
