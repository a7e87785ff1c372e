#include "studio/server/assessment_jobs.hpp"

#include <algorithm>
#include <chrono>

#include "studio/server/assess_service.hpp"

namespace sms::server {

namespace {

std::string topic_of(std::int64_t id) { return "assessment:" + std::to_string(id); }

}  // namespace

struct AssessmentJobs::Job {
  std::int64_t id = 0;
  std::string status = "running";  // running, finished, cancelled, failed
  int used = 0, planned = 0;
  Json request;
  Json result;  // the assessment, once finished
  std::string error;
  std::atomic<bool> stop{false};
  std::thread worker;
  std::chrono::steady_clock::time_point last_publish{};
};

AssessmentJobs::AssessmentJobs(ArenaService& arenas, SimulateLimits limits, Publisher publish)
    : arenas_(arenas), limits_(limits), publish_(std::move(publish)) {}

AssessmentJobs::~AssessmentJobs() {
  std::map<std::int64_t, std::shared_ptr<Job>> jobs;
  {
    std::lock_guard lock(mutex_);
    jobs = jobs_;
  }
  for (auto& [id, job] : jobs) job->stop = true;
  for (auto& [id, job] : jobs)
    if (job->worker.joinable()) job->worker.join();
}

Json AssessmentJobs::view(const Job& job) const {
  Json out{{"id", job.id},
           {"status", job.status},
           {"topic", topic_of(job.id)},
           {"progress", {{"used", job.used}, {"planned", job.planned}}},
           {"request", job.request}};
  if (!job.error.empty()) out["error"] = job.error;
  if (job.status == "finished") out["result"] = job.result;
  return out;
}

Json AssessmentJobs::start(const Json& body) {
  // A job may be larger than a synchronous assessment: its thread is its own.
  PreparedAssessment prepared = prepare_assessment(body, arenas_, limits_, limits_.max_runs * 100);
  std::lock_guard lock(mutex_);
  const auto running = std::count_if(jobs_.begin(), jobs_.end(), [](const auto& j) { return j.second->status == "running"; });
  if (running >= kMostRunning)
    throw ApiError(503, "busy", std::to_string(running) + " assessments are running: try again when one has ended");
  auto job = std::make_shared<Job>();
  job->id = next_id_++;
  job->planned = (prepared.settings.realities + 1) * prepared.settings.runs;
  job->request = body;
  if (job->request.contains("arena")) job->request.erase("arena");  // the view names the request, not the whole arena
  if (job->request.contains("model")) job->request["model"] = "given";
  prepared.settings.stop = &job->stop;
  prepared.settings.on_run = [this, raw = job.get()](int done, int total) {
    const auto now = std::chrono::steady_clock::now();
    {
      std::lock_guard lock(mutex_);
      raw->used = std::max(raw->used, done);
      if (now - raw->last_publish < std::chrono::milliseconds(200) && done < total) return;
      raw->last_publish = now;
    }
    // Outside the lock: the hub asks topic_view() with its own lock held.
    publish_(topic_of(raw->id), {{"type", "assessment.progress"}, {"topic", topic_of(raw->id)}, {"used", done}, {"planned", total}});
  };
  jobs_[job->id] = job;
  job->worker = std::thread([this, job, p = std::make_shared<PreparedAssessment>(std::move(prepared))] {
    std::string status = "finished", error;
    Json result;
    try {
      result = run_assessment(*p);
    } catch (const sim::AssessmentStopped&) {
      status = "cancelled";
    } catch (const std::exception& e) {
      status = "failed";
      error = e.what();
    }
    Json message;
    {
      std::lock_guard lock(mutex_);
      job->status = status;
      job->error = error;
      job->result = std::move(result);
      message = view(*job);
    }
    message["type"] = "assessment.status";
    publish_(topic_of(job->id), message);
  });
  forget_old();
  return view(*job);
}

// Ended assessments beyond the newest kKept go; their threads have ended, so joining is quick.
void AssessmentJobs::forget_old() {
  std::size_t ended = 0;
  for (auto it = jobs_.rbegin(); it != jobs_.rend(); ++it) {
    if (it->second->status == "running") continue;
    if (++ended <= kKept) continue;
    if (it->second->worker.joinable()) it->second->worker.join();
    jobs_.erase(std::next(it).base());
    return;  // one at a time: at most one is over the limit after each start
  }
}

Json AssessmentJobs::get(std::int64_t id) const {
  std::lock_guard lock(mutex_);
  const auto it = jobs_.find(id);
  if (it == jobs_.end()) throw ApiError(404, "not_found", "there is no assessment " + std::to_string(id) + " (assessments last until the server stops)");
  return view(*it->second);
}

Json AssessmentJobs::cancel(std::int64_t id) {
  std::lock_guard lock(mutex_);
  const auto it = jobs_.find(id);
  if (it == jobs_.end()) throw ApiError(404, "not_found", "there is no assessment " + std::to_string(id));
  if (it->second->status != "running") throw ApiError(409, "not_running", "assessment " + std::to_string(id) + " is " + it->second->status);
  it->second->stop = true;
  return view(*it->second);
}

std::optional<Json> AssessmentJobs::topic_view(const std::string& topic) const {
  const std::string prefix = "assessment:";
  if (topic.rfind(prefix, 0) != 0) return std::nullopt;
  try {
    const std::int64_t id = std::stoll(topic.substr(prefix.size()));
    Json v = get(id);
    v["type"] = "assessment.status";
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace sms::server
