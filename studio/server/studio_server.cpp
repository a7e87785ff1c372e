#include "studio/server/studio_server.hpp"

#include <httplib.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>

#include "core/missions/catalog.hpp"
#include "studio/server/access_policy.hpp"
#include "studio/server/arena_service.hpp"
#include "studio/render/render_thread.hpp"
#include "studio/server/http_api.hpp"
#include "studio/server/picture_service.hpp"
#include "studio/server/simulate_service.hpp"
#include "studio/server/ws_hub.hpp"
#include "studio/store/studio_store.hpp"

namespace sms::server {

namespace {

Json arena_topic_history(ArenaService& arenas, std::int64_t id, WsHub::History& out) {
  const Json view = arenas.get(id);
  out.last_seq = view["revision"].get<std::int64_t>();
  return {{"type", "arena.snapshot"}, {"topic", "arena:" + std::to_string(id)}, {"revision", view["revision"]}, {"arena", view["arena"]}};
}

std::optional<std::int64_t> id_after(const std::string& topic, const std::string& prefix) {
  if (topic.rfind(prefix, 0) != 0 || topic.size() == prefix.size() || topic.size() > prefix.size() + 18) return std::nullopt;
  std::int64_t id = 0;
  for (std::size_t i = prefix.size(); i < topic.size(); ++i) {
    if (topic[i] < '0' || topic[i] > '9') return std::nullopt;
    id = id * 10 + (topic[i] - '0');
  }
  return id;
}

Json behaviours_json() {
  return Json::array({{{"id", 0}, {"name", "exploration"}, {"parameters", {{{"name", "rwm"}, {"min", 1}, {"max", 100}}}}},
                      {{"id", 1}, {"name", "stop"}, {"parameters", Json::array()}},
                      {{"id", 2}, {"name", "phototaxis"}, {"parameters", Json::array()}},
                      {{"id", 3}, {"name", "anti-phototaxis"}, {"parameters", Json::array()}},
                      {{"id", 4}, {"name", "attraction"}, {"parameters", {{{"name", "att"}, {"min", 1}, {"max", 5}}}}},
                      {{"id", 5}, {"name", "repulsion"}, {"parameters", {{{"name", "rep"}, {"min", 1}, {"max", 5}}}}}});
}

Json conditions_json() {
  const Json probability = {{{"name", "p"}, {"min", 0}, {"max", 1}}};
  const Json neighbours = {{{"name", "p"}, {"meaning", "xi"}, {"min", 1}, {"max", 10}}, {{"name", "w"}, {"meaning", "eta"}, {"min", 0}, {"max", 20}}};
  return Json::array({{{"id", 0}, {"name", "black-floor"}, {"parameters", probability}},
                      {{"id", 1}, {"name", "gray-floor"}, {"parameters", probability}},
                      {{"id", 2}, {"name", "white-floor"}, {"parameters", probability}},
                      {{"id", 3}, {"name", "neighbour-count"}, {"parameters", neighbours}},
                      {{"id", 4}, {"name", "inverted-neighbour-count"}, {"parameters", neighbours}},
                      {{"id", 5}, {"name", "fixed-probability"}, {"parameters", probability}}});
}

// One connection's bytes without a socket: what is read comes from the request given, what is
// written is kept.
class BufferedConnection : public httplib::Stream {
 public:
  explicit BufferedConnection(std::string_view request) : request_(request) {}
  bool is_readable() const override { return position_ < request_.size(); }
  bool is_writable() const override { return true; }
  ssize_t read(char* ptr, std::size_t size) override {
    const std::size_t n = std::min(size, request_.size() - position_);
    std::copy_n(request_.data() + position_, n, ptr);
    position_ += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char* ptr, std::size_t size) override {
    written_.append(ptr, size);
    return static_cast<ssize_t>(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override { ip = "127.0.0.1", port = 0; }
  void get_local_ip_and_port(std::string& ip, int& port) const override { ip = "127.0.0.1", port = 0; }
  socket_t socket() const override { return INVALID_SOCKET; }
  std::string take_written() { return std::move(written_); }

 private:
  std::string_view request_;
  std::size_t position_ = 0;
  std::string written_;
};

}  // namespace

// httplib's server with one more way in: a request's bytes handled as a connection's are
// (parsing, access checks, routing, handlers, error answers), and the response's bytes back.
class StudioServer::HttpServer : public httplib::Server {
 public:
  std::string answer(std::string_view request) {
    BufferedConnection connection(request);
    bool closed = false;
    process_request(connection, true, closed, [](httplib::Request&) {});
    return connection.take_written();
  }
};

// The jobs keep their run caches beside the store.
JobOptions job_options(const ServerOptions& o) {
  JobOptions jobs = o.jobs;
  if (jobs.run_cache_dir.empty()) jobs.run_cache_dir = o.data_dir / "run-caches";
  return jobs;
}

struct StudioServer::Parts {
  explicit Parts(const ServerOptions& o)
      : store(o.data_dir),
        access(o.token, AccessPolicy::own_origins(o.host, o.port, o.extra_origins)),
        hub([this](const std::string& topic) { return history(topic); },
            [this](const UpgradeRequest& r) { return authorise(r); }, o.ws_queue),
        arenas(store, [this](const ArenaChange& change) { publish_arena(change); }),
        jobs(store, job_options(o), [this](const std::string& topic, const Json& message, std::int64_t seq) { hub.publish(topic, message.dump(), seq); }),
        pictures(arenas, jobs, renders),
        assessments(arenas, o.simulate, [this](const std::string& topic, const Json& message) { hub.publish(topic, message.dump(), 0); }) {}

