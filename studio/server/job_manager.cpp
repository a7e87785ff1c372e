// Design jobs (job_manager.hpp): the queue and its workers, and the REST operations on jobs.
#include "studio/server/job_manager.hpp"

#include <algorithm>

#include "core/formats/design_json.hpp"
#include "core/formats/retired_settings_json.hpp"
#include "studio/server/experiment_job.hpp"
#include "studio/server/job_events.hpp"
#include "studio/server/job_runs.hpp"
#include "studio/server/job_settings.hpp"
#include "studio/store/run_cache_store.hpp"

namespace sms::server {


JobManager::JobManager(store::StudioStore& store, JobOptions options, Publisher publisher)
    : store_(store), options_(options), publisher_(std::move(publisher)) {
  for (int k = 0; k < std::max(1, options_.concurrent); ++k) workers_.emplace_back([this] { work(); });
}

JobManager::~JobManager() { shutdown(); }

void JobManager::shutdown() {
  std::vector<std::int64_t> never_started;
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
    for (auto& [id, running] : running_)
      if (running.stop) running.stop();
    never_started.assign(queue_.begin(), queue_.end());
    queue_.clear();
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
  for (std::int64_t id : never_started) store_.set_job_status(id, "interrupted", "the server stopped before the job started");
}

Json JobManager::create(const Json& body) {
  if (!body.is_object()) throw ApiError(400, "bad_request", "the body must be a JSON object");
  const auto method_it = body.find("method");
  if (method_it == body.end() || !method_it->is_string() ||
      (*method_it != "chocolate" && *method_it != "evostick" && *method_it != "demo-cho" && *method_it != "experiment"))
    throw ApiError(422, "invalid_job", "method must be \"demo-cho\", \"chocolate\", \"evostick\" or \"experiment\"", "/method");
  const std::string method = method_it->get<std::string>();
  const auto arena_it = body.find("arena_id");
  if (arena_it == body.end() || !arena_it->is_number_integer())
    throw ApiError(422, "invalid_job", "arena_id must name a stored arena", "/arena_id");
  for (const auto& [key, value] : body.items()) {
    // The retired warm_start, progress and stall_growth get parse_settings' word on what replaced them.
    static const std::vector<std::string> known = {"method",   "arena_id",   "budget",        "iterations",   "seed",
                                                   "features", "length_s",   "evaluate",      "evaluate_seed", "test_type",
                                                   "protocol", "patience",   "epsilon",       "features_over", "restarts",
                                                   "designs",  "methods",    "evaluation_runs", "robust",
                                                   "warm_start", "progress", "stall_growth"};
    if (std::find(known.begin(), known.end(), key) == known.end())
      throw ApiError(422, "invalid_job", "unknown field '" + key + "'", "/" + key);
  }
  const auto arena = store_.arena(arena_it->get<std::int64_t>());
  if (!arena) throw ApiError(422, "invalid_job", "there is no arena " + std::to_string(arena_it->get<std::int64_t>()), "/arena_id");
  JobSettings settings = parse_settings(method, body);
  const Arena checked = job_arena(arena->json, settings);
  // The incremental protocol's default timing is the demonstrations' own (mission.demonstrations_hold).
  if (!body.contains("features_over"))
    settings.features_over = design::feature_timing_name(
        design::default_features_over(*design::demo_cho_protocol_named(settings.protocol), checked.mission.demonstrations_hold));
  {
    std::lock_guard lock(mutex_);
    if (queue_.size() >= options_.max_queued)
      throw ApiError(503, "queue_full", std::to_string(queue_.size()) + " jobs are already waiting: try again later");
  }
  return enqueue(store_.create_job({method, arena->id, arena->revision, arena->json, settings.to_json().dump(), std::nullopt}));
}

Json JobManager::enqueue(const store::JobRecord& record) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(record.id);
  }
  wake_.notify_one();
  publish_status(record.id);
  const std::vector<store::JobEvent> none;
  return view_of(record, &none);
}

