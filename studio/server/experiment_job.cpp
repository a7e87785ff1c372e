// An experiment job (experiment_job.hpp).
#include "studio/server/experiment_job.hpp"

#include "core/formats/arena_json.hpp"
#include "core/formats/experiment_files.hpp"
#include "core/formats/text_digest.hpp"

namespace sms::server {

namespace {

// Each finished design becomes an event; the runs of the designs run here are the job's progress.
class ExperimentEvents final : public design::ExperimentProgress {
 public:
  explicit ExperimentEvents(JobObserver& observer) : observer_(observer) {}
  void on_design(const design::ExperimentResult& so_far, int) override { observer_.record(write_design_outcome_json(so_far.designs.back())); }
  void on_runs(int used, int planned) override { observer_.on_progress(used, planned); }

 private:
  JobObserver& observer_;
};

ExperimentHeader header_of(const Arena& arena) {
  return {arena.mission.name, arena.mission.objective, text_digest(write_arena_json(arena))};
}

}  // namespace

DesignEnd run_experiment_job(const Arena& arena, const JobSettings& s, exec::Evaluator& pool, JobObserver& observer,
                             const std::vector<design::DesignOutcome>& earlier) {
  const design::ExperimentSettings settings = experiment_settings(s);
  // The designs taken over come first in the new job's history, as a restarted
  // Demonstration-Cho job's iterations do.
  for (const design::DesignOutcome& d : earlier) observer.record(write_design_outcome_json(d));
  ExperimentEvents events(observer);
  design::ExperimentResult result;
  try {
    result = design::run_experiment(arena, pool, settings, &events, earlier);
  } catch (const std::invalid_argument& e) {
    throw ApiError(422, "invalid_job", e.what(), "/arena_id");
  }
  return {write_experiment_json(result, settings, header_of(arena)), result.stopped};
}

std::vector<design::DesignOutcome> experiment_designs(std::int64_t id, const std::vector<store::JobEvent>& events) {
  std::vector<design::DesignOutcome> designs;
  for (const store::JobEvent& stored : events) {
    std::string error;
    auto design = read_design_outcome_json(stored.json, error);
    if (!design)
      throw ApiError(500, "internal_error", "event " + std::to_string(stored.seq) + " of job " + std::to_string(id) + " does not read: " + error);
    designs.push_back(std::move(*design));
  }
  return designs;
}

std::string experiment_json_of(const store::JobRecord& record, const std::vector<store::JobEvent>& events) {
  const std::string id = std::to_string(record.id);
  if (record.spec.method != "experiment")
    throw ApiError(422, "not_an_experiment", "job " + id + " is a design, not an experiment: it has one design to show, not box plots");
  if (record.result_json) return *record.result_json;
  if (events.empty()) throw ApiError(409, "no_design", "job " + id + " has no finished design yet");
  const JobSettings s = parse_settings(record.spec.method, Json::parse(record.spec.settings_json), true);
  design::ExperimentResult so_far;
  so_far.designs = experiment_designs(record.id, events);
  return write_experiment_json(so_far, experiment_settings(s), header_of(job_arena(record.spec.arena_json, s)));
}

}  // namespace sms::server
