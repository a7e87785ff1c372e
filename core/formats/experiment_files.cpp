#include "core/formats/experiment_files.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/formats/number_text.hpp"

namespace sms {

namespace {

// A CSV field: quoted, with its quotes doubled (controllers contain spaces, never commas).
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string write_experiment_scores_csv(const design::ExperimentResult& result) {
  std::string out = "method,design,seed,score,controller\n";
  for (const auto& d : result.designs)
    out += d.method + "," + std::to_string(d.design) + "," + std::to_string(d.seed) + "," + format_number(d.score) + "," +
           quoted(d.controller) + "\n";
  return out;
}

std::string write_experiment_t_curves_csv(const design::ExperimentResult& result) {
  std::string out = "design,iteration,t,best_t\n";
  for (const auto& d : result.designs) {
    double best = 0;
    for (std::size_t i = 0; i < d.t_curve.size(); ++i) {
      best = i == 0 ? d.t_curve[i] : std::min(best, d.t_curve[i]);
      out += std::to_string(d.design) + "," + std::to_string(i) + "," + format_number(d.t_curve[i]) + "," + format_number(best) + "\n";
    }
  }
  return out;
}

std::string write_experiment_json(const design::ExperimentResult& result, const design::ExperimentSettings& s,
                                  const std::string& arena, const std::string& objective) {
  nlohmann::ordered_json out{{"format", "swarm-mission-studio/experiment"},
                             {"version", 1},
                             {"arena", arena},
                             {"objective", objective},
                             {"designs_per_method", s.designs},
                             {"iterations", s.iterations},
                             {"budget", s.budget},
                             {"evaluation_runs", s.evaluation_runs},
                             {"seed", s.seed},
                             {"stopped", result.stopped}};
  nlohmann::ordered_json designs = nlohmann::ordered_json::array();
  for (const auto& d : result.designs) {
    nlohmann::ordered_json item{{"method", d.method}, {"design", d.design}, {"seed", d.seed}, {"score", d.score},
                                {"controller", d.controller}};
    if (!d.t_curve.empty()) item["t_curve"] = d.t_curve;
    designs.push_back(item);
  }
  out["designs"] = designs;
  return out.dump(1) + "\n";
}

}  // namespace sms
