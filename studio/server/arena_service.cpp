#include "studio/server/arena_service.hpp"

#include <algorithm>
#include <array>

#include "core/arena/presets.hpp"
#include "core/arena/validation.hpp"
#include "core/formats/arena_argos.hpp"
#include "core/formats/arena_json.hpp"

namespace sms::server {

namespace {

constexpr std::array<const char*, 5> kCollections = {"patches", "spawns", "obstacles", "lights", "demonstrations"};

Json problem_json(const Problem& p) {
  Json out{{"path", p.path}, {"message", p.message}, {"severity", p.severity == Severity::Error ? "error" : "warning"}};
  if (p.line > 0) out["line"] = p.line;
  return out;
}

Json problems_json(const Problems& problems) {
  Json out = Json::array();
  for (const Problem& p : problems) out.push_back(problem_json(p));
  return out;
}

[[noreturn]] void invalid(const Problems& problems, const std::string& what) {
  const Problem* first = nullptr;
  int errors = 0;
  for (const Problem& p : problems)
    if (p.severity == Severity::Error && errors++ == 0) first = &p;
  const std::string summary = what + " has " + std::to_string(errors) + (errors == 1 ? " error" : " errors") +
                              (first ? ", the first at " + first->path + ": " + first->message : "");
  throw ApiError(422, "invalid_arena", summary, first ? first->path : "", {{"problems", problems_json(problems)}});
}

CheckedArena checked(const Arena& arena, const std::string& what) {
  const Problems problems = validate(arena);
  if (has_errors(problems)) invalid(problems, what);
  return {write_arena_json(arena), problems_json(problems)};
}

std::int64_t element_id_of(const Json& element) {
  const auto it = element.find("id");
  return it != element.end() && it->is_number_integer() ? it->get<std::int64_t>() : 0;
}

Json& collection_of(Json& document, const std::string& collection) {
  if (!is_element_collection(collection)) throw ApiError(404, "not_found", "an arena has no collection '" + collection + "'");
  Json& items = document[collection];
  if (!items.is_array()) items = Json::array();
  return items;
}

std::size_t index_of(Json& items, const std::string& collection, std::int64_t element_id) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (element_id_of(items[i]) == element_id) return i;
  throw ApiError(404, "not_found", "the arena has no element " + std::to_string(element_id) + " in " + collection,
                 "/" + collection);
}

Json parse_stored(const std::string& text) { return Json::parse(text); }

}  // namespace

bool is_element_collection(const std::string& name) {
  return std::any_of(kCollections.begin(), kCollections.end(), [&](const char* c) { return name == c; });
}

CheckedArena checked_arena_text(const Json& document) {
  if (!document.is_object()) throw ApiError(400, "bad_request", "an arena document must be a JSON object");
  ArenaReadResult read = read_arena_json(document.dump());
  if (!read.arena) invalid(read.problems, "the arena");
  return checked(*read.arena, "the arena");
}

void ArenaService::remember_problems(const store::ArenaRecord& record, const Json& problems) {
  std::lock_guard lock(cache_mutex_);
  if (problems_.size() >= 1024) problems_.erase(problems_.begin());
  problems_[{record.id, record.revision}] = problems;
}

Json ArenaService::view(const store::ArenaRecord& record) {
  Json out{{"id", record.id},
           {"revision", record.revision},
           {"name", record.name},
           {"created_at", record.created_at},
           {"updated_at", record.updated_at}};
  if (record.json.empty()) return out;
  out["arena"] = parse_stored(record.json);
  {
    std::lock_guard lock(cache_mutex_);
    if (const auto it = problems_.find({record.id, record.revision}); it != problems_.end()) {
      out["problems"] = it->second;
      return out;
    }
  }
  const ArenaReadResult read = read_arena_json(record.json);
  out["problems"] = read.arena ? problems_json(validate(*read.arena)) : problems_json(read.problems);
  remember_problems(record, out["problems"]);
  return out;
}

ArenaService::ArenaService(store::StudioStore& store, ChangeListener listener) : store_(store), listener_(std::move(listener)) {}

store::ArenaRecord ArenaService::record(std::int64_t id) {
  auto record = store_.arena(id);
  if (!record) throw ApiError(404, "not_found", "there is no arena " + std::to_string(id));
  return *record;
}

