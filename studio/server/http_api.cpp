#include "studio/server/http_api.hpp"

#include <httplib.h>

#include <charconv>
#include <limits>
#include <iostream>
#include <stdexcept>

#include "core/control/fsm_config.hpp"
#include "core/arena/presets.hpp"
#include "core/formats/arena_argos.hpp"
#include "studio/server/openapi_text.hpp"
#include "studio/server/assess_service.hpp"
#include "studio/server/portfolio_view.hpp"
#include "studio/server/simulate_service.hpp"
#include "studio/store/sqlite.hpp"

namespace sms::server {

namespace {

constexpr const char* kJson = "application/json";

void send_json(httplib::Response& res, int status, const Json& body) {
  res.status = status;
  res.set_content(json_text(body) + "\n", kJson);
}

void send_error(httplib::Response& res, const ApiError& e) { send_json(res, e.status(), e.body()); }

std::int64_t id_in(const httplib::Request& req, std::size_t group) {
  const std::string text = req.matches[static_cast<int>(group)];
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) throw ApiError(404, "not_found", "no resource has id " + text);
  return value;
}

// The revision a write was made against: If-Match: "7" (an ETag we sent) or ?revision=7.
std::int64_t expected_revision(const httplib::Request& req) {
  std::string text;
  if (req.has_header("If-Match")) {
    text = req.get_header_value("If-Match");
    if (text.rfind("W/", 0) == 0) text = text.substr(2);
    if (text.size() >= 2 && text.front() == '"' && text.back() == '"') text = text.substr(1, text.size() - 2);
  } else if (req.has_param("revision")) {
    text = req.get_param_value("revision");
  } else {
    throw ApiError(428, "revision_required",
                   "say which revision this change was made against: an If-Match: \"<revision>\" header or ?revision=<revision>");
  }
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value < 1)
    throw ApiError(400, "bad_revision", "the revision '" + text + "' is not a positive integer");
  return value;
}

std::string client_of(const httplib::Request& req) { return req.get_header_value("X-Client-Id"); }

Json body_of(const httplib::Request& req) {
  if (req.body.empty()) return Json::object();
  return parse_body(req.body);
}

// Runs a handler and turns what it throws into a JSON error: ApiError is the client's
// fault; anything else is ours (500, logged, no internals in the body).
httplib::Server::Handler guarded(std::function<void(const httplib::Request&, httplib::Response&)> handler) {
  return [handler = std::move(handler)](const httplib::Request& req, httplib::Response& res) {
    try {
      handler(req, res);
    } catch (const ApiError& e) {
      send_error(res, e);
    } catch (const store::StoreError& e) {
      std::cerr << "studio serve: " << req.method << " " << req.path << ": " << e.what() << "\n";
      send_error(res, ApiError(500, "store_error", "the store could not complete the request; nothing was changed"));
    } catch (const std::exception& e) {
      std::cerr << "studio serve: " << req.method << " " << req.path << ": " << e.what() << "\n";
      send_error(res, ApiError(500, "internal_error", "the server failed on this request; nothing was changed"));
    }
  };
}

// The pattern httplib matches a parameter of an OpenAPI path template with.
std::string parameter_pattern(const std::string& name) {
  if (name == "collection") return "([a-z_]+)";
  if (name == "name") return "([A-Za-z0-9_.-]+)";
  if (name == "revision" || (name.size() > 3 && name.compare(name.size() - 3, 3, "_id") == 0)) return R"((\d+))";
  throw std::logic_error("the route parameter {" + name + "} has no pattern");
}

}  // namespace

std::string route_pattern(const std::string& path) {
  std::string pattern;
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (path[k] == '{') {
      const std::size_t end = path.find('}', k);
      if (end == std::string::npos) throw std::logic_error("the route " + path + " has an unclosed {");
      pattern += parameter_pattern(path.substr(k + 1, end - k - 1));
      k = end;
    } else {
      if (path[k] == '.') pattern += '\\';
      pattern += path[k];
    }
  }
  return pattern;
}