  std::optional<WsHub::History> history(const std::string& topic) {
    WsHub::History h;
    if (const auto id = id_after(topic, "job:")) {
      const auto past = jobs.history(*id);
      if (!past) return std::nullopt;
      for (const Json& m : past->messages) h.messages.push_back(m.dump());
      h.last_seq = past->last_seq;
      return h;
    }
    if (const auto view = assessments.topic_view(topic)) {
      h.messages.push_back(view->dump());
      return h;
    }
    if (const auto id = id_after(topic, "arena:")) {
      try {
        h.messages.push_back(arena_topic_history(arenas, *id, h).dump());
      } catch (const ApiError&) {
        return std::nullopt;
      }
      return h;
    }
    return std::nullopt;
  }

  std::optional<Refusal> authorise(const UpgradeRequest& r) const {
    if (!access.token_accepted(r.authorization, query_value(r.target, "token")) &&
        !access.token_accepted("", cookie_value(r.cookie, kTokenCookie)))
      return Refusal{401, "this server needs its token: ?token=<token> or Authorization: Bearer <token>"};
    if (!access.origin_accepted(r.origin)) return Refusal{403, "WebSocket connections from the page at " + r.origin + " are refused"};
    return std::nullopt;
  }

  void publish_arena(const ArenaChange& c) {
    const std::string topic = "arena:" + std::to_string(c.arena_id);
    Json message{{"type", c.kind == "deleted" ? "arena.deleted" : "arena.changed"},
                 {"topic", topic},
                 {"revision", c.revision},
                 {"change", {{"kind", c.kind}, {"collection", c.collection}, {"element_id", c.element_id}}},
                 {"by", c.by},
                 {"arena", c.arena}};
    hub.publish(topic, message.dump(), c.kind == "deleted" ? 0 : c.revision);
  }

