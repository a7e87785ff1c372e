#pragma once
// A blocking WebSocket client for the tests (Boost.Beast), with a receive timeout so a
// missing message fails the test instead of hanging it.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sms::test {

class WsClient {
 public:
  // Connects and upgrades; throws std::runtime_error with the server's refusal when refused.
  // receive_buffer > 0 shrinks the socket's receive buffer (a client that barely takes data).
  WsClient(int port, const std::string& target = "/", const std::string& origin = "", int receive_buffer = 0);
  ~WsClient();
  WsClient(const WsClient&) = delete;
  WsClient& operator=(const WsClient&) = delete;

  void send(const nlohmann::json& message) { send_text(message.dump()); }
  void send_text(const std::string& text);
  void subscribe(const std::string& topic) { send({{"type", "subscribe"}, {"topic", topic}}); }
  // The next message, or nullopt after `timeout_ms` without one (or when the server closed).
  std::optional<nlohmann::json> receive(int timeout_ms = 10000);
  // Messages until one satisfies `stop` (included); empty optional-free: throws on timeout.
  std::vector<nlohmann::json> receive_until(const std::function<bool(const nlohmann::json&)>& stop, int timeout_ms = 60000);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace sms::test
