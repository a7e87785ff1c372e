#pragma once
// Arenas as the REST API sees them: documents with revisions, elements addressed by id, and
// every write checked (form and meaning) before it is stored. A write names the revision it
// was made against; a stale one is refused, so two editors never overwrite each other.
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "core/arena/arena.hpp"
#include "studio/server/api_error.hpp"
#include "studio/store/studio_store.hpp"

namespace sms::server {

// One stored change, for the WebSocket hub's "arena:<id>" topic.
struct ArenaChange {
  std::int64_t arena_id = 0;
  std::int64_t revision = 0;
  std::string kind;        // created, replaced, patched, element.added, element.changed, element.deleted, deleted
  std::string collection;  // for element changes
  std::int64_t element_id = 0;
  std::string by;           // the client id the request gave (X-Client-Id), if any
  Json arena;               // the arena after the change (null when deleted)
};

// The element collections of an arena document that hold elements with ids.
bool is_element_collection(const std::string& name);

// A document that reads without errors and validates without errors, in canonical text with
// its warnings; otherwise a 422 listing every problem with its JSON-pointer path.
struct CheckedArena {
  std::string canonical;
  Json problems;
  Json geometry;  // what editors draw: the floor polygon and the walls (arena_geometry)
};
CheckedArena checked_arena_text(const Json& document);
// The arena's walls and floor as the core computes them, so that no client re-derives the
// geometry: {"floor": [[x, y]...], "walls": [[[x, y] x 4]...], "outer_radius"}.
Json arena_geometry(const Arena& arena);

class ArenaService {
 public:
  using ChangeListener = std::function<void(const ArenaChange&)>;
  ArenaService(store::StudioStore& store, ChangeListener listener);

  Json list();
  Json get(std::int64_t id);
  Json get_at(std::int64_t id, std::int64_t revision);
  Json revisions(std::int64_t id);
  // body: {} (an empty dodecagon), {"preset": "aac"}, {"arena": DOCUMENT} or a DOCUMENT itself;
  // "name" optionally renames the mission.
  Json create(const Json& body, const std::string& by);
  // The body of an import: a .argos file or a JSON arena document.
  Json import(const std::string& text, const std::string& by);
  Json replace(std::int64_t id, std::int64_t expected, const Json& document, const std::string& by);
  Json patch(std::int64_t id, std::int64_t expected, const Json& merge_patch, const std::string& by);
  Json remove(std::int64_t id, std::int64_t expected, const std::string& by);

  Json add_element(std::int64_t id, std::int64_t expected, const std::string& collection, const Json& element, const std::string& by);
  // merge: RFC 7386 merge patch of the element; otherwise the body replaces it.
  Json change_element(std::int64_t id, std::int64_t expected, const std::string& collection, std::int64_t element_id,
                      const Json& body, bool merge, const std::string& by);
  Json delete_element(std::int64_t id, std::int64_t expected, const std::string& collection, std::int64_t element_id,
                      const std::string& by);

  std::string export_argos(std::int64_t id, const std::string& fsm_config);
  std::string export_json(std::int64_t id);
  // "Build": stores the arena's .argos under a name ([A-Za-z0-9_.-], 1 to 100 characters,
  // ".argos" optional), replacing an earlier build of that name.
  Json save_build(std::int64_t id, const Json& body);
  Json builds();
  std::string build_file(const std::string& name);
  // The stored record; 404 when there is none.
  store::ArenaRecord record(std::int64_t id);

 private:
  Json write(std::int64_t id, std::int64_t expected, const Json& document, ArenaChange change);
  Json write(std::int64_t id, std::int64_t expected, const CheckedArena& arena, ArenaChange change);
  Json created(const CheckedArena& arena, const std::string& change, const std::string& by);
  // The view of a record the API returns: id, revision, name, times, arena and its problems.
  Json view(const store::ArenaRecord& record);
  void remember(const store::ArenaRecord& record, const CheckedArena& derived);

  store::StudioStore& store_;
  ChangeListener listener_;
  // Validation takes milliseconds (the start-capacity estimate) and a revision never
  // changes, so reads reuse the problems and geometry found when it was written.
  std::mutex cache_mutex_;
  std::map<std::pair<std::int64_t, std::int64_t>, CheckedArena> derived_;
};


}  // namespace sms::server