Json JobManager::view_of(const store::JobRecord& record, const std::vector<store::JobEvent>* events) {
  Json view = job_view(record, events);
  if (record.status != "queued") return view;
  std::lock_guard lock(mutex_);
  const auto it = std::find(queue_.begin(), queue_.end(), record.id);
  if (it == queue_.end()) return view;
  Json ahead = Json::array();
  for (const auto& [running, unused] : running_) ahead.push_back({{"id", running}, {"status", "running"}});
  for (auto q = queue_.begin(); q != it; ++q) ahead.push_back({{"id", *q}, {"status", "queued"}});
  view["queue_position"] = static_cast<int>(it - queue_.begin()) + 1;
  view["waits_for"] = ahead;
  return view;
}

// A job that starts moves every queued one up: their subscribers hear their new place.
void JobManager::publish_queue() {
  std::vector<std::int64_t> queued;
  {
    std::lock_guard lock(mutex_);
    queued.assign(queue_.begin(), queue_.end());
  }
  for (std::int64_t id : queued) publish_status(id);
}

Json JobManager::restart(std::int64_t id) {
  const auto old = store_.job(id);
  if (!old) throw ApiError(404, "not_found", "there is no job " + std::to_string(id));
  if (old->status == "queued" || old->status == "running" || old->status == "finished")
    throw ApiError(409, "not_restartable", "job " + std::to_string(id) + " is " + old->status + "; only an interrupted, cancelled or failed job restarts");
  if (const JobSettings s = parse_settings(old->spec.method, Json::parse(old->spec.settings_json), true); !s.retired.empty())
    throw ApiError(409, "not_restartable", "job " + std::to_string(id) + ": " + design::resume_refusal(s.retired));
  store::JobSpec spec = old->spec;
  spec.restarted_from = id;
  return enqueue(store_.create_job(spec));
}

Json JobManager::list(std::optional<std::int64_t> arena_id) {
  Json items = Json::array();
  for (const auto& r : store_.jobs()) {
    if (!arena_id) {
      items.push_back(view_of(r, nullptr));
      continue;
    }
    if (r.spec.arena_id != *arena_id) continue;
    // An arena's jobs are few: each is read whole, for why it ended and its best design.
    const auto record = store_.job(r.id);
    if (!record) continue;
    const auto events = store_.job_events(r.id);
    Json view = view_of(*record, &events);
    view.erase("events");
    items.push_back(view);
  }
  return {{"jobs", items}};
}

Json JobManager::get(std::int64_t id) {
  const auto record = store_.job(id);
  if (!record) throw ApiError(404, "not_found", "there is no job " + std::to_string(id));
  const auto events = store_.job_events(id);
  return view_of(*record, &events);
}

Json JobManager::cancel(std::int64_t id) {
  const auto record = store_.job(id);
  if (!record) throw ApiError(404, "not_found", "there is no job " + std::to_string(id));
  bool was_queued = false;
  {
    std::lock_guard lock(mutex_);
    if (const auto it = std::find(queue_.begin(), queue_.end(), id); it != queue_.end()) {
      queue_.erase(it);
      was_queued = true;
    } else if (const auto r = running_.find(id); r != running_.end()) {
      r->second.cancel_requested = true;
      if (r->second.stop) r->second.stop();
    }
  }
  if (was_queued) {
    store_.set_job_status(id, "cancelled", "cancelled before it started");
    publish_status(id);
    publish_queue();
  }
  return get(id);
}

std::string JobManager::result(std::int64_t id) {
  const auto record = store_.job(id);
  if (!record) throw ApiError(404, "not_found", "there is no job " + std::to_string(id));
  if (!record->result_json)
    throw ApiError(409, "no_result", "job " + std::to_string(id) + " is " + record->status + " and has no result yet");
  return *record->result_json;
}