  store::StudioStore store;
  AccessPolicy access;
  WsHub hub;
  ArenaService arenas;
  JobManager jobs;
  render::RenderThread renders;
  PictureService pictures;
  AssessmentJobs assessments;
  HttpServer http;
  std::unique_ptr<ApiContext> api;
};

StudioServer::StudioServer(ServerOptions options) : options_(std::move(options)) {
  if (!is_loopback_host(options_.host) && options_.token.empty())
    throw std::runtime_error("binding " + options_.host +
                             " would let any machine that reaches it edit arenas and start jobs: give --token SECRET (then every "
                             "request must carry it), or bind 127.0.0.1");
  try {
    parts_ = std::make_unique<Parts>(options_);
  } catch (const store::StoreError& e) {
    throw std::runtime_error(e.what());
  }
  interrupted_at_start_ = parts_->store.mark_unfinished_jobs_interrupted();
}

StudioServer::~StudioServer() { stop(); }

void StudioServer::bind() {
  install_routes();
  Parts& p = *parts_;
  if (options_.port == 0) {
    http_port_ = p.http.bind_to_any_port(options_.host);
  } else {
    http_port_ = p.http.bind_to_port(options_.host, options_.port) ? options_.port : -1;
  }
  if (http_port_ <= 0) throw std::runtime_error("cannot listen on " + options_.host + ":" + std::to_string(options_.port) + " (in use?)");
  // Browsers name the port they reached us on: with --port 0 it is known only now.
  p.access = AccessPolicy(options_.token, AccessPolicy::own_origins(options_.host, http_port_, options_.extra_origins));
  const int wanted_ws = options_.ws_port >= 0 ? options_.ws_port : (options_.port == 0 ? 0 : options_.port + 1);
  try {
    ws_port_ = p.hub.listen(options_.host, wanted_ws);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot listen for WebSocket clients on " + options_.host + ":" + std::to_string(wanted_ws) + ": " + e.what());
  }
}

std::string StudioServer::answer(std::string_view request) {
  if (!routes_installed_) install_routes();
  return parts_->http.answer(request);
}

void StudioServer::install_routes() {
  routes_installed_ = true;
  Parts& p = *parts_;
  p.api = std::make_unique<ApiContext>(ApiContext{p.arenas, p.jobs, p.pictures, p.assessments, {}, p.access, options_.max_body_bytes, options_.simulate, nullptr});
  p.api->info = [this] {
    Json missions = Json::array();
    for (const auto& m : missions::objective_catalog())
      missions.push_back({{"name", m.name},
                          {"title", m.title},
                          {"direction", m.direction == missions::Direction::Maximise ? "maximise" : "minimise"}});
    return Json{{"name", "Swarm Mission Studio"},
                {"version", options_.version},
                {"api", "/api/v1"},
                {"websocket", {{"port", ws_port_}, {"path", "/"}, {"clients", parts_->hub.client_count()}}},
                {"missions", missions},
                {"behaviours", behaviours_json()},
                {"conditions", conditions_json()},
                {"limits", {{"max_body_bytes", options_.max_body_bytes}, {"simulate_max_runs", options_.simulate.max_runs},
                            {"simulate_max_length_s", options_.simulate.max_length_s}, {"concurrent_jobs", options_.jobs.concurrent},
                            {"max_queued_jobs", options_.jobs.max_queued}}},
                {"token_required", parts_->access.needs_token()}};
  };
  const int threads = options_.http_threads;
  p.http.new_task_queue = [threads] { return new httplib::ThreadPool(static_cast<std::size_t>(threads)); };
  // httplib writes a response's headers and body separately: without TCP_NODELAY, Nagle's
  // algorithm meets the client's delayed ACK and every small response waits about 40 ms.
  p.http.set_tcp_nodelay(true);
  // httplib closes a keep-alive connection after 5 requests by default, and its listen backlog
  // is 5: under load the reconnections overflow the backlog and dropped SYNs wait a second.
  p.http.set_keep_alive_max_count(100000);
  install_api(p.http, *p.api);
  if (!options_.web_dir.empty() && !p.http.set_mount_point("/", options_.web_dir.string()))
    throw std::runtime_error("the web directory " + options_.web_dir.string() + " does not exist");
  p.http.set_file_extension_and_mimetype_mapping("mjs", "text/javascript");
}

void StudioServer::run() { parts_->http.listen_after_bind(); }

void StudioServer::stop() {
  if (!parts_) return;
  parts_->http.stop();
  parts_->jobs.shutdown();
  parts_->hub.stop();
}

}  // namespace sms::server
