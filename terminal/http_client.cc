#include <chrono>
#include <optional>
#include <utility>  // before Boost.Asio 1.74, whose awaitable.hpp uses std::exchange unincluded

#include <boost/asio.hpp>
#include <boost/beast.hpp>

#include <terminal/http_client.h>

namespace gf::terminal {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;

// Every step is asynchronous and the whole call runs for at most `timeout_s`: Beast's stream
// timeout bounds asynchronous operations only, so a synchronous read could wait forever on a
// server that accepts and never answers.
HttpHeaders BearerToken(const std::string& token) { return {{"Authorization", "Bearer " + token}}; }

core::Result<HttpReply> HttpCall(const std::string& host, uint16_t port, const std::string& method,
                                 const std::string& target, const std::string& body,
                                 double timeout_s, const HttpHeaders& headers) {
  const std::string where = host + ":" + std::to_string(port);
  auto failed = [&](const beast::error_code& ec) {
    return core::Status::Error("cannot reach the orchestrator's terminal at " + where + ": " +
                               ec.message());
  };
  net::io_context ioc;
  tcp::resolver resolver(ioc);
  beast::tcp_stream stream(ioc);
  const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(timeout_s * 1000));
  http::request<http::string_body> request{method == "POST" ? http::verb::post : http::verb::get,
                                           target, 11};
  const bool v6 = host.find(':') != std::string::npos;
  request.set(http::field::host, (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port));
  request.set(http::field::user_agent, "guidefleet");
  if (method == "POST") {
    request.set(http::field::content_type, "application/json");
    request.body() = body;
    request.prepare_payload();
  }
  for (const auto& [name, value] : headers) request.set(name, value);
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  std::optional<beast::error_code> outcome;
  auto finish = [&](beast::error_code ec) { outcome = ec; };
  beast::error_code resolved;
  const auto endpoints = resolver.resolve(host, std::to_string(port), resolved);
  if (resolved) return failed(resolved);
  stream.expires_after(timeout);
  stream.async_connect(endpoints, [&](beast::error_code connected, const tcp::endpoint&) {
    if (connected) return finish(connected);
    http::async_write(stream, request, [&](beast::error_code written, size_t) {
      if (written) return finish(written);
      http::async_read(stream, buffer, response,
                       [&](beast::error_code read, size_t) { finish(read); });
    });
  });
  ioc.run_for(timeout + std::chrono::milliseconds(100));
  if (!outcome) return failed(beast::error::timeout);
  if (*outcome) return failed(*outcome);
  beast::error_code ignored;
  stream.socket().shutdown(tcp::socket::shutdown_both, ignored);
  return HttpReply{static_cast<int>(response.result_int()), response.body()};
}

}  // namespace gf::terminal
