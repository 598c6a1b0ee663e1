// BoundedWebSocket: a test's WebSocket client whose every operation ends within its timeout.
// Beast's stream timeouts bound asynchronous operations only, so a synchronous read on a page that
// never gets its frame would block the test forever; here each call runs its asynchronous
// operation on the client's own io_context for at most `timeout_s` and then gives up (the stream
// is closed, and later calls fail at once).
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <utility>  // before Boost.Asio 1.74, whose awaitable.hpp uses std::exchange unincluded
#include <vector>

#include <boost/asio.hpp>
#include <boost/beast.hpp>
#include <nlohmann/json.hpp>

namespace gf::terminal {

class BoundedWebSocket {
 public:
  // Connects to 127.0.0.1:`port` and upgrades at `target` with `headers` added to the upgrade
  // (Authorization, Origin, Cookie, ...); false on failure, refusal or timeout.
  bool Connect(uint16_t port, const std::string& target, double timeout_s = 10.0,
               std::vector<std::pair<std::string, std::string>> headers = {}) {
    namespace net = boost::asio;
    ws_.set_option(boost::beast::websocket::stream_base::decorator(
        [headers](boost::beast::websocket::request_type& request) {
          for (const auto& [name, value] : headers) request.set(name, value);
        }));
    const std::string host = "127.0.0.1:" + std::to_string(port);
    net::ip::tcp::resolver resolver(ioc_);
    boost::beast::error_code ec;
    const auto endpoints = resolver.resolve("127.0.0.1", std::to_string(port), ec);
    if (ec) return false;
    return Run(timeout_s, [&](auto done) {
      boost::beast::get_lowest_layer(ws_).async_connect(
          endpoints, [this, host, target, done](boost::beast::error_code connected, const auto&) {
            if (connected) return done(connected);
            ws_.async_handshake(host, target, done);
          });
    });
  }

  // The next message as JSON; nullopt when none arrives within `timeout_s` (or it is not JSON).
  std::optional<nlohmann::json> Read(double timeout_s = 10.0) {
    boost::beast::flat_buffer buffer;
    const bool ok = Run(timeout_s, [&](auto done) {
      ws_.async_read(buffer, [done](boost::beast::error_code ec, size_t) { done(ec); });
    });
    if (!ok) return std::nullopt;
    auto parsed =
        nlohmann::json::parse(boost::beast::buffers_to_string(buffer.data()), nullptr, false);
    if (parsed.is_discarded()) return std::nullopt;
    return parsed;
  }

  bool Write(const std::string& text, double timeout_s = 10.0) {
    return Run(timeout_s, [&](auto done) {
      ws_.async_write(boost::asio::buffer(text),
                      [done](boost::beast::error_code ec, size_t) { done(ec); });
    });
  }

  void Close(double timeout_s = 5.0) {
    Run(timeout_s,
        [&](auto done) { ws_.async_close(boost::beast::websocket::close_code::normal, done); });
  }

 private:
  // Starts an operation that calls `done(error_code)` when it ends, and runs it for at most
  // `timeout_s`; true when it ended without error in time.
  template <typename Start>
  bool Run(double timeout_s, Start start) {
    if (broken_) return false;
    std::optional<boost::beast::error_code> outcome;
    ioc_.restart();
    start([&outcome](boost::beast::error_code ec) { outcome = ec; });
    ioc_.run_for(std::chrono::milliseconds(static_cast<int64_t>(timeout_s * 1000)));
    if (!outcome) {
      // Timed out: abandon the stream (its pending handler is dropped with the io_context's work).
      broken_ = true;
      boost::beast::error_code ignored;
      boost::beast::get_lowest_layer(ws_).socket().close(ignored);
      ioc_.restart();
      ioc_.run_for(std::chrono::milliseconds(100));
      return false;
    }
    if (*outcome) broken_ = true;
    return !*outcome;
  }

  boost::asio::io_context ioc_;
  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_{ioc_};
  bool broken_ = false;
};

}  // namespace gf::terminal
