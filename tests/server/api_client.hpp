#pragma once
// The REST side of the integration tests: cpp-httplib's client with JSON in and out.
#include <httplib.h>

#include <string>

#include <nlohmann/json.hpp>

namespace sms::test {

using nlohmann::json;

struct Reply {
  int status = 0;  // 0: no answer at all
  std::string text;
  std::string etag;
  json body;  // parsed text, or null when it is not JSON

  const json& error() const { return body.at("error"); }
};

class Api {
 public:
  explicit Api(int port, httplib::Headers always = {}) : http_("127.0.0.1", port), always_(std::move(always)) {
    http_.set_read_timeout(120);
    http_.set_keep_alive(true);
    http_.set_tcp_nodelay(true);
  }

  Reply get(const std::string& path) { return reply(http_.Get(path.c_str(), always_)); }
  Reply post(const std::string& path, const std::string& body, const httplib::Headers& h = {}) {
    return reply(http_.Post(path.c_str(), with(h), body, "application/json"));
  }
  Reply post(const std::string& path, const json& body, const httplib::Headers& h = {}) { return post(path, body.dump(), h); }
  Reply put(const std::string& path, const json& body, const httplib::Headers& h = {}) {
    return reply(http_.Put(path.c_str(), with(h), body.dump(), "application/json"));
  }
  Reply patch(const std::string& path, const std::string& body, const httplib::Headers& h = {}) {
    return reply(http_.Patch(path.c_str(), with(h), body, "application/json"));
  }
  Reply patch(const std::string& path, const json& body, const httplib::Headers& h = {}) { return patch(path, body.dump(), h); }
  Reply del(const std::string& path, const httplib::Headers& h = {}) { return reply(http_.Delete(path.c_str(), with(h))); }
  // Any method, path and body as given (for requests the typed calls cannot make).
  Reply send(const std::string& method, const std::string& path, const std::string& body, const httplib::Headers& h = {}) {
    httplib::Request request;
    request.method = method;
    request.path = path;
    request.headers = with(h);
    request.body = body;
    if (!request.has_header("Content-Type")) request.set_header("Content-Type", "application/json");
    return reply(http_.send(request));
  }

  static httplib::Headers at(std::int64_t revision) { return {{"If-Match", "\"" + std::to_string(revision) + "\""}}; }

 private:
  httplib::Headers with(const httplib::Headers& h) const {
    httplib::Headers all = always_;
    all.insert(h.begin(), h.end());
    return all;
  }
  static Reply reply(const httplib::Result& r) {
    Reply out;
    if (!r) return out;
    out.status = r->status;
    out.text = r->body;
    out.etag = r->get_header_value("ETag");
    out.body = json::parse(r->body, nullptr, false);
    if (out.body.is_discarded()) out.body = nullptr;
    return out;
  }

  httplib::Client http_;
  httplib::Headers always_;
};

}  // namespace sms::test
