// The SQLite store on its own: schema versions, revisions, jobs across reopenings.
#include <doctest/doctest.h>

#include "studio/store/studio_store.hpp"
#include "tests/server/server_process.hpp"

using namespace sms::store;
using sms::test::TempDir;

TEST_CASE("the store creates its schema once and keeps its data across reopenings") {
  TempDir data;
  std::int64_t arena = 0, job = 0;
  {
    StudioStore store(data.path());
    CHECK(store.schema_version() == StudioStore::kSchemaVersion);
    arena = store.create_arena("a", "{}", "created").id;
    CHECK(store.update_arena(arena, 1, "a", "{\"x\":1}", "patched").status == WriteStatus::Written);
    const ArenaWrite stale = store.update_arena(arena, 1, "a", "{\"x\":2}", "patched");
    CHECK(stale.status == WriteStatus::Stale);
    CHECK(stale.record.revision == 2);
    CHECK(store.update_arena(arena + 1, 1, "a", "{}", "patched").status == WriteStatus::Missing);
    job = store.create_job({"chocolate", arena, 2, "{}", "{}", std::nullopt}).id;
    store.set_job_status(job, "running");
    CHECK(store.append_job_event(job, "{\"i\":1}") == 1);
    CHECK(store.append_job_event(job, "{\"i\":2}") == 2);
  }
  StudioStore reopened(data.path());
  CHECK(reopened.schema_version() == StudioStore::kSchemaVersion);
  CHECK(reopened.arena(arena)->json == "{\"x\":1}");
  CHECK(reopened.arena_at(arena, 1)->json == "{}");
  CHECK(reopened.revisions(arena).size() == 2);
  CHECK(reopened.mark_unfinished_jobs_interrupted() == 1);
  const auto record = reopened.job(job);
  CHECK(record->status == "interrupted");
  CHECK(!record->started_at.empty());
  CHECK(!record->finished_at.empty());
  CHECK(reopened.job_events(job).size() == 2);
  CHECK(reopened.job_events(job, 1).size() == 1);
  CHECK(reopened.delete_arena(arena, 2).status == WriteStatus::Written);
  CHECK(!reopened.arena(arena));
  CHECK(reopened.revisions(arena).empty());
}

TEST_CASE("a store written by a newer studio is refused, not damaged") {
  TempDir data;
  {
    StudioStore store(data.path());
  }
  {
    Database db(data.path() / "studio.sqlite");
    db.set_user_version(StudioStore::kSchemaVersion + 1);
  }
  CHECK_THROWS_WITH_AS(StudioStore(data.path()), doctest::Contains("newer"), StoreError);
}

TEST_CASE("a store of an older schema is migrated in place, keeping its data") {
  TempDir data;
  std::int64_t arena = 0;
  {
    StudioStore store(data.path());
    arena = store.create_arena("kept", "{\"a\":1}", "created").id;
  }
  {
    // Back to what version 1 was: no builds table.
    Database db(data.path() / "studio.sqlite");
    db.execute("DROP TABLE builds");
    db.set_user_version(1);
  }
  StudioStore migrated(data.path());
  CHECK(migrated.schema_version() == 2);
  CHECK(migrated.arena(arena)->json == "{\"a\":1}");
  const BuildRecord saved = migrated.save_build({"my_arena", arena, 1, "<argos-configuration/>", ""});
  CHECK(!saved.created_at.empty());
  CHECK(migrated.build("my_arena")->argos == "<argos-configuration/>");
  CHECK(migrated.builds().size() == 1);
  migrated.save_build({"my_arena", arena, 1, "<argos-configuration>again</argos-configuration>", ""});
  CHECK(migrated.builds().size() == 1);
  CHECK(migrated.build("my_arena")->argos.find("again") != std::string::npos);
}
