// Safe defaults: loopback unless a token is given, the token on every request and upgrade,
// foreign browser origins refused.
#include <doctest/doctest.h>

#include "tests/server/api_client.hpp"
#include "tests/server/server_process.hpp"
#include "tests/server/ws_client.hpp"

using namespace sms::test;

namespace {

// The status a refused WebSocket upgrade gets, read as plain HTTP (a refusal is an ordinary
// HTTP response; an accepted upgrade is 101 and must be tested with WsClient instead).
int refused_upgrade_status(int port, const std::string& target, const std::string& origin = "") {
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(5);
  httplib::Headers h{{"Connection", "Upgrade"}, {"Upgrade", "websocket"}, {"Sec-WebSocket-Version", "13"},
                     {"Sec-WebSocket-Key", "dGhlIHNhbXBsZSBub25jZQ=="}};
  if (!origin.empty()) h.emplace("Origin", origin);
  const auto r = c.Get(target.c_str(), h);
  return r ? r->status : 0;
}

}  // namespace

TEST_CASE("binding a non-loopback address without a token is refused with a clear message") {
  TempDir data;
  std::string error;
  CHECK(run_serve_to_end({"--host", "0.0.0.0", "--port", "0", "--data", data.path().string()}, error) == 1);
  CHECK(error.find("--token") != std::string::npos);
}

TEST_CASE("with a token, every request and WebSocket upgrade must carry it") {
  TempDir data;
  ServerProcess server(data.path(), {"--token", "s3cret"});
  Api anonymous(server.http_port());
  const Reply refused = anonymous.get("/api/v1/info");
  CHECK(refused.status == 401);
  CHECK(refused.error()["code"] == "unauthorized");
  CHECK(anonymous.get("/api/v1/info?token=wrong").status == 401);
  CHECK(anonymous.get("/api/v1/info?token=s3cret").status == 200);
  Api bearer(server.http_port(), {{"Authorization", "Bearer s3cret"}});
  CHECK(bearer.get("/api/v1/info").status == 200);
  CHECK(bearer.post("/api/v1/arenas", json{{"preset", "aac"}}).status == 201);

  // A page opened with ?token= gets a cookie that carries the token for its scripts.
  httplib::Client browser("127.0.0.1", server.http_port());
  const auto page = browser.Get("/?token=s3cret");
  REQUIRE(page);
  CHECK(page->status == 200);
  CHECK(page->get_header_value("Set-Cookie").find("sms_token=s3cret; Path=/; HttpOnly; SameSite=Strict") == 0);
  const auto script = browser.Get("/js/main.js", {{"Cookie", "theme=dark; sms_token=s3cret"}});
  REQUIRE(script);
  CHECK(script->status == 200);
  CHECK(browser.Get("/js/main.js", {{"Cookie", "sms_token=wrong"}})->status == 401);
  CHECK(browser.Get("/js/main.js")->status == 401);

  CHECK_THROWS_AS(WsClient(server.ws_port()), std::runtime_error);
  CHECK(refused_upgrade_status(server.ws_port(), "/") == 401);
  CHECK(refused_upgrade_status(server.ws_port(), "/?token=guess") == 401);
  WsClient allowed(server.ws_port(), "/?token=s3cret");
  allowed.send(json{{"type", "ping"}});
  CHECK(allowed.receive()->at("type") == "pong");
}

TEST_CASE("pages from a foreign origin can neither write nor open a WebSocket") {
  TempDir data;
  ServerProcess server(data.path());
  Api foreign(server.http_port(), {{"Origin", "http://evil.example"}});
  const Reply write = foreign.post("/api/v1/arenas", json{{"preset", "aac"}});
  CHECK(write.status == 403);
  CHECK(write.error()["code"] == "foreign_origin");
  Api own(server.http_port(), {{"Origin", "http://127.0.0.1:" + std::to_string(server.http_port())}});
  CHECK(own.post("/api/v1/arenas", json{{"preset", "aac"}}).status == 201);
  CHECK(Api(server.http_port()).get("/api/v1/arenas").body["arenas"].size() == 1);

  CHECK_THROWS_AS(WsClient(server.ws_port(), "/", "http://evil.example"), std::runtime_error);
  CHECK(refused_upgrade_status(server.ws_port(), "/", "http://evil.example") == 403);
  WsClient same_origin(server.ws_port(), "/", "http://localhost:" + std::to_string(server.http_port()));
  same_origin.send(json{{"type", "ping"}});
  CHECK(same_origin.receive()->at("type") == "pong");
}

TEST_CASE("static files are served from web/ and no request path escapes it") {
  TempDir data;
  ServerProcess server(data.path());
  Api api(server.http_port());
  const Reply index = api.get("/");
  CHECK(index.status == 200);
  CHECK(index.text.find("<html") != std::string::npos);
  const Reply escape = api.get("/../CMakeLists.txt");
  CHECK(escape.status != 200);
  const Reply encoded = api.get("/%2e%2e/CMakeLists.txt");
  CHECK(encoded.status != 200);
}
