#include "studio/server/job_manager.hpp"

#include <chrono>
#include <cmath>

#include "core/arena/validation.hpp"
#include "core/control/pfsm_simplify.hpp"
#include "core/design/demonstration_cho.hpp"
#include "core/design/held_out.hpp"
#include "core/formats/json_fields.hpp"
#include "core/design/objective_design.hpp"
#include "core/exec/thread_pool_evaluator.hpp"
#include "core/formats/arena_json.hpp"
#include "core/formats/design_json.hpp"
#include "core/formats/number_text.hpp"
#include "core/formats/retired_settings_json.hpp"
#include "core/formats/text_digest.hpp"
#include "core/missions/catalog.hpp"
#include "studio/server/launched_design.hpp"
#include "studio/store/run_cache_store.hpp"

namespace sms::server {

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

struct JobSettings {
  std::string method;
  int budget = 1000;
  int iterations = 10;
  std::uint64_t seed = 0;
  std::string features = "final";
  std::string features_over = "end";  // a new job's: its protocol's default (parse_settings)
  std::string test_type = "F-test";  // chocolate, demo-cho: irace's race test
  double length_s = 0;  // 0: the arena's
  int evaluate = 0;     // held-out runs of the final controller (studio design --evaluate)
  std::uint64_t evaluate_seed = 100000;
  // demo-cho: the protocol, and the incremental protocol's settings (studio design has their meaning).
  std::string protocol = "incremental";
  int patience = design::DemoChoSettings{}.patience;
  int restarts = design::DemoChoSettings{}.restarts;
  std::optional<double> epsilon;
  // A stored job's settings that this studio no longer runs: its views work, a restart is refused.
  std::vector<design::RetiredSetting> retired;

