#include <atomic>
#include <cctype>
#include <chrono>
#include <deque>
#include <set>
#include <thread>
#include <utility>  // before Boost.Asio 1.74, whose awaitable.hpp uses std::exchange unincluded

#include <boost/asio.hpp>
#include <boost/beast.hpp>
#include <spdlog/spdlog.h>

#include <core/clock.h>
#include <terminal/assets.h>
#include <terminal/json_text.h>
#include <terminal/operator_commands.h>
#include <terminal/server.h>
#include <terminal/snapshot.h>

namespace gf::terminal {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

constexpr auto kFleetFrame = std::chrono::milliseconds(100);  // fleet-only changes, at most 10 Hz
constexpr size_t kMaxQueuedFrames = 32;  // a page that reads slower than this misses frames

// The value of `key` in the target's query string, or "".
std::string QueryValue(std::string_view target, std::string_view key) {
  const size_t q = target.find('?');
  if (q == std::string_view::npos) return "";
  std::string_view query = target.substr(q + 1);
  while (!query.empty()) {
    const size_t amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    const size_t eq = pair.find('=');
    if (eq != std::string_view::npos && pair.substr(0, eq) == key) {
      std::string value(pair.substr(eq + 1));
      // Operator names are plain: keep letters, digits and -_. only.
      std::erase_if(value, [](char c) {
        return !(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.');
      });
      return value.substr(0, 40);
    }
    if (amp == std::string_view::npos) break;
    query = query.substr(amp + 1);
  }
  return "";
}

class Server;

class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket socket, Server& server, std::string operator_id, bool watch)
      : ws_(std::move(socket)),
        server_(server),
        operator_id_(std::move(operator_id)),
        watch_(watch) {}
  void Run(http::request<http::string_body> request);
  void Send(std::shared_ptr<const std::string> frame);

 private:
  void DoRead();
  void DoWrite();

  websocket::stream<beast::tcp_stream> ws_;
  Server& server_;
  std::string operator_id_;
  bool watch_;
  beast::flat_buffer buffer_;
  std::deque<std::shared_ptr<const std::string>> out_;
};

class Server final : public TerminalServer {
 public:
  Server(orchestrator::OperatorClient& client, orchestrator::FleetView& view)
      : client_(client), view_(view), acceptor_(ioc_) {}
  ~Server() override;

  core::Status Listen(const TerminalOptions& options);
  bool pages_watch() const { return pages_watch_; }
  uint16_t port() const override { return port_; }
  std::string url() const override { return "http://" + bind_ + ":" + std::to_string(port_) + "/"; }

  orchestrator::OperatorClient& client() { return client_; }
  std::string NextOperatorName() { return "web-" + std::to_string(++pages_); }
  std::shared_ptr<const std::string> CurrentSnapshot();
  http::response<http::string_body> Handle(const http::request<http::string_body>& request);

  // Requests that take long (the reports) and run on their own thread.
  static bool IsSlow(const http::request<http::string_body>& request) {
    return request.target().starts_with("/reports");
  }
  template <typename Work>
  void RunSlow(Work work) {
    net::post(slow_, std::move(work));
  }

  // On the io thread only.
  void Register(const std::shared_ptr<WsSession>& s) { sessions_.insert(s); }
  void Unregister(const std::shared_ptr<WsSession>& s) { sessions_.erase(s); }

 private:
  void Accept();
  // Pushes a snapshot whenever the fleet's version moves past `sent`, the version read before any
  // page could connect (so no change a page has not seen can be mistaken for one it has).
  void BroadcastLoop(orchestrator::FleetVersion sent);

