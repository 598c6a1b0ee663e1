#include <chrono>
#include <utility>  // before Boost.Asio 1.74, whose awaitable.hpp uses std::exchange unincluded

#include <boost/asio.hpp>
#include <boost/beast.hpp>
#include <terminal/http_client.h>

namespace gf::terminal {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;

core::Result<HttpReply> HttpCall(const std::string& host, uint16_t port, const std::string& method,
                                 const std::string& target, const std::string& body,
                                 double timeout_s) {
  const std::string where = host + ":" + std::to_string(port);
  try {
    net::io_context ioc;
    tcp::resolver resolver(ioc);
    beast::tcp_stream stream(ioc);
    stream.expires_after(std::chrono::milliseconds(static_cast<int64_t>(timeout_s * 1000)));
    stream.connect(resolver.resolve(host, std::to_string(port)));
    http::request<http::string_body> request{method == "POST" ? http::verb::post : http::verb::get,
                                             target, 11};
    request.set(http::field::host, host);
    request.set(http::field::user_agent, "guidefleet");
    if (method == "POST") {
      request.set(http::field::content_type, "application/json");
      request.body() = body;
      request.prepare_payload();
    }
    http::write(stream, request);
    beast::flat_buffer buffer;
    http::response<http::string_body> response;
    http::read(stream, buffer, response);
    beast::error_code ignored;
    stream.socket().shutdown(tcp::socket::shutdown_both, ignored);
    return HttpReply{static_cast<int>(response.result_int()), response.body()};
  } catch (const beast::system_error& e) {
    return core::Status::Error("cannot reach the orchestrator's terminal at " + where + ": " +
                               e.code().message());
  }
}

}  // namespace gf::terminal