void Routes::add(const char* method, const std::string& path, RouteHandler handler) {
  const std::string pattern = route_pattern(path);
  const std::string m = method;
  if (m == "GET") server_.Get(pattern, std::move(handler));
  else if (m == "POST") server_.Post(pattern, std::move(handler));
  else if (m == "PUT") server_.Put(pattern, std::move(handler));
  else if (m == "PATCH") server_.Patch(pattern, std::move(handler));
  else if (m == "DELETE") server_.Delete(pattern, std::move(handler));
  else throw std::logic_error(std::string("no route method ") + method);
  routes_.push_back({m, path});
}

Json Routes::list() const {
  Json out = Json::array();
  for (const auto& [method, path] : routes_) out.push_back({{"method", method}, {"path", path}});
  return out;
}

namespace {

void send_arena(httplib::Response& res, int status, const Json& view) {
  res.set_header("ETag", "\"" + std::to_string(view["revision"].get<std::int64_t>()) + "\"");
  send_json(res, status, view);
}

void install_arena_routes(Routes& s, ApiContext& c) {
  const std::string arena = "/api/v1/arenas/{arena_id}";
  s.Get("/api/v1/arenas", guarded([&c](const auto&, auto& res) { send_json(res, 200, c.arenas.list()); }));
  s.Post("/api/v1/arenas", guarded([&c](const auto& req, auto& res) { send_arena(res, 201, c.arenas.create(body_of(req), client_of(req))); }));
  s.Post("/api/v1/import", guarded([&c](const auto& req, auto& res) { send_arena(res, 201, c.arenas.import(req.body, client_of(req))); }));
  s.Get(arena, guarded([&c](const auto& req, auto& res) { send_arena(res, 200, c.arenas.get(id_in(req, 1))); }));
  s.Put(arena, guarded([&c](const auto& req, auto& res) {
    send_arena(res, 200, c.arenas.replace(id_in(req, 1), expected_revision(req), body_of(req), client_of(req)));
  }));
  s.Patch(arena, guarded([&c](const auto& req, auto& res) {
    send_arena(res, 200, c.arenas.patch(id_in(req, 1), expected_revision(req), body_of(req), client_of(req)));
  }));
  s.Delete(arena, guarded([&c](const auto& req, auto& res) {
    send_json(res, 200, c.arenas.remove(id_in(req, 1), expected_revision(req), client_of(req)));
  }));
  s.Get(arena + "/revisions", guarded([&c](const auto& req, auto& res) { send_json(res, 200, c.arenas.revisions(id_in(req, 1))); }));
  s.Get(arena + "/revisions/{revision}", guarded([&c](const auto& req, auto& res) {
    send_arena(res, 200, c.arenas.get_at(id_in(req, 1), id_in(req, 2)));
  }));
  s.Get(arena + "/export.argos", guarded([&c](const auto& req, auto& res) {
    const std::string fsm = req.get_param_value("fsm_config");
    if (!fsm.empty())
      if (const auto parsed = parse_fsm_config(fsm); parsed.error)
        throw ApiError(422, "invalid_fsm_config", "fsm_config: " + describe(*parsed.error), "/fsm_config");
    res.set_header("Content-Disposition", "attachment; filename=\"arena-" + std::to_string(id_in(req, 1)) + ".argos\"");
    res.set_content(c.arenas.export_argos(id_in(req, 1), fsm), "application/xml");
  }));
  s.Get(arena + "/export.json", guarded([&c](const auto& req, auto& res) {
    res.set_header("Content-Disposition", "attachment; filename=\"arena-" + std::to_string(id_in(req, 1)) + ".json\"");
    res.set_content(c.arenas.export_json(id_in(req, 1)), kJson);
  }));

  s.Post(arena + "/builds", guarded([&c](const auto& req, auto& res) { send_json(res, 201, c.arenas.save_build(id_in(req, 1), body_of(req))); }));
  s.Get("/api/v1/builds", guarded([&c](const auto&, auto& res) { send_json(res, 200, c.arenas.builds()); }));
  s.Get("/api/v1/builds/{name}.argos", guarded([&c](const auto& req, auto& res) {
    const std::string name = req.matches[1];
    res.set_header("Content-Disposition", "attachment; filename=\"" + name + ".argos\"");
    res.set_content(c.arenas.build_file(name), "application/xml");
  }));

  const std::string collection = arena + "/{collection}";
  s.Post(collection, guarded([&c](const auto& req, auto& res) {
    send_arena(res, 201, c.arenas.add_element(id_in(req, 1), expected_revision(req), req.matches[2], body_of(req), client_of(req)));
  }));
  const std::string element = collection + "/{element_id}";
  s.Put(element, guarded([&c](const auto& req, auto& res) {
    send_arena(res, 200, c.arenas.change_element(id_in(req, 1), expected_revision(req), req.matches[2], id_in(req, 3), body_of(req), false,
                                                 client_of(req)));
  }));
  s.Patch(element, guarded([&c](const auto& req, auto& res) {
    send_arena(res, 200, c.arenas.change_element(id_in(req, 1), expected_revision(req), req.matches[2], id_in(req, 3), body_of(req), true,
                                                 client_of(req)));
  }));
  s.Delete(element, guarded([&c](const auto& req, auto& res) {
    send_arena(res, 200, c.arenas.delete_element(id_in(req, 1), expected_revision(req), req.matches[2], id_in(req, 3), client_of(req)));
  }));
}

int integer_param(const httplib::Request& req, const char* name, int fallback, int low, int high) {
  if (!req.has_param(name)) return fallback;
  const std::string text = req.get_param_value(name);
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value < low || value > high)
    throw ApiError(422, "invalid_parameter", std::string(name) + " must be an integer in " + std::to_string(low) + " .. " + std::to_string(high) +
                                                 ", not '" + text + "'",
                   std::string("/") + name);
  return value;
}