Arena JobManager::arena_of(std::int64_t id) {
  const auto record = store_.job(id);
  if (!record) throw ApiError(404, "not_found", "there is no job " + std::to_string(id));
  return job_arena(record->spec.arena_json, parse_settings(record->spec.method, Json::parse(record->spec.settings_json), true));
}

std::string JobManager::best_pfsm(std::int64_t id, const std::string& evostick_lacks) {
  const Json job = get(id);
  if (job["method"] == "evostick") throw ApiError(422, "not_a_pfsm", "job " + std::to_string(id) + " designs an EvoStick " + evostick_lacks);
  if (job["method"] == "experiment")
    throw ApiError(422, "not_a_design", "job " + std::to_string(id) + " is an experiment: each of its designs' controllers is in its result");
  const Json& best = job["best"];
  if (!best.is_object() || !best.contains("fsm_config"))
    throw ApiError(409, "no_design", "job " + std::to_string(id) + " has no design yet");
  return best["fsm_config"].get<std::string>();
}

std::string JobManager::experiment_json(std::int64_t id) {
  const auto record = store_.job(id);
  if (!record) throw ApiError(404, "not_found", "there is no job " + std::to_string(id));
  return experiment_json_of(*record, store_.job_events(id));
}

JobManager::DemoChoView JobManager::demo_cho_view(std::int64_t id) {
  const auto record = store_.job(id);
  if (!record) throw ApiError(404, "not_found", "there is no job " + std::to_string(id));
  if (record->spec.method != "demo-cho")
    throw ApiError(422, "not_demo_cho", "job " + std::to_string(id) + (record->spec.method == "experiment" ? " is an experiment" : " designs for an objective") +
                                            "; only a Demonstration-Cho job shows the reward it learns");
  const JobSettings s = parse_settings(record->spec.method, Json::parse(record->spec.settings_json), true);
  for (const design::RetiredSetting& r : s.retired)
    if (r.option == "--features")
      throw ApiError(409, "retired_features", "job " + std::to_string(id) + " was made with " + design::describe(s.retired) +
                                                  ", features this studio no longer computes (the studio at commit " +
                                                  std::string(design::kRetiredSettingsCommit) + " draws its reward)");
  DemoChoView view{job_arena(record->spec.arena_json, s), *design::feature_kind_named(s.features), {}, {}};
  for (const store::JobEvent& stored : store_.job_events(id)) {
    std::string error;
    auto event = read_demo_cho_event_json(stored.json, error);
    if (!event) throw ApiError(500, "internal_error", "a stored event of job " + std::to_string(id) + " does not read: " + error);
    view.events.push_back(std::move(*event));
  }
  if (view.events.empty()) throw ApiError(409, "no_events", "job " + std::to_string(id) + " has no finished iteration yet");
  view.best_design = view.events.back().best_design;
  return view;
}

std::optional<JobManager::History> JobManager::history(std::int64_t id) {
  const auto record = store_.job(id);
  if (!record) return std::nullopt;
  const auto events = store_.job_events(id);
  History h;
  h.messages.push_back({{"type", "job.status"}, {"topic", topic_of(id)}, {"job", view_of(*record, &events)}});
  for (const auto& e : events) {
    h.messages.push_back({{"type", "job.event"}, {"topic", topic_of(id)}, {"seq", e.seq}, {"event", Json::parse(e.json)}});
    h.last_seq = e.seq;
  }
  return h;
}

void JobManager::publish_status(std::int64_t id) {
  const auto record = store_.job(id);
  if (!record) return;
  const auto events = store_.job_events(id);
  Json view = view_of(*record, &events);
  view.erase("events");
  publisher_(topic_of(id), {{"type", "job.status"}, {"topic", topic_of(id)}, {"job", view}}, 0);
}

void JobManager::work() {
  for (;;) {
    std::int64_t id = 0;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      id = queue_.front();
      queue_.pop_front();
      running_[id] = {};
    }
    publish_queue();
    run_job(id);
    {
      std::lock_guard lock(mutex_);
      running_.erase(id);
    }
    publish_queue();
  }
}

