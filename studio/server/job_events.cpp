// What a running job leaves in the store and on its topic (job_events.hpp).
#include "studio/server/job_events.hpp"

namespace sms::server {

namespace {

Json best_of(const Json& event) {
  if (event.contains("best_design"))
    return {{"fsm_config", event["best_design"]}, {"t", event["best_t"]}, {"true_score", event["best_true_score"]}};
  if (event.contains("elites") && !event["elites"].empty()) return event["elites"][0];
  return nullptr;
}

// Why a design ended, from its result: the end rule's name (an objective design's ends with its
// budget), the iterations a Demonstration-Cho design made and the runs it used.
Json ending_of(const std::string& result_json) {
  const Json result = Json::parse(result_json, nullptr, false);
  if (!result.is_object()) return nullptr;
  Json ending = Json::object();
  if (result.value("format", "") == "swarm-mission-studio/experiment" && result.contains("designs") && result["designs"].is_array()) {
    // An experiment ends when its every design is done (or when stopped).
    ending["end"] = result.value("stopped", false) ? "stopped" : "designs";
    ending["designs"] = result["designs"].size();
    std::int64_t runs = 0;
    for (const Json& d : result["designs"]) runs += d.value("runs", std::int64_t{0});
    ending["runs_used"] = runs;
    return ending;
  }
  if (result.contains("end")) {
    ending["end"] = result["end"];
    if (result.contains("t_curve") && result["t_curve"].is_array() && !result["t_curve"].empty())
      ending["iterations"] = static_cast<int>(result["t_curve"].size()) - 1;
  } else {
    ending["end"] = result.value("stopped", false) ? "stopped" : "budget";
  }
  if (result.contains("runs_used")) ending["runs_used"] = result["runs_used"];
  else if (result.contains("budget_used")) ending["runs_used"] = result["budget_used"];
  return ending;
}

}  // namespace

std::string topic_of(std::int64_t id) { return "job:" + std::to_string(id); }

Json job_view(const store::JobRecord& r, const std::vector<store::JobEvent>* events) {
  Json view{{"id", r.id},
            {"method", r.spec.method},
            {"arena_id", r.spec.arena_id},
            {"arena_revision", r.spec.arena_revision},
            {"settings", Json::parse(r.spec.settings_json)},
            {"status", r.status},
            {"error", r.error},
            {"created_at", r.created_at},
            {"started_at", r.started_at},
            {"finished_at", r.finished_at},
            {"progress", {{"used", r.progress_used}, {"planned", r.progress_planned}}},
            {"event_count", r.event_count},
            {"restarted_from", r.spec.restarted_from ? Json(*r.spec.restarted_from) : Json(nullptr)}};
  if (events) {
    Json list = Json::array();
    for (const auto& e : *events) list.push_back({{"seq", e.seq}, {"event", Json::parse(e.json)}});
    view["best"] = events->empty() ? Json(nullptr) : best_of(list.back()["event"]);
    view["events"] = list;
    view["has_result"] = r.result_json.has_value();
    view["ending"] = r.result_json ? ending_of(*r.result_json) : Json(nullptr);
  }
  return view;
}

}  // namespace sms::server
