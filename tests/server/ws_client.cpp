#include "tests/server/ws_client.hpp"

#include <utility>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include <chrono>
#include <stdexcept>
#include <sys/socket.h>

namespace sms::test {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

struct WsClient::Impl {
  net::io_context io;
  websocket::stream<tcp::socket> ws{io};
  int timeout_ms = -1;

  void set_timeout(int ms) {
    if (ms == timeout_ms) return;
    timeval tv{ms / 1000, (ms % 1000) * 1000};
    setsockopt(ws.next_layer().native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    timeout_ms = ms;
  }
};

WsClient::WsClient(int port, const std::string& target, const std::string& origin, int receive_buffer)
    : impl_(std::make_unique<Impl>()) {
  tcp::endpoint endpoint(net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port));
  impl_->ws.next_layer().open(tcp::v4());
  if (receive_buffer > 0) impl_->ws.next_layer().set_option(net::socket_base::receive_buffer_size(receive_buffer));
  impl_->ws.next_layer().connect(endpoint);
  impl_->set_timeout(10000);
  if (!origin.empty())
    impl_->ws.set_option(websocket::stream_base::decorator([origin](websocket::request_type& r) { r.set(beast::http::field::origin, origin); }));
  websocket::response_type response;
  beast::error_code ec;
  impl_->ws.handshake(response, "127.0.0.1:" + std::to_string(port), target, ec);
  if (ec) throw std::runtime_error("the WebSocket upgrade failed: " + ec.message());
}

WsClient::~WsClient() {
  beast::error_code ignored;
  impl_->ws.next_layer().close(ignored);
}

void WsClient::send_text(const std::string& text) {
  impl_->ws.text(true);
  impl_->ws.write(net::buffer(text));
}

std::optional<nlohmann::json> WsClient::receive(int timeout_ms) {
  impl_->set_timeout(timeout_ms);
  beast::flat_buffer buffer;
  beast::error_code ec;
  impl_->ws.read(buffer, ec);
  if (ec) return std::nullopt;
  return nlohmann::json::parse(beast::buffers_to_string(buffer.data()));
}

std::vector<nlohmann::json> WsClient::receive_until(const std::function<bool(const nlohmann::json&)>& stop, int timeout_ms) {
  std::vector<nlohmann::json> out;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (std::chrono::steady_clock::now() < deadline) {
    auto m = receive(static_cast<int>(std::max<long>(1, std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count())));
    if (!m) break;
    out.push_back(*m);
    if (stop(*m)) return out;
  }
  throw std::runtime_error("the awaited WebSocket message did not arrive; got " + std::to_string(out.size()) + " others" +
                           (out.empty() ? "" : ", the last: " + out.back().dump().substr(0, 300)));
}

}  // namespace sms::test
