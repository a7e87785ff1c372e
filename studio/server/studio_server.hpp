#pragma once
// `studio serve`: the store, the job manager, the WebSocket hub and the REST API, put
// together and started and stopped in the right order.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "studio/server/job_manager.hpp"
#include "studio/server/simulate_service.hpp"

namespace sms::server {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;
  int ws_port = -1;  // -1: port + 1 (or any free one when port is 0)
  std::filesystem::path data_dir = "studio-data";
  std::filesystem::path web_dir;  // served at /; empty: none
  std::string token;
  std::vector<std::string> extra_origins;
  std::size_t max_body_bytes = 4 << 20;
  int http_threads = 64;  // httplib holds one per open keep-alive connection
  std::size_t ws_queue = 1024;  // messages waiting for one WebSocket client before it is dropped
  JobOptions jobs;
  SimulateLimits simulate;
  std::string version;
};

class StudioServer {
 public:
  // Opens the store (marking jobs a previous process left unfinished as interrupted). Throws
  // std::runtime_error with a message for the user on any failure.
  explicit StudioServer(ServerOptions options);
  ~StudioServer();
  StudioServer(const StudioServer&) = delete;
  StudioServer& operator=(const StudioServer&) = delete;

  void bind();  // both ports; throws std::runtime_error naming the one that failed
  // One HTTP request's bytes handled in this process, as a connection's would be, without
  // binding a port: the response's bytes (empty when the request could not be read at all).
  // For the REST fuzz target (tests/fuzz/rest_target.cpp); not while run() serves.
  std::string answer(std::string_view request);
  int http_port() const { return http_port_; }
  int ws_port() const { return ws_port_; }
  int interrupted_at_start() const { return interrupted_at_start_; }
  void run();   // serves until stop()
  void stop();  // from any thread

  struct Parts;
  class HttpServer;

 private:
  void install_routes();  // the API and the web directory on the HTTP server, once

  ServerOptions options_;
  std::unique_ptr<Parts> parts_;
  bool routes_installed_ = false;
  int http_port_ = 0, ws_port_ = 0, interrupted_at_start_ = 0;
};

}  // namespace sms::server