PictureSize picture_size(const httplib::Request& req, PictureSize fallback) {
  return {integer_param(req, "width", fallback.width, render::kMinImageSide, render::kMaxImageSide),
          integer_param(req, "height", fallback.height, render::kMinImageSide, render::kMaxImageSide)};
}

void send_png(httplib::Response& res, std::string bytes) {
  res.set_header("Cache-Control", "no-cache");
  res.set_content(std::move(bytes), "image/png");
}

void install_picture_routes(Routes& s, ApiContext& c) {
  s.Get("/api/v1/arenas/{arena_id}/snapshot.png", guarded([&c](const auto& req, auto& res) {
    const bool ids = req.has_param("ids") && req.get_param_value("ids") != "0" && req.get_param_value("ids") != "false";
    send_png(res, c.pictures.arena_snapshot(id_in(req, 1), integer_param(req, "revision", 0, 0, 1 << 30), picture_size(req, {800, 800}),
                                            integer_param(req, "demo", 0, 0, 1 << 20), ids));
  }));
  s.Get("/api/v1/jobs/{job_id}/tplot.png", guarded([&c](const auto& req, auto& res) {
    const std::string x = req.has_param("x") ? req.get_param_value("x") : "iterations";
    if (x != "iterations" && x != "simulations")
      throw ApiError(422, "invalid_parameter", "x must be \"iterations\" or \"simulations\"", "/x");
    send_png(res, c.pictures.job_tplot(id_in(req, 1), picture_size(req, {800, 600}), x == "simulations"));
  }));
  s.Get("/api/v1/jobs/{job_id}/boxplot.png", guarded([&c](const auto& req, auto& res) {
    send_png(res, c.pictures.job_boxplot(id_in(req, 1), picture_size(req, {800, 600})));
  }));
  s.Get("/api/v1/jobs/{job_id}/fsm.png", guarded([&c](const auto& req, auto& res) {
    const auto flag = [&req](const char* name) { return req.has_param(name) && req.get_param_value(name) != "0" && req.get_param_value(name) != "false"; };
    const int runs = integer_param(req, "runs", 10, 1, 100);
    send_png(res, c.pictures.job_fsm(id_in(req, 1), picture_size(req, {800, 600}), flag("simplify"), flag("usage") ? runs : 0));
  }));
  s.Get("/api/v1/jobs/{job_id}/reward.png", guarded([&c](const auto& req, auto& res) {
    send_png(res, c.pictures.job_reward(id_in(req, 1), picture_size(req, {900, 700}), integer_param(req, "iteration", -1, 0, 1 << 20),
                                        integer_param(req, "demo", 1, 1, 1 << 20)));
  }));
}

