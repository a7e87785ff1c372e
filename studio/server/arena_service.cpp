#include "studio/server/arena_service.hpp"

#include <algorithm>
#include <array>
#include <cctype>

#include "core/arena/arena_queries.hpp"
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
  return {write_arena_json(arena), problems_json(problems), arena_geometry(arena)};
}

Json point(const Vec2& p) { return Json::array({p.x(), p.y()}); }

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

Json arena_geometry(const Arena& arena) {
  Json floor = Json::array(), wall_list = Json::array();
  for (const Vec2& v : inner_floor(arena.shape).vertices) floor.push_back(point(v));
  for (const Wall& w : walls(arena.shape)) {
    Json corners_json = Json::array();
    for (const Vec2& c : corners(w.footprint)) corners_json.push_back(point(c));
    wall_list.push_back(corners_json);
  }
  return {{"floor", floor}, {"walls", wall_list}, {"outer_radius", outer_radius(arena.shape)}};
}

CheckedArena checked_arena_text(const Json& document) {
  if (!document.is_object()) throw ApiError(400, "bad_request", "an arena document must be a JSON object");
  ArenaReadResult read = read_arena_json(document.dump());
  if (!read.arena) invalid(read.problems, "the arena");
  return checked(*read.arena, "the arena");
}

void ArenaService::remember(const store::ArenaRecord& record, const CheckedArena& derived) {
  std::lock_guard lock(cache_mutex_);
  if (derived_.size() >= 1024) derived_.erase(derived_.begin());
  CheckedArena kept = derived;
  kept.canonical.clear();  // the record has the text
  derived_[{record.id, record.revision}] = std::move(kept);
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
    if (const auto it = derived_.find({record.id, record.revision}); it != derived_.end()) {
      out["problems"] = it->second.problems;
      out["geometry"] = it->second.geometry;
      return out;
    }
  }
  const ArenaReadResult read = read_arena_json(record.json);
  CheckedArena derived{"", read.arena ? problems_json(validate(*read.arena)) : problems_json(read.problems),
                       read.arena ? arena_geometry(*read.arena) : Json(nullptr)};
  out["problems"] = derived.problems;
  out["geometry"] = derived.geometry;
  remember(record, derived);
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

Json ArenaService::created(const CheckedArena& arena, const std::string& change, const std::string& by) {
  const Json document = parse_stored(arena.canonical);
  const std::string name = document["mission"]["name"].get<std::string>();
  const store::ArenaRecord r = store_.create_arena(name, arena.canonical, change);
  remember(r, arena);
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
  return created(checked_arena_text(document), change, by);
}

Json ArenaService::import(const std::string& text, const std::string& by) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) throw ApiError(400, "bad_request", "the body is empty: send a .argos file or a JSON arena");
  if (text[first] == '<') {
    ArgosReadResult read = read_arena_argos(text);
    if (!read.arena) invalid(read.problems, "the .argos file");
    return created(checked(*read.arena, "the imported arena"), "imported from .argos", by);
  }
  return created(checked_arena_text(parse_body(text)), "imported from JSON", by);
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
  remember(result.record, arena);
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

namespace {

std::string build_name(const Json& body) {
  if (!body.is_object() || !body.contains("name") || !body["name"].is_string())
    throw ApiError(422, "invalid_build", "give the file a name: {\"name\": \"my_arena\"}", "/name");
  std::string name = body["name"].get<std::string>();
  if (name.size() > 6 && name.ends_with(".argos")) name.resize(name.size() - 6);
  const bool allowed = !name.empty() && name.size() <= 100 && name.front() != '.' &&
                       std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'; });
  if (!allowed)
    throw ApiError(422, "invalid_build", "a build name is 1 to 100 letters, digits, '_', '-' or '.', not starting with '.': '" + name + "'", "/name");
  return name;
}

Json build_json(const store::BuildRecord& b) {
  return {{"name", b.name}, {"arena_id", b.arena_id}, {"revision", b.revision}, {"created_at", b.created_at},
          {"url", "/api/v1/builds/" + b.name + ".argos"}};
}

}  // namespace

Json ArenaService::save_build(std::int64_t id, const Json& body) {
  const std::string name = build_name(body);
  const store::ArenaRecord r = record(id);
  const ArenaReadResult read = read_arena_json(r.json);
  store::BuildRecord b{name, r.id, r.revision, write_arena_argos(*read.arena), ""};
  Json out = build_json(store_.save_build(b));
  out["bytes"] = b.argos.size();
  return out;
}

Json ArenaService::builds() {
  Json items = Json::array();
  for (const auto& b : store_.builds()) items.push_back(build_json(b));
  return {{"builds", items}};
}

std::string ArenaService::build_file(const std::string& name) {
  const auto b = store_.build(name);
  if (!b) throw ApiError(404, "not_found", "there is no build '" + name + "'");
  return b->argos;
}

}  // namespace sms::server
