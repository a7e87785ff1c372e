#pragma once
// The WebSocket side of the server (Boost.Beast, its own port): clients subscribe to topics
// ("job:<id>", "arena:<id>"), first receive the topic's history, then every message published
// to it. Each client has a bounded queue: a client too slow to keep up is dropped, never the
// server. All I/O runs on one thread; publish() may be called from any thread.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sms::server {

struct UpgradeRequest {
  std::string target;         // "/ws?token=..."
  std::string origin;         // the Origin header ("" when absent)
  std::string authorization;  // the Authorization header
  std::string cookie;         // the Cookie header
};

// Why an upgrade is refused: an HTTP status and a message.
struct Refusal {
  int status = 403;
  std::string message;
};

class WsHub {
 public:
  struct History {
    std::vector<std::string> messages;
    std::int64_t last_seq = 0;  // published messages with seq <= this are already in messages
  };
  // nullopt: no such topic. Called with the hub's lock held, so it and publish() never interleave.
  using HistoryProvider = std::function<std::optional<History>(const std::string& topic)>;
  using Authoriser = std::function<std::optional<Refusal>(const UpgradeRequest&)>;

  WsHub(HistoryProvider history, Authoriser authorise, std::size_t max_queued_messages = 1024);
  ~WsHub();
  WsHub(const WsHub&) = delete;
  WsHub& operator=(const WsHub&) = delete;

  // Binds and starts the I/O thread; returns the bound port (port 0: any free one).
  int listen(const std::string& host, int port);
  // seq > 0: skipped for subscribers whose history already held it.
  void publish(const std::string& topic, const std::string& message, std::int64_t seq = 0);
  std::size_t client_count() const;
  void stop();

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace sms::server