  orchestrator::OperatorClient& client_;
  orchestrator::FleetView& view_;
  net::io_context ioc_;
  tcp::acceptor acceptor_;
  std::string bind_;
  uint16_t port_ = 0;
  bool pages_watch_ = false;
  std::function<core::Result<std::string>(const std::string&)> reports_;
  std::atomic<int> pages_{0};
  std::set<std::shared_ptr<WsSession>> sessions_;
  std::atomic<bool> stop_{false};
  std::thread io_thread_;
  std::thread broadcaster_;
  net::thread_pool slow_{1};
};

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, Server& server) : stream_(std::move(socket)), server_(server) {}
  void Run() { DoRead(); }

 private:
  void DoRead() {
    request_ = {};
    stream_.expires_after(std::chrono::seconds(60));
    http::async_read(stream_, buffer_, request_,
                     beast::bind_front_handler(&HttpSession::OnRead, shared_from_this()));
  }

  void OnRead(beast::error_code ec, size_t) {
    if (ec) {
      stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
      return;
    }
    if (websocket::is_upgrade(request_)) {
      const std::string target(request_.target());
      std::string name = QueryValue(target, "operator");
      // A name the page made up itself (auto=1) does not make it an operator of a synthetic run.
      const bool unnamed = name.empty() || QueryValue(target, "auto") == "1";
      const bool watch = QueryValue(target, "watch") == "1" || (unnamed && server_.pages_watch());
      if (name.empty()) name = server_.NextOperatorName();
      std::make_shared<WsSession>(stream_.release_socket(), server_, std::move(name), watch)
          ->Run(std::move(request_));
      return;
    }
    if (Server::IsSlow(request_)) {
      // Reports read the database: off the io thread, so pages keep getting their snapshots.
      server_.RunSlow([self = shared_from_this()] {
        auto response = std::make_shared<http::response<http::string_body>>(
            self->server_.Handle(self->request_));
        net::post(self->stream_.get_executor(), [self, response] { self->Write(response); });
      });
      return;
    }
    Write(std::make_shared<http::response<http::string_body>>(server_.Handle(request_)));
  }

  void Write(std::shared_ptr<http::response<http::string_body>> response) {
    http::async_write(stream_, *response,
                      [self = shared_from_this(), response](beast::error_code e, size_t) {
                        if (e) return;
                        if (response->need_eof()) {
                          self->stream_.socket().shutdown(tcp::socket::shutdown_send, e);
                        } else {
                          self->DoRead();
                        }
                      });
  }

  beast::tcp_stream stream_;
  Server& server_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
};

void WsSession::Run(http::request<http::string_body> request) {
  beast::get_lowest_layer(ws_).expires_never();
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.read_message_max(kMaxCommandBytes);  // a longer message closes the page's connection
  ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) {
    if (ec) return;
    self->server_.Register(self);
    spdlog::info("terminal: operator {} connected", self->operator_id_);
    nlohmann::json hello = {
        {"type", "hello"}, {"operator", self->operator_id_}, {"watch", self->watch_}};
    self->Send(std::make_shared<const std::string>(JsonText(hello)));
    self->Send(self->server_.CurrentSnapshot());
    self->DoRead();
  });
}

void WsSession::DoRead() {
  ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, size_t) {
    if (ec) {
      self->server_.Unregister(self);
      return;
    }
    const std::string text = beast::buffers_to_string(self->buffer_.data());
    self->buffer_.consume(self->buffer_.size());
    const nlohmann::json reply =
        RunCommand(self->server_.client(), self->operator_id_, text, self->watch_);
    if (reply.value("op", "") != "drawn" || !reply.value("ok", false))
      self->Send(std::make_shared<const std::string>(JsonText(reply)));
    self->DoRead();
  });
}

void WsSession::Send(std::shared_ptr<const std::string> frame) {
  if (out_.size() >= kMaxQueuedFrames) return;
  out_.push_back(std::move(frame));
  if (out_.size() == 1) DoWrite();
}

void WsSession::DoWrite() {
  ws_.text(true);
  ws_.async_write(net::buffer(*out_.front()),
                  [self = shared_from_this()](beast::error_code ec, size_t) {
                    if (ec) {
                      self->server_.Unregister(self);
                      return;
                    }
                    self->out_.pop_front();
                    if (!self->out_.empty()) self->DoWrite();
                  });
}

Server::~Server() {
  stop_ = true;
  if (broadcaster_.joinable()) broadcaster_.join();
  slow_.join();
  ioc_.stop();
  if (io_thread_.joinable()) io_thread_.join();
}

core::Status Server::Listen(const TerminalOptions& options) {
  beast::error_code ec;
  const auto address = net::ip::make_address(options.bind, ec);
  if (ec) return core::Status::Error("terminal: '" + options.bind + "' is not an IP address");
  const tcp::endpoint endpoint(address, options.port);
  acceptor_.open(endpoint.protocol(), ec);
  if (!ec) acceptor_.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) acceptor_.bind(endpoint, ec);
  if (!ec) acceptor_.listen(net::socket_base::max_listen_connections, ec);
  if (ec) {
    return core::Status::Error("terminal: cannot listen on " + options.bind + ":" +
                               std::to_string(options.port) + ": " + ec.message());
  }
  bind_ = options.bind;
  port_ = acceptor_.local_endpoint().port();
  pages_watch_ = options.pages_watch;
  reports_ = options.reports;
  // Read before the first page can connect: every change after it reaches every page.
  const orchestrator::FleetVersion start = view_.WaitForChange({}, 0.0);
  Accept();
  io_thread_ = std::thread([this] { ioc_.run(); });
  broadcaster_ = std::thread([this, start] { BroadcastLoop(start); });
  return core::Status::Ok();
}