Json ArenaService::list() {
  Json items = Json::array();
  for (const auto& r : store_.arenas()) items.push_back(view(*store_.arena(r.id)));
  return {{"arenas", items}};
}

Json ArenaService::get(std::int64_t id) { return view(record(id)); }

Json ArenaService::get_at(std::int64_t id, std::int64_t revision) {
  auto r = store_.arena_at(id, revision);
  if (!r) throw ApiError(404, "not_found", "arena " + std::to_string(id) + " has no revision " + std::to_string(revision));
  return view(*r);
}

Json ArenaService::revisions(std::int64_t id) {
  record(id);
  Json items = Json::array();
  for (const auto& r : store_.revisions(id)) items.push_back({{"revision", r.revision}, {"change", r.change}, {"created_at", r.created_at}});
  return {{"id", id}, {"revisions", items}};
}

Json ArenaService::created(const std::string& canonical, const Json& problems, const std::string& change, const std::string& by) {
  const Json document = parse_stored(canonical);
  const std::string name = document["mission"]["name"].get<std::string>();
  const store::ArenaRecord r = store_.create_arena(name, canonical, change);
  remember_problems(r, problems);
  if (listener_) listener_({r.id, r.revision, "created", "", 0, by, document});
  return view(r);
}

Json ArenaService::create(const Json& body, const std::string& by) {
  if (!body.is_object()) throw ApiError(400, "bad_request", "the body must be a JSON object");
  Json document;
  std::string change = "created empty";
  if (body.contains("format")) {
    document = body;
    change = "created from a document";
  } else if (body.contains("arena")) {
    document = body["arena"];
    change = "created from a document";
  } else if (body.contains("preset")) {
    if (!body["preset"].is_string()) throw ApiError(400, "bad_request", "preset must be a string", "/preset");
    const auto preset = make_preset(body["preset"].get<std::string>());
    if (!preset) throw ApiError(404, "unknown_preset", "there is no preset '" + body["preset"].get<std::string>() + "'", "/preset");
    document = parse_stored(write_arena_json(*preset));
    change = "created from preset " + body["preset"].get<std::string>();
  } else {
    Arena empty;
    empty.shape = standard_dodecagon();
    document = parse_stored(write_arena_json(empty));
  }
  if (body.contains("name")) {
    if (!body["name"].is_string()) throw ApiError(400, "bad_request", "name must be a string", "/name");
    if (document.is_object()) document["mission"]["name"] = body["name"];
  }
  const CheckedArena arena = checked_arena_text(document);
  return created(arena.canonical, arena.problems, change, by);
}

Json ArenaService::import(const std::string& text, const std::string& by) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) throw ApiError(400, "bad_request", "the body is empty: send a .argos file or a JSON arena");
  if (text[first] == '<') {
    ArgosReadResult read = read_arena_argos(text);
    if (!read.arena) invalid(read.problems, "the .argos file");
    const CheckedArena arena = checked(*read.arena, "the imported arena");
    return created(arena.canonical, arena.problems, "imported from .argos", by);
  }
  const CheckedArena arena = checked_arena_text(parse_body(text));
  return created(arena.canonical, arena.problems, "imported from JSON", by);
}

Json ArenaService::write(std::int64_t id, std::int64_t expected, const Json& document, ArenaChange change) {
  return write(id, expected, checked_arena_text(document), std::move(change));
}

Json ArenaService::write(std::int64_t id, std::int64_t expected, const CheckedArena& arena, ArenaChange change) {
  const Json stored = parse_stored(arena.canonical);
  const auto result = store_.update_arena(id, expected, stored["mission"]["name"].get<std::string>(), arena.canonical,
                                          change.kind + (change.collection.empty() ? "" : " " + change.collection));
  if (result.status == store::WriteStatus::Missing) throw ApiError(404, "not_found", "there is no arena " + std::to_string(id));
  if (result.status == store::WriteStatus::Stale)
    throw ApiError(409, "stale_revision",
                   "arena " + std::to_string(id) + " is at revision " + std::to_string(result.record.revision) + ", not " +
                       std::to_string(expected) + ": reload it and apply the change again",
                   "", {{"current_revision", result.record.revision}});
  remember_problems(result.record, arena.problems);
  change.arena_id = id;
  change.revision = result.record.revision;
  change.arena = stored;
  if (listener_) listener_(change);
  return view(result.record);
}