  Json to_json() const {
    Json out{{"budget", budget}, {"seed", seed}, {"length_s", length_s}};
    if (method == "demo-cho") {
      out["iterations"] = iterations;
      out["features"] = features;
      out["features_over"] = features_over;
      out["protocol"] = protocol;
      if (protocol == "incremental") {
        out["patience"] = patience;
        out["restarts"] = restarts;
        if (epsilon) out["epsilon"] = *epsilon;
      }
    }
    if (method != "evostick") out["test_type"] = test_type;
    if (evaluate > 0) {
      out["evaluate"] = evaluate;
      out["evaluate_seed"] = evaluate_seed;
    }
    return out;
  }
};

namespace {

std::int64_t integer_field(const Json& body, const char* name, std::int64_t fallback, std::int64_t low, std::int64_t high) {
  const auto it = body.find(name);
  if (it == body.end()) return fallback;
  const std::string path = std::string("/") + name;
  if (!it->is_number_integer()) throw ApiError(422, "invalid_job", std::string(name) + " must be an integer", path);
  const std::int64_t v = it->get<std::int64_t>();
  if (v < low || v > high)
    throw ApiError(422, "invalid_job", std::string(name) + " must be in " + std::to_string(low) + " .. " + std::to_string(high), path);
  return v;
}

// A string setting that must be one of `names`.
std::string named_field(const Json& body, const char* name, const std::string& fallback, const std::vector<std::string>& names) {
  const auto it = body.find(name);
  if (it == body.end()) return fallback;
  if (it->is_string() && std::find(names.begin(), names.end(), it->get<std::string>()) != names.end()) return it->get<std::string>();
  std::string choices;
  for (std::size_t k = 0; k < names.size(); ++k) choices += (k ? k + 1 == names.size() ? " or \"" : ", \"" : "\"") + names[k] + "\"";
  throw ApiError(422, "invalid_job", std::string(name) + " must be " + choices, std::string("/") + name);
}

// The retired settings a stored job records into s.retired; a new job that names one is refused,
// saying what the studio runs instead.
void read_retired(const Json& body, bool stored, JobSettings& s) {
  if (!stored) {
    for (const char* key : {"warm_start", "progress", "stall_growth"})
      if (body.contains(key))
        throw ApiError(422, "invalid_job",
                       std::string(key) + " is no longer a job setting: every incremental design continues the last race, counts any lower t "
                                          "as progress and gives each iteration its budget (the studio at commit " +
                           std::string(design::kRetiredSettingsCommit) + " ran the others)",
                       std::string("/") + key);
    if (records_retired_features(body))
      throw ApiError(422, "invalid_job", "features must be " + design::feature_kind_choices() + " (final-inside was retired)", "/features");
    return;
  }
  std::string error;
  if (!read_retired_settings(body, s.retired, error)) throw ApiError(500, "internal_error", "a stored job's settings do not read: " + error);
}

// A job's settings from its request, or from the store (`stored`: a Demonstration-Cho job
// stored without a protocol was made before there was another than the thesis's).
JobSettings parse_settings(const std::string& method, const Json& body, bool stored = false) {
  JobSettings s;
  s.method = method;
  s.protocol = named_field(body, "protocol", stored ? "thesis" : "incremental", design::demo_cho_protocol_names());
  read_retired(body, stored, s);
  s.patience = static_cast<int>(integer_field(body, "patience", s.patience, 0, 10'000));
  // Stored jobs made before restarts existed (2026-12-22) had none.
  s.restarts = static_cast<int>(integer_field(body, "restarts", stored ? 0 : s.restarts, 0, 10'000));
  if (const auto it = body.find("epsilon"); it != body.end()) {
    if (!it->is_number() || it->get<double>() < 0 || !std::isfinite(it->get<double>()))
      throw ApiError(422, "invalid_job", "epsilon must be a number >= 0 (absent: the demonstrations' standard error)", "/epsilon");
    s.epsilon = it->get<double>();
  }
  s.budget = static_cast<int>(integer_field(body, "budget", s.budget, 10, 10'000'000));
  s.iterations = static_cast<int>(integer_field(body, "iterations", s.iterations, 1, 10'000));
  s.seed = static_cast<std::uint64_t>(integer_field(body, "seed", 0, 0, std::numeric_limits<std::int64_t>::max()));
  if (const auto it = body.find("features"); it != body.end() && !records_retired_features(body)) {
    if (!it->is_string() || !design::feature_kind_named(it->get<std::string>()))
      throw ApiError(422, "invalid_job", "features must be " + design::feature_kind_choices(), "/features");
    s.features = it->get<std::string>();
  }
  // Stored jobs made before features over the run existed (2026-12-17) took the final state's.
  // A new job's default is the arena's (create), this one the protocol's for demonstrations that hold throughout.
  const std::string timing =
      stored ? "end"
             : std::string(design::feature_timing_name(design::default_features_over(*design::demo_cho_protocol_named(s.protocol),
                                                                                     DemonstrationHold::Throughout)));
  s.features_over = named_field(body, "features_over", timing, design::feature_timing_names());
  if (const auto it = body.find("test_type"); it != body.end()) {
    if (!it->is_string() || !design::race_test_named(it->get<std::string>()))
      throw ApiError(422, "invalid_job", "test_type must be one of " + design::race_test_choices(), "/test_type");
    s.test_type = it->get<std::string>();
  }
  if (const auto it = body.find("length_s"); it != body.end()) {
    if (!it->is_number() || it->get<double>() < 0 || it->get<double>() > 3600)
      throw ApiError(422, "invalid_job", "length_s must be a number of seconds in 0 .. 3600 (0: the arena's)", "/length_s");
    s.length_s = it->get<double>();
  }
  s.evaluate = static_cast<int>(integer_field(body, "evaluate", 0, 0, 100'000));
  s.evaluate_seed = static_cast<std::uint64_t>(
      integer_field(body, "evaluate_seed", static_cast<std::int64_t>(s.evaluate_seed), 0, std::numeric_limits<std::int64_t>::max() - 100'000));
  return s;
}

// The arena a job runs in, with the settings' overrides, checked for what the method needs.
Arena job_arena(const std::string& arena_json, const JobSettings& s) {
  ArenaReadResult read = read_arena_json(arena_json);
  if (!read.arena) throw ApiError(422, "invalid_arena", "the stored arena does not read", "/arena_id");
  Arena arena = *read.arena;
  if (s.length_s > 0) arena.mission.length_s = s.length_s;
  for (const Problem& p : validate(arena))
    if (p.severity == Severity::Error) throw ApiError(422, "invalid_arena", "the arena is invalid: " + p.message, p.path);
  if (s.method == "demo-cho") {
    if (arena.demonstrations.empty())
      throw ApiError(422, "invalid_job", "the arena has no demonstration; Demonstration-Cho learns from them", "/arena_id");
    for (std::size_t k = 0; k < arena.demonstrations.size(); ++k)
      if (static_cast<int>(arena.demonstrations[k].robots.size()) != arena.mission.robots)
        throw ApiError(422, "invalid_job",
                       "demonstration '" + arena.demonstrations[k].name + "' places " + std::to_string(arena.demonstrations[k].robots.size()) +
                           " robots but the mission has " + std::to_string(arena.mission.robots),
                       "/demonstrations/" + std::to_string(k));
  } else if (!missions::find_objective(arena.mission.objective)) {
    throw ApiError(422, "invalid_job",
                   arena.mission.objective.empty() ? "the arena names no objective: " + s.method + " designs for one"
                                                   : "unknown objective '" + arena.mission.objective + "'",
                   "/mission/objective");
  }
  if (s.evaluate > 0 && !missions::find_objective(arena.mission.objective)) {
    throw ApiError(422, "invalid_job", "evaluate scores the design on the arena's objective, and the arena has none it knows",
                   "/evaluate");
  }
  return arena;
}

Json best_of(const Json& event) {
  if (event.contains("best_design"))
    return {{"fsm_config", event["best_design"]}, {"t", event["best_t"]}, {"true_score", event["best_true_score"]}};
  if (event.contains("elites") && !event["elites"].empty()) return event["elites"][0];
  return nullptr;
}

std::string topic_of(std::int64_t id) { return "job:" + std::to_string(id); }

}  // namespace

// Turns the design's callbacks into stored, published events and throttled progress.
class JobObserver final : public design::DesignObserver, public design::DemoChoObserver {
 public:
  JobObserver(store::StudioStore& store, const JobManager::Publisher& publish, std::int64_t id, exec::ControllerKind kind)
      : store_(store), publish_(publish), id_(id), kind_(kind) {}

  void on_progress(int used, int planned) override {
    used_ = used;
    planned_ = planned;
    const auto now = Clock::now();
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
  Clock::time_point last_publish_{}, last_store_{};
  const exec::RunCache* runs_ = nullptr;
  store::RunCacheFile* runs_file_ = nullptr;
};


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
      (*method_it != "chocolate" && *method_it != "evostick" && *method_it != "demo-cho"))
    throw ApiError(422, "invalid_job", "method must be \"demo-cho\", \"chocolate\" or \"evostick\"", "/method");
  const std::string method = method_it->get<std::string>();
  const auto arena_it = body.find("arena_id");
  if (arena_it == body.end() || !arena_it->is_number_integer())
    throw ApiError(422, "invalid_job", "arena_id must name a stored arena", "/arena_id");
  for (const auto& [key, value] : body.items()) {
    // The retired warm_start, progress and stall_growth get parse_settings' word on what replaced them.
    static const std::vector<std::string> known = {"method",   "arena_id",   "budget",        "iterations",   "seed",
                                                   "features", "length_s",   "evaluate",      "evaluate_seed", "test_type",
                                                   "protocol", "patience",   "epsilon",       "features_over", "restarts",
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
  return job_view(record, &none);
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

Json JobManager::list() {
  Json items = Json::array();
  for (const auto& r : store_.jobs()) items.push_back(job_view(r, nullptr));
  return {{"jobs", items}};
}

Json JobManager::get(std::int64_t id) {
  const auto record = store_.job(id);
  if (!record) throw ApiError(404, "not_found", "there is no job " + std::to_string(id));
  const auto events = store_.job_events(id);
  return job_view(*record, &events);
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

JobManager::DemoChoView JobManager::demo_cho_view(std::int64_t id) {
  const auto record = store_.job(id);
  if (!record) throw ApiError(404, "not_found", "there is no job " + std::to_string(id));
  if (record->spec.method != "demo-cho")
    throw ApiError(422, "not_demo_cho", "job " + std::to_string(id) + " designs for an objective; only Demonstration-Cho learns a reward");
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
  h.messages.push_back({{"type", "job.status"}, {"topic", topic_of(id)}, {"job", job_view(*record, &events)}});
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
  Json view = job_view(*record, &events);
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
    run_job(id);
    std::lock_guard lock(mutex_);
    running_.erase(id);
  }
}

// What a design leaves: its result (the partial one when stopped) and whether it was stopped.
struct DesignEnd {
  std::string result_json;
  bool stopped = false;
};

namespace {

// The context of a design's result, with the held-out score when the job asks for one and the
// design ran to its end. A stop during the scoring leaves the result without it.
DesignContext finish_context(const Arena& arena, const JobSettings& s, double seconds, exec::Evaluator& pool, exec::ControllerKind kind,
                             const std::string& controller, bool& stopped) {
  const std::string arena_json = write_arena_json(arena);
  return {arena.mission.name,
          arena.mission.objective,
          s.seed,
          seconds,
          design::score_finished_design(pool, kind, controller, s.evaluate, s.evaluate_seed, stopped),
          text_digest(arena_json),
          kind == exec::ControllerKind::Pfsm ? control::simplified_fsm_config(controller, arena) : std::nullopt,
          arena_json};
}

design::DemoChoSettings demo_cho_settings(const Arena& arena, const JobSettings& s) {
  design::DemoChoSettings d;
  d.iterations = s.iterations;
  d.budget_per_iteration = s.budget;
  d.features = *design::feature_kind_named(s.features);  // parse_settings checked the names
  d.features_over = *design::feature_timing_named(s.features_over);
  d.seed = s.seed;
  d.race_test = *design::race_test_named(s.test_type);
  d.protocol = *design::demo_cho_protocol_named(s.protocol);
  d.patience = s.patience;
  d.restarts = s.restarts;
  d.epsilon = s.epsilon;
  if (const auto* info = missions::find_objective(arena.mission.objective)) d.objective_direction = info->direction;
  return d;
}

int position_samples(const JobSettings& s) {
  return s.method == "demo-cho" ? design::position_samples(*design::feature_timing_named(s.features_over)) : 1;
}

exec::RunScope run_scope(const Arena& arena, const JobSettings& s) {
  return {text_digest(write_arena_json(arena)), arena.mission.length_s, arena.mission.robots, position_samples(s)};
}

// `earlier`: the events of the job this one goes on from, and the runs it had made; `runs_file`,
// where this job saves its runs (empty: nowhere).
DesignEnd run_in_process(const Arena& arena, const JobSettings& s, exec::Evaluator& pool, JobObserver& observer,
                         const design::DemoChoResult* earlier, exec::RunCache* earlier_runs, const std::filesystem::path& runs_file) {
  const missions::ObjectiveInfo* info = missions::find_objective(arena.mission.objective);
  const auto start = Clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  if (s.method == "demo-cho") {
    const design::DemoChoSettings d = demo_cho_settings(arena, s);
    exec::RunCache runs = earlier_runs ? std::move(*earlier_runs) : exec::RunCache(run_scope(arena, s));
    if (earlier) {
      design::check_resumable(arena, pool, d, *earlier, &runs);
      // The new job's history is the whole t-curve: the earlier job's events come first.
      for (const design::DemoChoEvent& e : earlier->events) observer.on_event(e);
    }
    std::optional<store::RunCacheFile> file;
    std::string ignored;
    if (d.protocol == design::DemoChoProtocol::Incremental && !runs_file.empty() && file.emplace(runs_file).start(runs, ignored))
      observer.keep_runs(&runs, &*file);
    const design::DemoChoResult r = design::demonstration_cho(arena, pool, d, &observer, earlier, &runs);
    observer.keep_runs(nullptr, nullptr);
    bool stopped = r.stopped;
    const DesignContext context = finish_context(arena, s, seconds(), pool, exec::ControllerKind::Pfsm, r.best_design, stopped);
    return {write_demo_cho_json(r, d, context), stopped};
  }
  const design::DesignSettings d{s.budget, s.seed, info->direction, *design::race_test_named(s.test_type)};
  const design::DesignResult r =
      s.method == "chocolate" ? design::design_chocolate(pool, d, &observer) : design::design_evostick(pool, d, &observer);
  bool stopped = r.stopped;
  const DesignContext context = finish_context(arena, s, seconds(), pool, r.kind, r.best.controller, stopped);
  return {write_design_json(r, context), stopped};
}

// `LAUNCH... studio design - --json-lines ...`: the arena goes in on stdin (mpirun hands it
// to rank 0, wherever that runs), events and the result come back as JSON lines.
std::vector<std::string> launch_words(const JobOptions& options, const JobSettings& s) {
  std::vector<std::string> argv = options.launch;
  for (const std::string& word : {options.studio_binary, std::string("design"), std::string("-"), std::string("--json-lines"),
                                  std::string("--method"), s.method, std::string("--budget"), std::to_string(s.budget),
                                  std::string("--seed"), std::to_string(s.seed)})
    argv.push_back(word);
  if (s.method == "demo-cho") {
    for (const std::string& word : {std::string("--iterations"), std::to_string(s.iterations), std::string("--features"), s.features,
                                    std::string("--features-over"), s.features_over, std::string("--protocol"), s.protocol})
      argv.push_back(word);
    if (s.protocol == "incremental") {
      for (const std::string& word : {std::string("--patience"), std::to_string(s.patience), std::string("--restarts"), std::to_string(s.restarts)})
        argv.push_back(word);
      if (s.epsilon) {
        argv.push_back("--epsilon");
        argv.push_back(format_number(*s.epsilon));
      }
    }
  }
  if (s.method != "evostick") {
    argv.push_back("--test-type");
    argv.push_back(s.test_type);
  }
  if (s.evaluate > 0) {
    for (const std::string& word : {std::string("--evaluate"), std::to_string(s.evaluate), std::string("--evaluate-seed"),
                                    std::to_string(s.evaluate_seed)})
      argv.push_back(word);
  }
  if (options.threads_per_job > 0) {
    argv.push_back("--threads");
    argv.push_back(std::to_string(options.threads_per_job));
  }
  return argv;
}

std::string describe_end(const LaunchedDesign::Ended& end) {
  std::string how = end.signal ? "was killed by signal " + std::to_string(end.signal) : "exited with status " + std::to_string(end.exit_code);
  return "the launched design " + how + (end.stderr_tail.empty() ? "" : ": " + end.stderr_tail);
}

}  // namespace

// Makes a running design stoppable by cancel() and shutdown() for as long as it lives: declared
// after the design's pool or process, it is gone before them, however the design ends.
class JobManager::StopHook {
 public:
  StopHook(JobManager& jobs, std::int64_t id, std::function<void()> stop) : jobs_(jobs), id_(id) {
    std::lock_guard lock(jobs_.mutex_);
    Running& running = jobs_.running_[id_];
    running.stop = stop;
    if (jobs_.stopping_ || running.cancel_requested) stop();
  }
  ~StopHook() {
    std::lock_guard lock(jobs_.mutex_);
    jobs_.running_[id_].stop = nullptr;
  }
  StopHook(const StopHook&) = delete;
  StopHook& operator=(const StopHook&) = delete;

 private:
  JobManager& jobs_;
  std::int64_t id_;
};

namespace {

// One line of a launched design's stdout; anything that is not one of its JSON objects
// (mpirun's own words, a malformed line) is passed over.
void take_line(std::string_view line, JobObserver& observer, std::optional<std::string>& result) {
  const Json message = Json::parse(line, nullptr, false);
  if (message.is_discarded() || !message.is_object()) return;
  const std::string type = json_fields::string_or(message, "type");
  if (type == "progress" && message.contains("runs") && message["runs"].is_object()) {
    const Json& runs = message["runs"];
    observer.on_progress(static_cast<int>(json_fields::integer_or(runs, "used", 0)), static_cast<int>(json_fields::integer_or(runs, "planned", 0)));
  } else if (type == "event" && message.contains("event")) {
    observer.record(message["event"].dump());
  } else if (type == "result" && message.contains("result")) {
    result = message["result"].dump(1);
  }
}

}  // namespace

DesignEnd JobManager::run_launched(std::int64_t id, const Arena& arena, const JobSettings& s, JobObserver& observer) {
  LaunchedDesign child(launch_words(options_, s), write_arena_json(arena));
  const StopHook hook(*this, id, [&child] { child.request_stop(); });
  std::optional<std::string> result;
  const LaunchedDesign::Ended end = child.run([&](std::string_view line) { take_line(line, observer, result); });
  const bool stopped = end.exit_code == 130;
  if ((end.exit_code != 0 && !stopped) || !result)
    throw std::runtime_error(result ? describe_end(end) : describe_end(end) + " (and gave no result)");
  return {*result, stopped};
}

DesignEnd JobManager::run_here(std::int64_t id, const Arena& arena, const JobSettings& s, JobObserver& observer, Earlier* earlier) {
  const missions::ObjectiveInfo* info = missions::find_objective(arena.mission.objective);
  exec::SimulationTarget target{arena, info ? arena.mission.objective : "", sim::settings_for(arena)};
  target.settings.position_samples = position_samples(s);
  exec::ThreadPoolEvaluator pool(target, options_.threads_per_job);
  const StopHook hook(*this, id, [&pool] { pool.request_stop(); });
  return run_in_process(arena, s, pool, observer, earlier ? &earlier->result : nullptr, earlier && earlier->runs ? &*earlier->runs : nullptr,
                        run_cache_path(id));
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
    // it starts over.
    auto earlier = options_.launch.empty() ? resumable_from(record->spec.restarted_from, s, arena) : std::nullopt;
    const DesignEnd end = options_.launch.empty() ? run_here(id, arena, s, observer, earlier ? &*earlier : nullptr)
                                                  : run_launched(id, arena, s, observer);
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