void install_job_routes(Routes& s, ApiContext& c) {
  const std::string job = "/api/v1/jobs/{job_id}";
  s.Get("/api/v1/jobs", guarded([&c](const auto& req, auto& res) {
    const int arena = integer_param(req, "arena_id", 0, 1, std::numeric_limits<int>::max());
    send_json(res, 200, c.jobs.list(arena > 0 ? std::optional<std::int64_t>(arena) : std::nullopt));
  }));
  s.Post("/api/v1/jobs", guarded([&c](const auto& req, auto& res) { send_json(res, 202, c.jobs.create(body_of(req))); }));
  s.Get(job, guarded([&c](const auto& req, auto& res) { send_json(res, 200, c.jobs.get(id_in(req, 1))); }));
  s.Post(job + "/cancel", guarded([&c](const auto& req, auto& res) { send_json(res, 202, c.jobs.cancel(id_in(req, 1))); }));
  s.Post(job + "/restart", guarded([&c](const auto& req, auto& res) { send_json(res, 202, c.jobs.restart(id_in(req, 1))); }));
  s.Get(job + "/portfolio", guarded([&c](const auto& req, auto& res) {
    const int size = integer_param(req, "size", 3, 1, 20);
    send_json(res, 200, portfolio_view(c.jobs.demo_cho_view(id_in(req, 1)), static_cast<std::size_t>(size)));
  }));
  s.Get(job + "/result", guarded([&c](const auto& req, auto& res) { res.set_content(c.jobs.result(id_in(req, 1)), kJson); }));
  s.Get(job + "/export.argos", guarded([&c](const auto& req, auto& res) {
    const std::int64_t id = id_in(req, 1);
    ArgosExportOptions options;
    options.fsm_config = c.jobs.best_pfsm(id, "network, which an .argos file does not carry");
    res.set_header("Content-Disposition", "attachment; filename=\"job-" + std::to_string(id) + ".argos\"");
    res.set_content(write_arena_argos(c.jobs.arena_of(id), options), "application/xml");
  }));
}

void install_misc_routes(Routes& s, ApiContext& c) {
  s.Get("/api/v1/info", guarded([&c, &s](const auto&, auto& res) {
    Json info = c.info();
    info["routes"] = s.list();
    send_json(res, 200, info);
  }));
  s.Get("/api/v1/openapi.yaml", guarded([](const auto&, auto& res) { res.set_content(std::string(openapi_yaml()), "application/yaml"); }));
  s.Get("/api/v1/presets", guarded([](const auto&, auto& res) {
    Json items = Json::array();
    for (const PresetInfo& p : preset_catalog()) items.push_back({{"key", p.key}, {"title", p.title}});
    send_json(res, 200, {{"presets", items}});
  }));
  s.Post("/api/v1/simulate", guarded([&c](const auto& req, auto& res) { send_json(res, 200, simulate(body_of(req), c.arenas, c.simulate_limits)); }));
  s.Post("/api/v1/assess", guarded([&c](const auto& req, auto& res) { send_json(res, 200, assess(body_of(req), c.arenas, c.simulate_limits)); }));
  s.Post("/api/v1/assessments", guarded([&c](const auto& req, auto& res) { send_json(res, 202, c.assessments.start(body_of(req))); }));
  s.Get("/api/v1/assessments/{assessment_id}", guarded([&c](const auto& req, auto& res) { send_json(res, 200, c.assessments.get(id_in(req, 1))); }));
  s.Post("/api/v1/assessments/{assessment_id}/cancel",
         guarded([&c](const auto& req, auto& res) { send_json(res, 202, c.assessments.cancel(id_in(req, 1))); }));
}

