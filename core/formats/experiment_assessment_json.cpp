#include "core/formats/experiment_assessment_json.hpp"

#include <nlohmann/json.hpp>

namespace sms {

std::string write_experiment_assessment_json(const ExperimentAssessment& e) {
  using json = nlohmann::ordered_json;
  json doc{{"format", kExperimentAssessmentFormat}, {"version", 1},       {"arena", e.arena},
           {"objective", e.objective},            {"realities", e.realities}, {"runs", e.runs},
           {"first_seed", e.first_seed},          {"reality_digest", e.reality_digest}};
  json designs = json::array();
  for (const DesignAssessment& d : e.designs) {
    json pseudo = json::array();
    for (const sim::PseudoRealityScores& p : d.assessment.pseudo) pseudo.push_back(p.scores);
    designs.push_back({{"method", d.method},
                       {"design", d.design},
                       {"design_model", {{"median", d.assessment.design_median()}, {"scores", d.assessment.design}}},
                       {"pseudo_reality", {{"median", d.assessment.pseudo_median()}, {"scores", pseudo}}},
                       {"drop", d.assessment.drop()}});
  }
  doc["designs"] = std::move(designs);
  return doc.dump(1) + "\n";
}

}  // namespace sms
