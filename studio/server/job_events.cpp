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
  }
  return view;
}

}  // namespace sms::server