void Server::Accept() {
  acceptor_.async_accept(net::make_strand(ioc_), [this](beast::error_code ec, tcp::socket socket) {
    if (!ec) std::make_shared<HttpSession>(std::move(socket), *this)->Run();
    if (!stop_) Accept();
  });
}

std::shared_ptr<const std::string> Server::CurrentSnapshot() {
  return std::make_shared<const std::string>(
      JsonText(Snapshot(client_.OpenRequests(), client_.RecentlyClosed(), view_.Robots(),
                        client_.policy(), core::UnixTimeNs())));
}

void Server::BroadcastLoop(orchestrator::FleetVersion sent) {
  using Clock = std::chrono::steady_clock;
  Clock::time_point last = Clock::now();
  while (!stop_) {
    orchestrator::FleetVersion now = view_.WaitForChange(sent, 0.2);
    if (now == sent) continue;
    // Fleet-only changes wait for the next frame; a queue change goes at once.
    while (!stop_ && now.queue == sent.queue && Clock::now() - last < kFleetFrame) {
      const double left =
          std::chrono::duration<double>(kFleetFrame - (Clock::now() - last)).count();
      now = view_.WaitForChange(now, left);
    }
    sent = now;
    last = Clock::now();
    // The thread's top level: a snapshot that cannot be made is logged and skipped; the pages
    // get the next one.
    try {
      auto frame = CurrentSnapshot();
      net::post(ioc_, [this, frame] {
        for (const auto& s : sessions_) s->Send(frame);
      });
    } catch (const std::exception& e) {
      spdlog::error("terminal: a snapshot for the pages failed: {}", e.what());
    }
  }
}

http::response<http::string_body> Server::Handle(const http::request<http::string_body>& request) {
  auto respond = [&](http::status status, std::string_view type, std::string body) {
    http::response<http::string_body> r{status, request.version()};
    r.set(http::field::server, "guidefleet");
    r.set(http::field::content_type, std::string(type));
    r.set(http::field::cache_control, "no-store");
    r.keep_alive(request.keep_alive());
    r.body() = std::move(body);
    r.prepare_payload();
    return r;
  };
  std::string target(request.target());
  const std::string path = target.substr(0, target.find('?'));
  if (request.method() == http::verb::get) {
    if (const Asset* asset = FindAsset(path == "/" ? "/index.html" : path)) {
      return respond(http::status::ok, asset->content_type, std::string(asset->text));
    }
    if (path == "/api/snapshot") {
      return respond(http::status::ok, "application/json", *CurrentSnapshot());
    }
    if (path == "/reports" || path == "/reports.json") {
      if (!reports_) return respond(http::status::not_found, "text/plain", "no reports here\n");
      const bool json = path == "/reports.json";
      auto body = reports_(json ? "json" : "html");
      if (!body.ok()) {
        return respond(http::status::service_unavailable, "text/plain", body.message() + "\n");
      }
      return respond(http::status::ok, json ? "application/json" : "text/html; charset=utf-8",
                     std::move(body).value());
    }
  } else if (request.method() == http::verb::post && path == "/api/command") {
    std::string name = QueryValue(target, "operator");
    if (name.empty()) name = "cli";
    const nlohmann::json reply = RunCommand(client_, name, request.body());
    return respond(reply.value("ok", false) ? http::status::ok : http::status::conflict,
                   "application/json", JsonText(reply));
  }
  return respond(http::status::not_found, "text/plain", "no such page: " + path + "\n");
}

}  // namespace

core::Result<std::unique_ptr<TerminalServer>> TerminalServer::Start(
    const TerminalOptions& options, orchestrator::OperatorClient& client,
    orchestrator::FleetView& view) {
  auto server = std::make_unique<Server>(client, view);
  if (core::Status s = server->Listen(options); !s.ok()) return s;
  spdlog::info("terminal: serving {}", server->url());
  return std::unique_ptr<TerminalServer>(std::move(server));
}

}  // namespace gf::terminal
