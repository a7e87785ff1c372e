#include "core/formats/experiment_files.hpp"

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/design/name_table.hpp"
#include "core/formats/demo_cho_event_json.hpp"
#include "core/formats/json_fields.hpp"
#include "core/design/retired_settings.hpp"
#include "core/formats/retired_settings_json.hpp"
#include "core/formats/number_text.hpp"
#include "core/stats/box_stats.hpp"
#include "core/stats/summary.hpp"

namespace sms {

namespace {

// A CSV field: quoted, with its quotes doubled (controllers contain spaces, never commas).
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

nlohmann::ordered_json design_item(const design::DesignOutcome& d) {
  nlohmann::ordered_json item{{"method", d.method}, {"design", d.design}, {"seed", d.seed}, {"score", d.score},
                              {"controller", d.controller}, {"runs", d.runs}};
  if (!d.t_curve.empty()) item["t_curve"] = d.t_curve;
  if (!d.simulations.empty()) item["simulations"] = d.simulations;
  if (!d.iteration_designs.empty()) item["iteration_designs"] = d.iteration_designs;
  return item;
}

}  // namespace

std::string write_design_outcome_json(const design::DesignOutcome& design) { return design_item(design).dump(); }

std::string write_experiment_scores_csv(const design::ExperimentResult& result) {
  std::string out = "method,design,seed,score,controller\n";
  for (const auto& d : result.designs)
    out += d.method + "," + std::to_string(d.design) + "," + std::to_string(d.seed) + "," + format_number(d.score) + "," +
           quoted(d.controller) + "\n";
  return out;
}

std::string write_experiment_summary_csv(const design::ExperimentResult& result) {
  std::string out = "method,designs,median,notch_low,notch_high,lower_hinge,upper_hinge,min,max,mean,median_runs\n";
  for (const auto& [method, scores] : design::scores_by_method(result)) {
    const stats::BoxStats box = stats::box_stats(scores);
    const stats::Summary summary = stats::summarise(scores);
    out += method + "," + std::to_string(scores.size());
    for (double v : {box.median, box.notch_low, box.notch_high, box.lower_hinge, box.upper_hinge, summary.min, summary.max, summary.mean})
      out += "," + format_number(v);
    const std::optional<double> runs = design::median_runs(result, method);
    out += "," + (runs ? format_number(*runs) : std::string()) + "\n";
  }
  return out;
}

std::string write_experiment_t_curves_csv(const design::ExperimentResult& result) {
  std::string out = "method,design,iteration,t,best_t,simulations\n";
  for (const auto& d : result.designs) {
    double best = 0;
    for (std::size_t i = 0; i < d.t_curve.size(); ++i) {
      best = i == 0 ? d.t_curve[i] : std::min(best, d.t_curve[i]);
      const std::string simulations = i < d.simulations.size() ? std::to_string(d.simulations[i]) : "";
      out += d.method + "," + std::to_string(d.design) + "," + std::to_string(i) + "," + format_number(d.t_curve[i]) + "," +
             format_number(best) + "," + simulations + "\n";
    }
  }
  return out;
}

std::string write_experiment_json(const design::ExperimentResult& result, const design::ExperimentSettings& s,
                                  const ExperimentHeader& header) {
  nlohmann::ordered_json out{{"format", "swarm-mission-studio/experiment"},
                             {"version", 2},
                             {"arena", header.arena},
                             {"objective", header.objective},
                             {"arena_digest", header.arena_digest},
                             {"designs_per_method", s.designs},
                             {"methods", s.methods},
                             {"iterations", s.iterations},
                             {"budget", s.budget},
                             {"evaluation_runs", s.evaluation_runs},
                             {"features", std::string(design::feature_kind_name(s.features))},
                             {"features_over", {{"demo-cho", std::string(design::feature_timing_name(s.incremental_features_over))},
                                                {"demo-cho-thesis", std::string(design::feature_timing_name(s.thesis_features_over))}}},
                             {"test_type", std::string(design::race_test_name(s.race_test))},
                             {"seed", s.seed},
                             {"epsilon", s.epsilon ? nlohmann::ordered_json(*s.epsilon) : nlohmann::ordered_json("demonstrations")},
                             {"patience", s.patience},
                             {"restarts", s.restarts},
                             {"best_by", std::string(design::kBestBy)},
                             {"stopped", result.stopped}};
  nlohmann::ordered_json designs = nlohmann::ordered_json::array();
  for (const auto& d : result.designs) designs.push_back(design_item(d));
  out["designs"] = designs;
  if (const auto& running = result.in_progress) {
    nlohmann::ordered_json curve = nlohmann::ordered_json::array();
    for (const auto& e : running->so_far.events) curve.push_back(demo_cho_event_to_json(e));
    out["in_progress"] = {{"method", running->method}, {"design", running->design}, {"seed", running->seed},
                          {"runs_used", running->so_far.runs_used}, {"t_curve", curve}};
  }
  return out.dump(1) + "\n";
}

namespace {

using nlohmann::json;
using json_fields::field;
using json_fields::named_setting;

// Version 1 had one Demonstration-Cho, the thesis's loop, named "demo-cho".
std::string method_of(std::string method, int version) { return version < 2 && method == "demo-cho" ? "demo-cho-thesis" : method; }

// The methods the experiment runs: all four in files written before 2026-12-18.
bool read_methods(const json& doc, std::vector<std::string>& out, std::string& error) {
  const auto it = doc.find("methods");
  if (it == doc.end()) return true;
  if (!it->is_array() || !std::all_of(it->begin(), it->end(), [](const json& m) { return m.is_string(); })) {
    error = "/methods: expected an array of method names (" + design::method_list(design::all_experiment_methods()) + ")";
    return false;
  }
  out = it->get<std::vector<std::string>>();
  if (const std::string why = design::experiment_methods_problem(out); !why.empty()) {
    error = "/methods: " + why;
    return false;
  }
  return true;
}

// When each Demonstration-Cho method took a run's features: {"demo-cho": T, "demo-cho-thesis": T};
// written before 2026-12-21 as one name for both (absent before 2026-12-17: "end").
bool read_features_over(const json& doc, design::ExperimentSettings& s, std::string& error) {
  const std::string what = "when a run's features are taken (" + design::choice_list(design::feature_timing_names()) + ")";
  const auto it = doc.find("features_over");
  if (it == doc.end() || it->is_string()) {
    if (!named_setting(doc, "features_over", "end", design::feature_timing_named, what, s.incremental_features_over, error)) return false;
    s.thesis_features_over = s.incremental_features_over;
    return true;
  }
  if (!it->is_object()) {
    error = "/features_over: expected a name or an object of one name per Demonstration-Cho method";
    return false;
  }
  for (const char* method : {"demo-cho", "demo-cho-thesis"}) {
    if (!it->contains(method)) {
      error = "/features_over: no timing for " + std::string(method);
      return false;
    }
    design::FeatureTiming& out = std::string(method) == "demo-cho" ? s.incremental_features_over : s.thesis_features_over;
    if (!named_setting(*it, method, "", design::feature_timing_named, what, out, error)) {
      error = "/features_over" + error;
      return false;
    }
  }
  return true;
}

// A design of a method the experiment does not run: the file contradicts itself.
bool designs_within_methods(const ExperimentFile& file, std::string& error) {
  const auto& methods = file.settings.methods;
  for (std::size_t i = 0; i < file.result.designs.size(); ++i) {
    const std::string& method = file.result.designs[i].method;
    if (std::find(methods.begin(), methods.end(), method) == methods.end()) {
      error = "/designs/" + std::to_string(i) + "/method: '" + method + "' is not among the experiment's methods (" + design::method_list(methods) + ")";
      return false;
    }
  }
  if (const auto& running = file.result.in_progress; running && std::find(methods.begin(), methods.end(), running->method) == methods.end()) {
    error = "/in_progress/method: '" + running->method + "' is not among the experiment's methods (" + design::method_list(methods) + ")";
    return false;
  }
  return true;
}

// The Demonstration-Cho design the experiment was in the middle of.
bool read_in_progress(const json& doc, int version, std::optional<design::DesignInProgress>& out, std::string& error) {
  const auto it = doc.find("in_progress");
  if (it == doc.end() || it->is_null()) return true;
  design::DesignInProgress running;
  const std::string where = "/in_progress";
  if (!it->is_object() || !it->contains("method") || !(*it)["method"].is_string() ||
      !design::is_demo_cho_method(running.method = method_of((*it)["method"].get<std::string>(), version))) {
    error = where + ": expected a Demonstration-Cho design (\"method\": \"demo-cho\" or \"demo-cho-thesis\")";
    return false;
  }
  if (!field(*it, where, "design", &json::is_number_integer, "an integer", running.design, error) ||
      !field(*it, where, "seed", &json::is_number_unsigned, "an unsigned integer", running.seed, error) ||
      !field(*it, where, "runs_used", &json::is_number_integer, "an integer", running.so_far.runs_used, error) ||
      !json_fields::array_field(*it, "t_curve", demo_cho_event_from_json, running.so_far.events, error, where))
    return false;
  out = std::move(running);
  return true;
}

bool read_design(const json& d, const std::string& where, int version, design::DesignOutcome& out, std::string& error) {
  if (!d.is_object()) {
    error = where + ": expected an object";
    return false;
  }
  if (!field(d, where, "method", &json::is_string, "a string", out.method, error) ||
      !field(d, where, "design", &json::is_number_integer, "an integer", out.design, error) ||
      !field(d, where, "seed", &json::is_number_unsigned, "an unsigned integer", out.seed, error) ||
      !field(d, where, "score", &json::is_number, "a number", out.score, error) ||
      !field(d, where, "controller", &json::is_string, "a string", out.controller, error))
    return false;
  out.method = method_of(out.method, version);
  if (!design::is_experiment_method(out.method)) {
    error = where + "/method: '" + out.method + "' is not " + design::method_list(design::all_experiment_methods());
    return false;
  }
  if (d.contains("runs") && !field(d, where, "runs", &json::is_number_unsigned, "a count", out.runs, error)) return false;
  if (const auto sims = d.find("simulations"); sims != d.end()) {
    if (!sims->is_array() || !std::all_of(sims->begin(), sims->end(), [](const json& v) { return v.is_number_unsigned() && json_fields::fits_integer<int>(v); })) {
      error = where + "/simulations: expected an array of counts (each at most " + std::to_string(std::numeric_limits<int>::max()) + ")";
      return false;
    }
    out.simulations = sims->get<std::vector<int>>();
  }
  if (const auto designs = d.find("iteration_designs"); designs != d.end()) {
    if (!designs->is_array() || !std::all_of(designs->begin(), designs->end(), [](const json& v) { return v.is_string(); })) {
      error = where + "/iteration_designs: expected an array of fsm-config strings";
      return false;
    }
    out.iteration_designs = designs->get<std::vector<std::string>>();
  }
  if (const auto curve = d.find("t_curve"); curve != d.end()) {
    if (!curve->is_array()) {
      error = where + "/t_curve: expected an array of numbers";
      return false;
    }
    for (const json& t : *curve) {
      if (!t.is_number()) {
        error = where + "/t_curve: expected an array of numbers";
        return false;
      }
      out.t_curve.push_back(t.get<double>());
    }
  }
  return true;
}

}  // namespace

std::optional<design::DesignOutcome> read_design_outcome_json(std::string_view text, std::string& error) {
  const auto parsed = json_fields::parse_object(text, error);
  if (!parsed) return std::nullopt;
  design::DesignOutcome out;
  if (!read_design(*parsed, "", 2, out, error)) return std::nullopt;
  return out;
}

std::optional<ExperimentFile> read_experiment_json(std::string_view text, std::string& error) {
  const auto parsed = json_fields::parse_object(text, error);
  if (!parsed) return std::nullopt;
  const json& doc = *parsed;
  if (json_fields::string_or(doc, "format") != "swarm-mission-studio/experiment") {
    error = "not an experiment of the studio (\"format\" is not \"swarm-mission-studio/experiment\")";
    return std::nullopt;
  }
  ExperimentFile file;
  design::ExperimentSettings& s = file.settings;
  if (!field(doc, "", "arena", &json::is_string, "a string", file.header.arena, error) ||
      !field(doc, "", "objective", &json::is_string, "a string", file.header.objective, error) ||
      !field(doc, "", "designs_per_method", &json::is_number_integer, "an integer", s.designs, error) ||
      !field(doc, "", "iterations", &json::is_number_integer, "an integer", s.iterations, error) ||
      !field(doc, "", "budget", &json::is_number_integer, "an integer", s.budget, error) ||
      !field(doc, "", "evaluation_runs", &json::is_number_integer, "an integer", s.evaluation_runs, error) ||
      !field(doc, "", "seed", &json::is_number_unsigned, "an unsigned integer", s.seed, error) ||
      !field(doc, "", "stopped", &json::is_boolean, "true or false", file.result.stopped, error))
    return std::nullopt;
  // Experiments written before 2026-12-15 have no fingerprint.
  if (doc.contains("arena_digest") &&
      !field(doc, "", "arena_digest", &json::is_string, "a string", file.header.arena_digest, error))
    return std::nullopt;
  // Written before 2026-12-15: the features were the final ones; before 2026-12-15 the only
  // race test was the F-test.
  // Written before 2026-12-17: the features were those of the final state.
  if (!read_retired_settings(doc, file.retired, error) ||
      (!records_retired_features(doc) &&
       !named_setting(doc, "features", "final", design::feature_kind_named, "a feature kind of the studio", s.features, error)) ||
      !read_features_over(doc, s, error) ||
      !named_setting(doc, "test_type", "F-test", design::race_test_named, "irace's " + design::race_test_choices(), s.race_test, error))
    return std::nullopt;
  // Version 1 (before 2026-12-16): no incremental Demonstration-Cho, so none of its settings.
  int version = 1;
  if (doc.contains("version") && !field(doc, "", "version", &json::is_number_unsigned, "a version number", version, error))
    return std::nullopt;
  if (version >= 2) {
    if (!field(doc, "", "patience", &json::is_number_unsigned, "a count", s.patience, error)) return std::nullopt;
    // Written before restarts existed (2026-12-22): none.
    s.restarts = 0;
    if (doc.contains("restarts") && !field(doc, "", "restarts", &json::is_number_unsigned, "a count", s.restarts, error)) return std::nullopt;
    const auto epsilon = doc.find("epsilon");
    if (epsilon != doc.end() && epsilon->is_number()) {
      s.epsilon = epsilon->get<double>();
    } else if (epsilon == doc.end() || *epsilon != "demonstrations") {
      error = "/epsilon: expected a number, or \"demonstrations\" for their standard error";
      return std::nullopt;
    }
  }
  const auto read = [version](const json& d, const std::string& where, design::DesignOutcome& out, std::string& e) {
    return read_design(d, where, version, out, e);
  };
  if (!read_methods(doc, s.methods, error) || !json_fields::array_field(doc, "designs", read, file.result.designs, error) ||
      !read_in_progress(doc, version, file.result.in_progress, error) || !designs_within_methods(file, error))
    return std::nullopt;
  return file;
}

}  // namespace sms
