#pragma once
// An experiment job (method "experiment"): the protocol of thesis chapter 7 on the job's arena,
// K designs per method, each finished design stored and published as an event; its result is
// the experiment.json `studio experiment` writes, which render-boxplot and render-tplot read.
#include <string>
#include <vector>

#include "core/arena/arena.hpp"
#include "core/design/experiment.hpp"
#include "core/exec/evaluator.hpp"
#include "studio/server/job_events.hpp"
#include "studio/server/job_runs.hpp"
#include "studio/server/job_settings.hpp"
#include "studio/store/studio_store.hpp"

namespace sms::server {

// Runs the designs `earlier` does not hold (the finished designs of the job this one goes on
// from); a stop leaves the designs finished so far, marked stopped.
DesignEnd run_experiment_job(const Arena& arena, const JobSettings& s, exec::Evaluator& pool, JobObserver& observer,
                             const std::vector<design::DesignOutcome>& earlier);

// The finished designs an experiment job's events hold, in the order they finished. Throws
// ApiError (500) when a stored event does not read.
std::vector<design::DesignOutcome> experiment_designs(std::int64_t id, const std::vector<store::JobEvent>& events);

// The experiment as experiment.json: the job's result once it has one, before that its
// finished designs so far. Throws ApiError: 422 for a job of another method, 409 before its first design.
std::string experiment_json_of(const store::JobRecord& record, const std::vector<store::JobEvent>& events);

}  // namespace sms::server
