#include <chrono>
#include <optional>
#include <type_traits>
#include <utility>  // before Boost.Asio 1.74, whose awaitable.hpp uses std::exchange unincluded

#include <boost/asio.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/beast.hpp>
#include <boost/beast/ssl.hpp>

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

namespace {

// Connects, (with TLS: shakes hands), writes the request and reads the reply on `stream`, all
// within `timeout`; the outcome's error, or none.
template <typename Stream>
std::optional<beast::error_code> Exchange(net::io_context& ioc, Stream& stream,
                                          const tcp::resolver::results_type& endpoints,
                                          http::request<http::string_body>& request,
                                          http::response<http::string_body>& response,
                                          std::chrono::milliseconds timeout) {
  beast::flat_buffer buffer;
  std::optional<beast::error_code> outcome;
  auto finish = [&](beast::error_code ec) { outcome = ec; };
  auto exchange = [&] {
    http::async_write(stream, request, [&](beast::error_code written, size_t) {
      if (written) return finish(written);
      http::async_read(stream, buffer, response,
                       [&](beast::error_code read, size_t) { finish(read); });
    });
  };
  beast::get_lowest_layer(stream).expires_after(timeout);
  beast::get_lowest_layer(stream).async_connect(
      endpoints, [&](beast::error_code connected, const tcp::endpoint&) {
        if (connected) return finish(connected);
        if constexpr (std::is_same_v<Stream, beast::ssl_stream<beast::tcp_stream>>) {
          stream.async_handshake(net::ssl::stream_base::client, [&](beast::error_code shaken) {
            if (shaken) return finish(shaken);
            exchange();
          });
        } else {
          exchange();
        }
      });
  ioc.run_for(timeout + std::chrono::milliseconds(100));
  beast::error_code ignored;
  beast::get_lowest_layer(stream).socket().shutdown(tcp::socket::shutdown_both, ignored);
  return outcome;
}

}  // namespace

core::Result<HttpReply> HttpCall(const std::string& host, uint16_t port, const std::string& method,
                                 const std::string& target, const std::string& body,
                                 double timeout_s, const HttpHeaders& headers, const HttpTls& tls) {
  const std::string where = host + ":" + std::to_string(port);
  auto failed = [&](const beast::error_code& ec) {
    return core::Status::Error("cannot reach the orchestrator's terminal at " + where + ": " +
                               ec.message());
  };
  net::io_context ioc;
  tcp::resolver resolver(ioc);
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
  http::response<http::string_body> response;
  beast::error_code resolved;
  const auto endpoints = resolver.resolve(host, std::to_string(port), resolved);
  if (resolved) return failed(resolved);
  std::optional<beast::error_code> outcome;
  if (tls.on) {
    net::ssl::context context(net::ssl::context::tls_client);
    beast::error_code ec;
    context.load_verify_file(tls.ca_file, ec);
    if (ec) {
      return core::Status::Error("cannot use " + tls.ca_file +
                                 " to verify the terminal: " + ec.message());
    }
    context.set_verify_mode(net::ssl::verify_peer);
    beast::ssl_stream<beast::tcp_stream> stream(ioc, context);
    stream.set_verify_callback(net::ssl::host_name_verification(host));
    if (!v6) {  // SNI; SSL_set_tlsext_host_name() without its old-style cast
      SSL_ctrl(stream.native_handle(), SSL_CTRL_SET_TLSEXT_HOSTNAME, TLSEXT_NAMETYPE_host_name,
               const_cast<char*>(host.c_str()));
    }
    outcome = Exchange(ioc, stream, endpoints, request, response, timeout);
  } else {
    beast::tcp_stream stream(ioc);
    outcome = Exchange(ioc, stream, endpoints, request, response, timeout);
  }
  if (!outcome) return failed(beast::error::timeout);
  if (*outcome) return failed(*outcome);
  return HttpReply{static_cast<int>(response.result_int()), response.body()};
}

}  // namespace gf::terminal
