#include "studio/server/ws_hub.hpp"

// Boost 1.74's asio/awaitable.hpp uses std::exchange without including <utility> (C++20).
#include <utility>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

#include "studio/server/api_error.hpp"

#include <deque>
#include <map>
#include <mutex>
#include <thread>

namespace sms::server {

namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using Json = nlohmann::ordered_json;
using Message = std::shared_ptr<const std::string>;

Message message_of(const Json& json) { return std::make_shared<const std::string>(json_text(json)); }

Json error_message(const std::string& code, const std::string& text) {
  return {{"type", "error"}, {"error", {{"code", code}, {"message", text}}}};
}

}  // namespace

class Session;

struct WsHub::Impl {
  Impl(HistoryProvider h, Authoriser a, std::size_t limit) : history(std::move(h)), authorise(std::move(a)), max_queued(limit) {}

  void accept_next();
  void add(const std::shared_ptr<Session>& session);
  void remove(Session* session);
  void subscribe(const std::shared_ptr<Session>& session, const std::string& topic);
  void unsubscribe(Session* session, const std::string& topic);

  HistoryProvider history;
  Authoriser authorise;
  std::size_t max_queued;
  net::io_context io{1};
  std::optional<tcp::acceptor> acceptor;
  std::thread thread;
  mutable std::mutex mutex;
  struct Subscriber {
    std::weak_ptr<Session> session;
    std::int64_t covered_seq = 0;
  };
  std::map<std::string, std::map<Session*, Subscriber>> topics;
  std::map<Session*, std::weak_ptr<Session>> sessions;
};

// One client: an HTTP upgrade request, then WebSocket messages both ways. Every operation on
// the stream runs on the session's strand; send() and drop() post onto it.
class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, WsHub::Impl& hub) : ws_(std::move(socket)), hub_(hub) {}

  void start() {
    net::dispatch(ws_.get_executor(), [self = shared_from_this()] { self->read_upgrade(); });
  }

  // bounded: a full queue drops the client (history is sent unbounded: it is finite).
  void send(const Message& message, bool bounded = true) {
    std::lock_guard lock(mutex_);
    if (closed_) return;
    if (bounded && queue_.size() >= hub_.max_queued) {
      closed_ = true;
      queue_.clear();
      net::post(ws_.get_executor(), [self = shared_from_this()] { self->close_socket(); });
      return;
    }
    queue_.push_back(message);
    if (!writing_) {
      writing_ = true;
      net::post(ws_.get_executor(), [self = shared_from_this()] { self->write_next(); });
    }
  }

  // On the strand only.
  void close_socket() {
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ignored);
    beast::get_lowest_layer(ws_).socket().close(ignored);
    finish();
  }

 private:
  void read_upgrade() {
    beast::get_lowest_layer(ws_).expires_after(std::chrono::seconds(15));
    http::async_read(ws_.next_layer(), buffer_, request_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_upgrade(ec); });
  }

  void on_upgrade(beast::error_code ec) {
    if (ec) return finish();
    if (!websocket::is_upgrade(request_)) return refuse(426, "upgrade_required", "this port speaks WebSocket: connect with ws://");
    const UpgradeRequest upgrade{std::string(request_.target()), std::string(request_[http::field::origin]),
                                 std::string(request_[http::field::authorization]), std::string(request_[http::field::cookie])};
    if (const auto refusal = hub_.authorise(upgrade)) return refuse(refusal->status, "refused", refusal->message);
    beast::get_lowest_layer(ws_).expires_never();
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(64 * 1024);
    ws_.async_accept(request_, [self = shared_from_this()](beast::error_code e) {
      if (e) return self->finish();
      self->hub_.add(self);
      self->read_next();
    });
  }

  void refuse(int status, const std::string& code, const std::string& text) {
    response_.result(static_cast<http::status>(status));
    response_.version(request_.version());
    response_.set(http::field::content_type, "application/json");
    response_.body() = json_text(Json{{"error", {{"code", code}, {"message", text}}}});
    response_.keep_alive(false);
    response_.prepare_payload();
    http::async_write(ws_.next_layer(), response_, [self = shared_from_this()](beast::error_code, std::size_t) { self->close_socket(); });
  }

  void read_next() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->finish();
      const std::string text = beast::buffers_to_string(self->buffer_.data());
      self->buffer_.consume(self->buffer_.size());
      self->handle(text);
      self->read_next();
    });
  }

  void handle(const std::string& text) {
    Json request;
    try {
      request = Json::parse(text);
    } catch (const Json::exception&) {  // a syntax error, or a number no double holds (1e400)
      return send(message_of(error_message("malformed_json", "a message must be a JSON object with a \"type\"")));
    }
    const std::string type = request.is_object() && request.contains("type") && request["type"].is_string() ? request["type"].get<std::string>() : "";
    const std::string topic = request.is_object() && request.contains("topic") && request["topic"].is_string() ? request["topic"].get<std::string>() : "";
    if (type == "ping") return send(message_of({{"type", "pong"}}));
    if ((type == "subscribe" || type == "unsubscribe") && topic.empty())
      return send(message_of(error_message("bad_request", type + " needs a \"topic\": \"job:<id>\" or \"arena:<id>\"")));
    if (type == "subscribe") return hub_.subscribe(shared_from_this(), topic);
    if (type == "unsubscribe") {
      hub_.unsubscribe(this, topic);
      return send(message_of({{"type", "unsubscribed"}, {"topic", topic}}));
    }
    send(message_of(error_message("bad_request", "unknown message type '" + type + "': use subscribe, unsubscribe or ping")));
  }

  void write_next() {
    Message message;
    {
      std::lock_guard lock(mutex_);
      if (closed_ || queue_.empty()) {
        writing_ = false;
        return;
      }
      message = queue_.front();
    }
    ws_.text(true);
    ws_.async_write(net::buffer(*message), [self = shared_from_this(), message](beast::error_code ec, std::size_t) {
      if (ec) return self->finish();
      {
        std::lock_guard lock(self->mutex_);
        if (!self->queue_.empty()) self->queue_.pop_front();
      }
      self->write_next();
    });
  }

  void finish() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
      queue_.clear();
    }
    hub_.remove(this);
  }

  websocket::stream<beast::tcp_stream> ws_;
  WsHub::Impl& hub_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
  http::response<http::string_body> response_;
  std::mutex mutex_;
  std::deque<Message> queue_;
  bool writing_ = false, closed_ = false;
};