std::string default_code(int status) {
  switch (status) {
    case 400: return "bad_request";
    case 401: return "unauthorized";
    case 403: return "forbidden";
    case 404: return "not_found";
    case 405: return "method_not_allowed";
    case 413: return "payload_too_large";
    case 414: return "uri_too_long";
    default: return status >= 500 ? "internal_error" : "error";
  }
}

}  // namespace

void install_api(httplib::Server& s, ApiContext& c) {
  s.set_payload_max_length(c.max_body_bytes);
  s.set_pre_routing_handler([&c](const httplib::Request& req, httplib::Response& res) {
    const std::string query_token = req.get_param_value("token");
    const bool by_cookie = c.access.token_accepted("", cookie_value(req.get_header_value("Cookie"), kTokenCookie));
    if (!by_cookie && !c.access.token_accepted(req.get_header_value("Authorization"), query_token)) {
      send_error(res, ApiError(401, "unauthorized", "this server needs its token: Authorization: Bearer <token> or ?token=<token>"));
      return httplib::Server::HandlerResponse::Handled;
    }
    // A page opened with ?token= loads its scripts and styles without it: a cookie carries
    // the token for them (HttpOnly: no script reads it; Strict: no other site sends it).
    if (c.access.needs_token() && !query_token.empty() && !by_cookie)
      res.set_header("Set-Cookie", std::string(kTokenCookie) + "=" + query_token + "; Path=/; HttpOnly; SameSite=Strict");
    const bool reads = req.method == "GET" || req.method == "HEAD";
    if (!reads && !c.access.origin_accepted(req.get_header_value("Origin"))) {
      send_error(res, ApiError(403, "foreign_origin", "requests from the page at " + req.get_header_value("Origin") + " are refused"));
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  c.routes = std::make_shared<Routes>(s);
  install_misc_routes(*c.routes, c);
  install_arena_routes(*c.routes, c);
  install_job_routes(*c.routes, c);
  install_picture_routes(*c.routes, c);
  // Failures httplib produces itself (no route, body too large, unparsable request) get the
  // same JSON error shape as the API's own.
  s.set_error_handler([&c](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    std::string message = "the request failed";
    if (res.status == 404) message = "there is no " + req.path + " (the API is under /api/v1; GET /api/v1/info)";
    if (res.status == 413) message = "the request body is larger than the limit of " + std::to_string(c.max_body_bytes) + " bytes";
    if (res.status == 400) message = "the request is malformed";
    // cpp-httplib refuses a POST, PUT or PATCH that has neither a Content-Length nor a chunked
    // body, even an empty one (curl -X POST without -d sends such a request).
    if (res.status == 400 && (req.method == "POST" || req.method == "PUT" || req.method == "PATCH") && !req.has_header("Content-Length") &&
        !req.has_header("Transfer-Encoding"))
      message = "a " + req.method + " needs a Content-Length, even for an empty body (curl: -d '')";
    // httplib answers a request it could not parse without reading its body, and would read
    // that body as the next request on a kept-alive connection: close it instead.
    if (res.status == 400) res.set_header("Connection", "close");
    send_json(res, res.status, ApiError(res.status, default_code(res.status), message).body());
  });
  s.set_exception_handler([](const httplib::Request& req, httplib::Response& res, std::exception_ptr) {
    std::cerr << "studio serve: " << req.method << " " << req.path << ": unexpected failure\n";
    send_json(res, 500, ApiError(500, "internal_error", "the server failed on this request; nothing was changed").body());
  });
}

}  // namespace sms::server
