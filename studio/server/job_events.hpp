#pragma once
// What a running job leaves in the store and on its WebSocket topic: each event stored, then
// published; progress throttled; and the JSON view of a job the REST API answers with.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "core/design/demonstration_cho.hpp"
#include "core/design/objective_design.hpp"
#include "core/exec/run_cache.hpp"
#include "core/formats/design_json.hpp"
#include "studio/server/job_manager.hpp"
#include "studio/store/run_cache_store.hpp"
#include "studio/store/studio_store.hpp"

namespace sms::server {

// "job:ID", the WebSocket topic of a job.
std::string topic_of(std::int64_t id);

// Turns the design's callbacks into stored, published events and throttled progress.
class JobObserver final : public design::DesignObserver, public design::DemoChoObserver {
 public:
  JobObserver(store::StudioStore& store, const JobManager::Publisher& publish, std::int64_t id, exec::ControllerKind kind)
      : store_(store), publish_(publish), id_(id), kind_(kind) {}

  void on_progress(int used, int planned) override {
    used_ = used;
    planned_ = planned;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_publish_ < std::chrono::milliseconds(200) && used < planned) return;
    last_publish_ = now;
    publish_(topic_of(id_), {{"type", "job.progress"}, {"topic", topic_of(id_)}, {"used", used}, {"planned", planned}}, 0);
    if (now - last_store_ >= std::chrono::seconds(1) || used >= planned) {
      last_store_ = now;
      store_.set_job_progress(id_, used, planned);
    }
  }
  void on_iteration(const design::DesignIteration& iteration) override { record(write_design_iteration_json(iteration, kind_)); }
  void on_event(const design::DemoChoEvent& event) override {
    // The runs an event counts are saved before it, so a restart finds them (or starts over).
    std::string error;
    if (runs_ && runs_file_ && !runs_file_->append(*runs_, error)) runs_file_ = nullptr;
    record(write_demo_cho_event_json(event));
  }
  // An incremental design's run cache, to save after every event (when `file` is given).
  void keep_runs(const exec::RunCache* runs, store::RunCacheFile* file) {
    runs_ = runs;
    runs_file_ = file;
  }
  void flush() { store_.set_job_progress(id_, used_, planned_); }
  // An event as JSON text: stored, then published.
  void record(const std::string& text) {
    const std::int64_t seq = store_.append_job_event(id_, text);
    publish_(topic_of(id_), {{"type", "job.event"}, {"topic", topic_of(id_)}, {"seq", seq}, {"event", Json::parse(text)}}, seq);
  }

 private:

  store::StudioStore& store_;
  const JobManager::Publisher& publish_;
  std::int64_t id_;
  exec::ControllerKind kind_;
  int used_ = 0, planned_ = 0;
  std::chrono::steady_clock::time_point last_publish_{}, last_store_{};
  const exec::RunCache* runs_ = nullptr;
  store::RunCacheFile* runs_file_ = nullptr;
};

// A job as the REST API shows it; with `events`, its history, its best design and, once it has a
// result, why it ended ("ending": the end rule, the iterations made, the runs used) too.
Json job_view(const store::JobRecord& r, const std::vector<store::JobEvent>* events);

}  // namespace sms::server