void WsHub::Impl::accept_next() {
  acceptor->async_accept(net::make_strand(io), [this](beast::error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted || !acceptor->is_open()) return;
    if (!ec) {
      // A bounded kernel buffer per client, so a stalled client is noticed (its queue fills)
      // after a few hundred kilobytes rather than after the several megabytes Linux would
      // otherwise buffer for it.
      beast::error_code ignored;
      socket.set_option(net::socket_base::send_buffer_size(256 * 1024), ignored);
      socket.set_option(tcp::no_delay(true), ignored);
      std::make_shared<Session>(std::move(socket), *this)->start();
    }
    accept_next();
  });
}

void WsHub::Impl::add(const std::shared_ptr<Session>& session) {
  std::lock_guard lock(mutex);
  sessions[session.get()] = session;
}

void WsHub::Impl::remove(Session* session) {
  std::lock_guard lock(mutex);
  sessions.erase(session);
  for (auto& [topic, subscribers] : topics) subscribers.erase(session);
}

void WsHub::Impl::subscribe(const std::shared_ptr<Session>& session, const std::string& topic) {
  std::lock_guard lock(mutex);
  std::optional<WsHub::History> past;
  try {
    past = history(topic);
  } catch (const std::exception& e) {
    session->send(message_of(error_message("unavailable", std::string("the history of ") + topic + " cannot be read: " + e.what())));
    return;
  }
  if (!past) {
    session->send(message_of(error_message("unknown_topic", "there is no topic '" + topic + "': use job:<id> or arena:<id> of an existing one")));
    return;
  }
  session->send(message_of({{"type", "subscribed"}, {"topic", topic}}), false);
  for (const std::string& m : past->messages) session->send(std::make_shared<const std::string>(m), false);
  topics[topic][session.get()] = {session, past->last_seq};
}

void WsHub::Impl::unsubscribe(Session* session, const std::string& topic) {
  std::lock_guard lock(mutex);
  if (const auto it = topics.find(topic); it != topics.end()) it->second.erase(session);
}

WsHub::WsHub(HistoryProvider history, Authoriser authorise, std::size_t max_queued_messages)
    : impl_(std::make_unique<Impl>(std::move(history), std::move(authorise), max_queued_messages)) {}

WsHub::~WsHub() { stop(); }

int WsHub::listen(const std::string& host, int port) {
  const tcp::endpoint endpoint(net::ip::make_address(host), static_cast<unsigned short>(port));
  impl_->acceptor.emplace(impl_->io);
  impl_->acceptor->open(endpoint.protocol());
  impl_->acceptor->set_option(net::socket_base::reuse_address(true));
  impl_->acceptor->bind(endpoint);
  impl_->acceptor->listen(net::socket_base::max_listen_connections);
  const int bound = impl_->acceptor->local_endpoint().port();
  impl_->accept_next();
  impl_->thread = std::thread([this] { impl_->io.run(); });
  return bound;
}

void WsHub::publish(const std::string& topic, const std::string& message, std::int64_t seq) {
  const Message shared = std::make_shared<const std::string>(message);
  std::lock_guard lock(impl_->mutex);
  const auto it = impl_->topics.find(topic);
  if (it == impl_->topics.end()) return;
  for (auto& [key, subscriber] : it->second) {
    if (seq > 0 && seq <= subscriber.covered_seq) continue;
    if (auto session = subscriber.session.lock()) session->send(shared);
  }
}

std::size_t WsHub::client_count() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->sessions.size();
}

void WsHub::stop() {
  if (!impl_->thread.joinable()) return;
  net::post(impl_->io, [this] {
    beast::error_code ignored;
    impl_->acceptor->close(ignored);
    std::vector<std::shared_ptr<Session>> open;
    {
      std::lock_guard lock(impl_->mutex);
      for (auto& [key, weak] : impl_->sessions)
        if (auto s = weak.lock()) open.push_back(s);
    }
    for (auto& s : open) s->close_socket();
    impl_->io.stop();
  });
  impl_->thread.join();
}

}  // namespace sms::server
