#pragma once
// The server's durable state in one SQLite file (studio.sqlite under --data): arenas with every
// revision they went through, and design jobs with their progress events and results. Each
// public call is one transaction; a call that returns has committed.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "studio/store/sqlite.hpp"

namespace sms::store {

struct ArenaRecord {
  std::int64_t id = 0;
  std::string name;
  std::int64_t revision = 0;
  std::string json;  // the arena document (docs/formats.md section 1)
  std::string created_at, updated_at;  // ISO 8601, UTC
};

struct RevisionInfo {
  std::int64_t revision = 0;
  std::string change;  // what made it: "created", "patch added", ...
  std::string created_at;
};

// The result of a write that names the revision it expects.
enum class WriteStatus { Written, Stale, Missing };
struct ArenaWrite {
  WriteStatus status = WriteStatus::Missing;
  ArenaRecord record;  // the new record (Written) or the current one (Stale)
};

// An arena exported as .argos under a name the user chose ("Build" in the builder).
struct BuildRecord {
  std::string name;
  std::int64_t arena_id = 0;
  std::int64_t revision = 0;
  std::string argos;  // empty in listings
  std::string created_at;
};

struct JobSpec {
  std::string method;  // chocolate, evostick or demo-cho
  std::int64_t arena_id = 0;
  std::int64_t arena_revision = 0;
  std::string arena_json;     // the arena as it was when the job was created
  std::string settings_json;  // budget, iterations, seed, ... (docs/api.md)
  std::optional<std::int64_t> restarted_from;
};

struct JobRecord {
  std::int64_t id = 0;
  JobSpec spec;
  std::string status;  // queued, running, finished, cancelled, failed, interrupted
  std::string error;
  std::string created_at, started_at, finished_at;
  std::int64_t progress_used = 0, progress_planned = 0;
  std::optional<std::string> result_json;
  std::int64_t event_count = 0;
};

struct JobEvent {
  std::int64_t seq = 0;  // 1, 2, ... per job
  std::string json;
};

class StudioStore {
 public:
  // Creates the directory and the database when missing and brings the schema up to date.
  explicit StudioStore(const std::filesystem::path& data_dir);
  ~StudioStore();

  static constexpr int kSchemaVersion = 2;
  int schema_version();

  ArenaRecord create_arena(const std::string& name, const std::string& json, const std::string& change);
  std::optional<ArenaRecord> arena(std::int64_t id);
  std::optional<ArenaRecord> arena_at(std::int64_t id, std::int64_t revision);
  std::vector<ArenaRecord> arenas();  // without their json, newest first
  std::vector<RevisionInfo> revisions(std::int64_t id);
  // Writes revision expected + 1 only when the arena is at `expected`.
  ArenaWrite update_arena(std::int64_t id, std::int64_t expected, const std::string& name, const std::string& json,
                          const std::string& change);
  ArenaWrite delete_arena(std::int64_t id, std::int64_t expected);

  // Replaces an earlier build of the same name.
  BuildRecord save_build(const BuildRecord& build);
  std::optional<BuildRecord> build(const std::string& name);
  std::vector<BuildRecord> builds();  // without their text, newest first

  JobRecord create_job(const JobSpec& spec);
  std::optional<JobRecord> job(std::int64_t id);
  std::vector<JobRecord> jobs();  // without arena json, results or events, newest first
  void set_job_status(std::int64_t id, const std::string& status, const std::string& error = {});
  void set_job_progress(std::int64_t id, std::int64_t used, std::int64_t planned);
  std::int64_t append_job_event(std::int64_t id, const std::string& json);  // returns its seq
  std::vector<JobEvent> job_events(std::int64_t id, std::int64_t after_seq = 0);
  void set_job_result(std::int64_t id, const std::string& json);
  // At start-up: jobs left queued or running by a previous process become "interrupted".
  int mark_unfinished_jobs_interrupted();

 private:
  void migrate();
  std::mutex mutex_;  // one connection, one caller at a time
  std::unique_ptr<Database> db_;
};

}  // namespace sms::store
