#include "studio/store/studio_store.hpp"

#include <array>
#include <system_error>

namespace sms::store {

namespace {

constexpr const char* kNow = "strftime('%Y-%m-%dT%H:%M:%fZ','now')";

// Migration k brings the schema from version k to k + 1. Never edit a released one: append.
const std::array<const char*, 2> kMigrations = {
    R"sql(
CREATE TABLE arenas (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  name TEXT NOT NULL,
  revision INTEGER NOT NULL,
  json TEXT NOT NULL,
  created_at TEXT NOT NULL,
  updated_at TEXT NOT NULL
);
CREATE TABLE arena_revisions (
  arena_id INTEGER NOT NULL REFERENCES arenas(id) ON DELETE CASCADE,
  revision INTEGER NOT NULL,
  change TEXT NOT NULL,
  json TEXT NOT NULL,
  created_at TEXT NOT NULL,
  PRIMARY KEY (arena_id, revision)
);
CREATE TABLE jobs (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  method TEXT NOT NULL,
  arena_id INTEGER NOT NULL,
  arena_revision INTEGER NOT NULL,
  arena_json TEXT NOT NULL,
  settings_json TEXT NOT NULL,
  status TEXT NOT NULL,
  error TEXT NOT NULL DEFAULT '',
  created_at TEXT NOT NULL,
  started_at TEXT NOT NULL DEFAULT '',
  finished_at TEXT NOT NULL DEFAULT '',
  progress_used INTEGER NOT NULL DEFAULT 0,
  progress_planned INTEGER NOT NULL DEFAULT 0,
  result_json TEXT,
  restarted_from INTEGER
);
CREATE TABLE job_events (
  job_id INTEGER NOT NULL REFERENCES jobs(id) ON DELETE CASCADE,
  seq INTEGER NOT NULL,
  json TEXT NOT NULL,
  created_at TEXT NOT NULL,
  PRIMARY KEY (job_id, seq)
);
)sql",
    R"sql(
CREATE TABLE builds (
  name TEXT PRIMARY KEY,
  arena_id INTEGER NOT NULL,
  revision INTEGER NOT NULL,
  argos TEXT NOT NULL,
  created_at TEXT NOT NULL
);
)sql"};

ArenaRecord arena_row(const Statement& s, bool with_json) {
  ArenaRecord r;
  r.id = s.integer(0);
  r.name = s.text(1);
  r.revision = s.integer(2);
  if (with_json) r.json = s.text(3);
  r.created_at = s.text(4);
  r.updated_at = s.text(5);
  return r;
}

constexpr const char* kJobColumns =
    "id, method, arena_id, arena_revision, arena_json, settings_json, status, error, created_at, started_at, finished_at, "
    "progress_used, progress_planned, result_json, restarted_from, (SELECT COUNT(*) FROM job_events e WHERE e.job_id = jobs.id)";

JobRecord job_row(const Statement& s, bool full) {
  JobRecord r;
  r.id = s.integer(0);
  r.spec.method = s.text(1);
  r.spec.arena_id = s.integer(2);
  r.spec.arena_revision = s.integer(3);
  if (full) r.spec.arena_json = s.text(4);
  r.spec.settings_json = s.text(5);
  r.status = s.text(6);
  r.error = s.text(7);
  r.created_at = s.text(8);
  r.started_at = s.text(9);
  r.finished_at = s.text(10);
  r.progress_used = s.integer(11);
  r.progress_planned = s.integer(12);
  if (full && !s.is_null(13)) r.result_json = s.text(13);
  if (!s.is_null(14)) r.spec.restarted_from = s.integer(14);
  r.event_count = s.integer(15);
  return r;
}

std::optional<ArenaRecord> find_arena(Database& db, std::int64_t id) {
  Statement s(db, "SELECT id, name, revision, json, created_at, updated_at FROM arenas WHERE id = ?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return arena_row(s, true);
}

void insert_revision(Database& db, std::int64_t id, std::int64_t revision, const std::string& change, const std::string& json) {
  Statement(db, std::string("INSERT INTO arena_revisions (arena_id, revision, change, json, created_at) VALUES (?1, ?2, ?3, ?4, ") + kNow + ")")
      .bind(1, id)
      .bind(2, revision)
      .bind(3, change)
      .bind(4, json)
      .run();
}

}  // namespace

StudioStore::StudioStore(const std::filesystem::path& data_dir) {
  std::error_code ec;
  std::filesystem::create_directories(data_dir, ec);
  if (ec) throw StoreError("cannot create the data directory " + data_dir.string() + ": " + ec.message());
  db_ = std::make_unique<Database>(data_dir / "studio.sqlite");
  migrate();
}

StudioStore::~StudioStore() = default;

void StudioStore::migrate() {
  const int version = db_->user_version();
  if (version > kSchemaVersion)
    throw StoreError("the database has schema version " + std::to_string(version) + ", newer than this studio's " +
                     std::to_string(kSchemaVersion) + ": use a newer studio or another --data directory");
  for (int v = version; v < kSchemaVersion; ++v) {
    Transaction t(*db_);
    db_->execute(kMigrations[static_cast<std::size_t>(v)]);
    db_->set_user_version(v + 1);
    t.commit();
  }
}

int StudioStore::schema_version() {
  std::lock_guard lock(mutex_);
  return db_->user_version();
}

ArenaRecord StudioStore::create_arena(const std::string& name, const std::string& json, const std::string& change) {
  std::lock_guard lock(mutex_);
  Transaction t(*db_);
  Statement(*db_, std::string("INSERT INTO arenas (name, revision, json, created_at, updated_at) VALUES (?1, 1, ?2, ") + kNow + ", " + kNow + ")")
      .bind(1, name)
      .bind(2, json)
      .run();
  const std::int64_t id = db_->last_insert_id();
  insert_revision(*db_, id, 1, change, json);
  ArenaRecord record = *find_arena(*db_, id);
  t.commit();
  return record;
}

std::optional<ArenaRecord> StudioStore::arena(std::int64_t id) {
  std::lock_guard lock(mutex_);
  return find_arena(*db_, id);
}

std::optional<ArenaRecord> StudioStore::arena_at(std::int64_t id, std::int64_t revision) {
  std::lock_guard lock(mutex_);
  Statement s(*db_,
              "SELECT a.id, a.name, r.revision, r.json, a.created_at, r.created_at FROM arena_revisions r "
              "JOIN arenas a ON a.id = r.arena_id WHERE r.arena_id = ?1 AND r.revision = ?2");
  s.bind(1, id).bind(2, revision);
  if (!s.step()) return std::nullopt;
  return arena_row(s, true);
}

std::vector<ArenaRecord> StudioStore::arenas() {
  std::lock_guard lock(mutex_);
  Statement s(*db_, "SELECT id, name, revision, '', created_at, updated_at FROM arenas ORDER BY id DESC");
  std::vector<ArenaRecord> out;
  while (s.step()) out.push_back(arena_row(s, false));
  return out;
}

std::vector<RevisionInfo> StudioStore::revisions(std::int64_t id) {
  std::lock_guard lock(mutex_);
  Statement s(*db_, "SELECT revision, change, created_at FROM arena_revisions WHERE arena_id = ?1 ORDER BY revision");
  s.bind(1, id);
  std::vector<RevisionInfo> out;
  while (s.step()) out.push_back({s.integer(0), s.text(1), s.text(2)});
  return out;
}

ArenaWrite StudioStore::update_arena(std::int64_t id, std::int64_t expected, const std::string& name, const std::string& json,
                                     const std::string& change) {
  std::lock_guard lock(mutex_);
  Transaction t(*db_);
  auto current = find_arena(*db_, id);
  if (!current) return {WriteStatus::Missing, {}};
  if (current->revision != expected) return {WriteStatus::Stale, *current};
  Statement(*db_, std::string("UPDATE arenas SET name = ?1, json = ?2, revision = ?3, updated_at = ") + kNow + " WHERE id = ?4")
      .bind(1, name)
      .bind(2, json)
      .bind(3, expected + 1)
      .bind(4, id)
      .run();
  insert_revision(*db_, id, expected + 1, change, json);
  ArenaRecord record = *find_arena(*db_, id);
  t.commit();
  return {WriteStatus::Written, record};
}

ArenaWrite StudioStore::delete_arena(std::int64_t id, std::int64_t expected) {
  std::lock_guard lock(mutex_);
  Transaction t(*db_);
  auto current = find_arena(*db_, id);
  if (!current) return {WriteStatus::Missing, {}};
  if (current->revision != expected) return {WriteStatus::Stale, *current};
  Statement(*db_, "DELETE FROM arenas WHERE id = ?1").bind(1, id).run();
  t.commit();
  return {WriteStatus::Written, *current};
}

BuildRecord StudioStore::save_build(const BuildRecord& b) {
  std::lock_guard lock(mutex_);
  Statement(*db_, std::string("INSERT OR REPLACE INTO builds (name, arena_id, revision, argos, created_at) VALUES (?1, ?2, ?3, ?4, ") + kNow + ")")
      .bind(1, b.name)
      .bind(2, b.arena_id)
      .bind(3, b.revision)
      .bind(4, b.argos)
      .run();
  Statement s(*db_, "SELECT created_at FROM builds WHERE name = ?1");
  s.bind(1, b.name);
  s.step();
  BuildRecord out = b;
  out.created_at = s.text(0);
  return out;
}

std::optional<BuildRecord> StudioStore::build(const std::string& name) {
  std::lock_guard lock(mutex_);
  Statement s(*db_, "SELECT name, arena_id, revision, argos, created_at FROM builds WHERE name = ?1");
  s.bind(1, name);
  if (!s.step()) return std::nullopt;
  return BuildRecord{s.text(0), s.integer(1), s.integer(2), s.text(3), s.text(4)};
}

std::vector<BuildRecord> StudioStore::builds() {
  std::lock_guard lock(mutex_);
  Statement s(*db_, "SELECT name, arena_id, revision, created_at FROM builds ORDER BY created_at DESC, name");
  std::vector<BuildRecord> out;
  while (s.step()) out.push_back({s.text(0), s.integer(1), s.integer(2), "", s.text(3)});
  return out;
}

JobRecord StudioStore::create_job(const JobSpec& spec) {
  std::lock_guard lock(mutex_);
  Transaction t(*db_);
  Statement insert(*db_, std::string("INSERT INTO jobs (method, arena_id, arena_revision, arena_json, settings_json, status, created_at, "
                                     "restarted_from) VALUES (?1, ?2, ?3, ?4, ?5, 'queued', ") +
                             kNow + ", ?6)");
  insert.bind(1, spec.method).bind(2, spec.arena_id).bind(3, spec.arena_revision).bind(4, spec.arena_json).bind(5, spec.settings_json);
  if (spec.restarted_from)
    insert.bind(6, *spec.restarted_from);
  else
    insert.bind_null(6);
  insert.run();
  const std::int64_t id = db_->last_insert_id();
  Statement s(*db_, std::string("SELECT ") + kJobColumns + " FROM jobs WHERE id = ?1");
  s.bind(1, id);
  s.step();
  JobRecord record = job_row(s, true);
  t.commit();
  return record;
}

std::optional<JobRecord> StudioStore::job(std::int64_t id) {
  std::lock_guard lock(mutex_);
  Statement s(*db_, std::string("SELECT ") + kJobColumns + " FROM jobs WHERE id = ?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return job_row(s, true);
}

std::vector<JobRecord> StudioStore::jobs() {
  std::lock_guard lock(mutex_);
  Statement s(*db_, std::string("SELECT ") + kJobColumns + " FROM jobs ORDER BY id DESC");
  std::vector<JobRecord> out;
  while (s.step()) out.push_back(job_row(s, false));
  return out;
}

void StudioStore::set_job_status(std::int64_t id, const std::string& status, const std::string& error) {
  std::lock_guard lock(mutex_);
  // started_at is set on the first move to running, finished_at on any final state.
  Statement(*db_, std::string("UPDATE jobs SET status = ?1, error = ?2, "
                              "started_at = CASE WHEN ?1 = 'running' AND started_at = '' THEN ") +
                      kNow + " ELSE started_at END, finished_at = CASE WHEN ?1 IN ('finished','cancelled','failed','interrupted') THEN " +
                      kNow + " ELSE finished_at END WHERE id = ?3")
      .bind(1, status)
      .bind(2, error)
      .bind(3, id)
      .run();
}

void StudioStore::set_job_progress(std::int64_t id, std::int64_t used, std::int64_t planned) {
  std::lock_guard lock(mutex_);
  Statement(*db_, "UPDATE jobs SET progress_used = ?1, progress_planned = ?2 WHERE id = ?3").bind(1, used).bind(2, planned).bind(3, id).run();
}

std::int64_t StudioStore::append_job_event(std::int64_t id, const std::string& json) {
  std::lock_guard lock(mutex_);
  Transaction t(*db_);
  Statement next(*db_, "SELECT COALESCE(MAX(seq), 0) + 1 FROM job_events WHERE job_id = ?1");
  next.bind(1, id);
  next.step();
  const std::int64_t seq = next.integer(0);
  Statement(*db_, std::string("INSERT INTO job_events (job_id, seq, json, created_at) VALUES (?1, ?2, ?3, ") + kNow + ")")
      .bind(1, id)
      .bind(2, seq)
      .bind(3, json)
      .run();
  t.commit();
  return seq;
}

std::vector<JobEvent> StudioStore::job_events(std::int64_t id, std::int64_t after_seq) {
  std::lock_guard lock(mutex_);
  Statement s(*db_, "SELECT seq, json FROM job_events WHERE job_id = ?1 AND seq > ?2 ORDER BY seq");
  s.bind(1, id).bind(2, after_seq);
  std::vector<JobEvent> out;
  while (s.step()) out.push_back({s.integer(0), s.text(1)});
  return out;
}

void StudioStore::set_job_result(std::int64_t id, const std::string& json) {
  std::lock_guard lock(mutex_);
  Statement(*db_, "UPDATE jobs SET result_json = ?1 WHERE id = ?2").bind(1, json).bind(2, id).run();
}

int StudioStore::mark_unfinished_jobs_interrupted() {
  std::lock_guard lock(mutex_);
  Statement(*db_, std::string("UPDATE jobs SET status = 'interrupted', error = 'the server stopped while the job was ' || status, "
                              "finished_at = ") +
                      kNow + " WHERE status IN ('queued', 'running')")
      .run();
  return db_->changes();
}

}  // namespace sms::store