std::filesystem::path JobManager::run_cache_path(std::int64_t id) const {
  if (options_.run_cache_dir.empty()) return {};
  std::error_code ignored;
  std::filesystem::create_directories(options_.run_cache_dir, ignored);
  return options_.run_cache_dir / ("job-" + std::to_string(id) + ".runs");
}

// The t-curve the job `old` left, when a restart can go on from it: a Demonstration-Cho job
// whose every event carries its design's features (those of an older studio do not), and for
// the incremental protocol whose run cache is still there.
std::optional<JobManager::Earlier> JobManager::resumable_from(std::optional<std::int64_t> old, const JobSettings& settings,
                                                              const Arena& arena) const {
  if (!old) return std::nullopt;
  const auto record = store_.job(*old);
  if (record && record->spec.method == "experiment") {
    Earlier earlier;
    earlier.designs = experiment_designs(*old, store_.job_events(*old));
    return earlier;
  }
  if (!record || record->spec.method != "demo-cho") return std::nullopt;
  Earlier earlier;
  for (const store::JobEvent& stored : store_.job_events(*old)) {
    std::string error;
    auto event = read_demo_cho_event_json(stored.json, error);
    if (!event || event->features.empty()) return std::nullopt;
    earlier.result.events.push_back(std::move(*event));
  }
  if (earlier.result.events.empty()) return std::nullopt;
  // The runs of the irace run that was cut short count too; progress is stored once a second.
  earlier.result.runs_used = std::max<int>(earlier.result.events.back().runs_used, static_cast<int>(record->progress_used));
  if (settings.protocol == "incremental") {
    const std::filesystem::path path = run_cache_path(*old);
    std::string error;
    if (path.empty()) return std::nullopt;
    earlier.runs = store::read_run_cache_file(path, static_cast<std::size_t>(earlier.result.events.back().cache_runs), run_scope(arena, settings), error);
    if (!earlier.runs) return std::nullopt;
  }
  return earlier;
}

void JobManager::run_job(std::int64_t id) {
  const auto record = store_.job(id);
  if (!record) return;
  const Json settings_json = Json::parse(record->spec.settings_json);
  JobSettings s = parse_settings(record->spec.method, settings_json, true);
  std::string final_status = "finished", error;
  try {
    const Arena arena = job_arena(record->spec.arena_json, s);
    store_.set_job_status(id, "running");
    publish_status(id);
    const exec::ControllerKind kind = s.method == "evostick" ? exec::ControllerKind::Evostick : exec::ControllerKind::Pfsm;
    JobObserver observer(store_, publisher_, id, kind);
    // A launched design may run on another machine, where the earlier events are not at hand:
    // it starts over. An experiment always runs here.
    const bool launched = !options_.launch.empty() && s.method != "experiment";
    auto earlier = launched ? std::nullopt : resumable_from(record->spec.restarted_from, s, arena);
    const DesignEnd end = launched ? run_launched(id, arena, s, observer) : run_here(id, arena, s, observer, earlier ? &*earlier : nullptr);
    observer.flush();
    if (end.stopped) {
      std::lock_guard lock(mutex_);
      final_status = running_[id].cancel_requested ? "cancelled" : "interrupted";
      error = running_[id].cancel_requested ? "cancelled; the result holds the best design so far" : "the server stopped during the job";
    }
    store_.set_job_result(id, end.result_json);
  } catch (const ApiError& e) {
    final_status = "failed";
    error = e.what();
  } catch (const std::exception& e) {
    final_status = "failed";
    error = std::string("the design failed: ") + e.what();
  }
  store_.set_job_status(id, final_status, error);
  // A finished job is never restarted: its runs are not needed again.
  if (final_status == "finished" && !options_.run_cache_dir.empty()) {
    std::error_code ignored;
    std::filesystem::remove(run_cache_path(id), ignored);
  }
  publish_status(id);
}

}  // namespace sms::server