Json ArenaService::replace(std::int64_t id, std::int64_t expected, const Json& document, const std::string& by) {
  record(id);
  return write(id, expected, document, {0, 0, "replaced", "", 0, by, nullptr});
}

Json ArenaService::patch(std::int64_t id, std::int64_t expected, const Json& merge_patch, const std::string& by) {
  if (!merge_patch.is_object()) throw ApiError(400, "bad_request", "a merge patch must be a JSON object");
  Json document = parse_stored(record(id).json);
  document.merge_patch(merge_patch);
  return write(id, expected, document, {0, 0, "patched", "", 0, by, nullptr});
}

Json ArenaService::remove(std::int64_t id, std::int64_t expected, const std::string& by) {
  const auto result = store_.delete_arena(id, expected);
  if (result.status == store::WriteStatus::Missing) throw ApiError(404, "not_found", "there is no arena " + std::to_string(id));
  if (result.status == store::WriteStatus::Stale)
    throw ApiError(409, "stale_revision",
                   "arena " + std::to_string(id) + " is at revision " + std::to_string(result.record.revision) + ", not " +
                       std::to_string(expected),
                   "", {{"current_revision", result.record.revision}});
  if (listener_) listener_({id, result.record.revision, "deleted", "", 0, by, nullptr});
  return {{"id", id}, {"deleted", true}};
}

Json ArenaService::add_element(std::int64_t id, std::int64_t expected, const std::string& collection, const Json& element,
                               const std::string& by) {
  if (!element.is_object()) throw ApiError(400, "bad_request", "an element must be a JSON object");
  if (element.contains("id")) throw ApiError(422, "invalid_element", "ids are given by the server: leave \"id\" out", "/id");
  Json document = parse_stored(record(id).json);
  Json& items = collection_of(document, collection);
  items.push_back(element);
  const std::size_t index = items.size() - 1;
  // The arena's reader gives an element without an id the next free one.
  const CheckedArena arena = checked_arena_text(document);
  const std::int64_t new_id = parse_stored(arena.canonical)[collection][index]["id"].get<std::int64_t>();
  Json out = write(id, expected, arena, {0, 0, "element.added", collection, new_id, by, nullptr});
  out["element"] = out["arena"][collection][index];
  return out;
}

Json ArenaService::change_element(std::int64_t id, std::int64_t expected, const std::string& collection, std::int64_t element_id,
                                  const Json& body, bool merge, const std::string& by) {
  if (!body.is_object()) throw ApiError(400, "bad_request", "an element must be a JSON object");
  if (body.contains("id") && element_id_of(body) != element_id)
    throw ApiError(422, "invalid_element", "an element's id cannot change", "/id");
  Json document = parse_stored(record(id).json);
  Json& items = collection_of(document, collection);
  const std::size_t index = index_of(items, collection, element_id);
  if (merge) {
    items[index].merge_patch(body);
  } else {
    items[index] = body;
  }
  items[index]["id"] = element_id;
  Json out = write(id, expected, document, {0, 0, "element.changed", collection, element_id, by, nullptr});
  out["element"] = out["arena"][collection][index];
  return out;
}

Json ArenaService::delete_element(std::int64_t id, std::int64_t expected, const std::string& collection, std::int64_t element_id,
                                  const std::string& by) {
  Json document = parse_stored(record(id).json);
  Json& items = collection_of(document, collection);
  items.erase(items.begin() + static_cast<std::ptrdiff_t>(index_of(items, collection, element_id)));
  return write(id, expected, document, {0, 0, "element.deleted", collection, element_id, by, nullptr});
}

std::string ArenaService::export_argos(std::int64_t id, const std::string& fsm_config) {
  const ArenaReadResult read = read_arena_json(record(id).json);
  ArgosExportOptions options;
  if (!fsm_config.empty()) options.fsm_config = fsm_config;
  return write_arena_argos(*read.arena, options);
}

std::string ArenaService::export_json(std::int64_t id) { return record(id).json; }

}  // namespace sms::server
