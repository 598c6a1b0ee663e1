#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <deque>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <type_traits>
#include <utility>  // before Boost.Asio 1.74, whose awaitable.hpp uses std::exchange unincluded

#include <boost/asio.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/beast.hpp>
#include <boost/beast/ssl.hpp>
#include <spdlog/spdlog.h>

#include <core/clock.h>
#include <core/plain_text.h>
#include <core/refusal_counts.h>
#include <terminal/assets.h>
#include <terminal/command_rate.h>
#include <terminal/json_text.h>
#include <terminal/operator_commands.h>
#include <terminal/page_view.h>
#include <terminal/server.h>
#include <terminal/snapshot.h>

namespace gf::terminal {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
namespace ssl = net::ssl;
using tcp = net::ip::tcp;

using PlainStream = beast::tcp_stream;
using TlsStream = beast::ssl_stream<beast::tcp_stream>;
template <typename Stream>
constexpr bool kTls = std::is_same_v<Stream, TlsStream>;

constexpr auto kFleetFrame = std::chrono::milliseconds(100);  // fleet-only changes, at most 10 Hz
constexpr auto kQueueFrame = std::chrono::milliseconds(25);   // queue changes, at most 40 Hz
constexpr double kViewPoll_s = 0.05;  // how soon a page's new view (or a new page) gets its frame
constexpr size_t kHttpHead = 50;      // claimable requests in GET /api/snapshot, unless ?head=
// Requests being answered that a page's frames carry beyond its own operator's: the page lists the
// first three (terminal.js, THEIRS_LISTED) and counts the rest.
constexpr size_t kOthersClaimsShown = 3;
constexpr size_t kMaxHttpHead = 500;
constexpr size_t kMaxIdChars = 256;      // a request id in a query (idl::kMaxIdLength)
constexpr size_t kMaxViewBytes = 1024;   // a view message is never longer
constexpr size_t kMaxQueuedFrames = 32;  // a page that reads slower than this misses frames
constexpr size_t kMaxHeaderBytes = 8 * 1024;

// Seconds as a steady-clock duration (at least a millisecond).
std::chrono::steady_clock::duration Duration(double seconds) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(std::max(0.001, seconds)));
}

double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The value of `key` in the target's query string, percent-decoded, or "". What takes it checks
// it (core::IsPlainName, ...): a value is refused, never altered into another.
std::string QueryValue(std::string_view target, std::string_view key) {
  const size_t q = target.find('?');
  if (q == std::string_view::npos) return "";
  std::string_view query = target.substr(q + 1);
  while (!query.empty()) {
    const size_t amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    const size_t eq = pair.find('=');
    if (eq != std::string_view::npos && pair.substr(0, eq) == key)
      return core::PercentDecoded(pair.substr(eq + 1));
    if (amp == std::string_view::npos) break;
    query = query.substr(amp + 1);
  }
  return "";
}

// The reply to a command over its page's or operator's rate (CommandRate).
nlohmann::json TooManyCommands() {
  return {{"type", "result"},
          {"ok", false},
          {"error", "too many commands: at most " + std::to_string(int(CommandRate::kPerSecond)) +
                        " a second"}};
}

// The target without its token= pair: where a page opened with ?token= is sent on.
std::string WithoutToken(std::string_view target) {
  const size_t q = target.find('?');
  if (q == std::string_view::npos) return std::string(target);
  std::string out(target.substr(0, q));
  std::string_view query = target.substr(q + 1);
  char joint = '?';
  while (!query.empty()) {
    const size_t amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    if (!pair.starts_with("token=") && pair != "token" && !pair.empty()) {
      out += joint;
      out += pair;
      joint = '&';
    }
    if (amp == std::string_view::npos) break;
    query = query.substr(amp + 1);
  }
  return out;
}

RequestKind KindOf(const http::request<http::string_body>& request, const std::string& path) {
  if (websocket::is_upgrade(request)) return RequestKind::kWebSocket;
  if (request.method() == http::verb::post) return RequestKind::kCommand;
  if (path.starts_with("/api/")) return RequestKind::kRead;
  return RequestKind::kPage;
}

class PageSession;

// What one page asked to see and what it holds, shared by its session (the io thread) and the
// broadcaster.
struct PageState {
  std::mutex mutex;
  orchestrator::RobotQuery robots;  // guarded by `mutex`
  PageMemory memory;                // the broadcaster's only
  // A frame did not reach the page (it reads too slowly): send everything in full again.
  std::atomic<bool> resync{false};
  // It connected, or its view changed: it gets a frame at once.
  std::atomic<bool> wants_frame{true};
  std::string operator_id;  // whose page it is: its frames carry every request this one holds
  std::weak_ptr<PageSession> session;
};

// A page the snapshots go to: a WebSocket session over either stream.
class PageSession {
 public:
  virtual ~PageSession() = default;
  virtual void Send(std::shared_ptr<const std::string> frame) = 0;
  const std::shared_ptr<PageState>& state() const { return state_; }

 protected:
  std::shared_ptr<PageState> state_ = std::make_shared<PageState>();
};

class Server;

// One of the server's connection places, held by every session of one connection.
class ConnectionSlot {
 public:
  explicit ConnectionSlot(std::atomic<int>& open) : open_(open) { ++open_; }
  ~ConnectionSlot() { --open_; }
  ConnectionSlot(const ConnectionSlot&) = delete;
  ConnectionSlot& operator=(const ConnectionSlot&) = delete;

 private:
  std::atomic<int>& open_;
};

class Server final : public TerminalServer {
 public:
  Server(orchestrator::OperatorClient& client, orchestrator::FleetView& view)
      : client_(client), view_(view), acceptor_(ioc_), retry_(ioc_) {}
  ~Server() override;

  core::Status Listen(const TerminalOptions& options);
  uint16_t port() const override { return port_; }
  std::string url() const override {
    const bool v6 = bind_.find(':') != std::string::npos;
    return std::string(tls_ ? "https://" : "http://") + (v6 ? "[" + bind_ + "]" : bind_) + ":" +
           std::to_string(port_) + "/";
  }
  std::map<std::string, uint64_t> refusals() const override { return refusals_.counts(); }

  const AccessRules& rules() const { return rules_; }
  orchestrator::OperatorClient& client() { return client_; }
  // The snapshot for GET /api/snapshot: everything in full; `target`'s query may ask for more of
  // the queue (head=N, request=ID) and a part of the fleet (show, robot, first, count). Or why
  // the query is refused (400).
  core::Result<std::string> HttpSnapshot(std::string_view target);
  // GET /api/health: the terminal's own figures, with the fleet's (TerminalOptions::health).
  std::string Health();
  http::response<http::string_body> Handle(const http::request<http::string_body>& request,
                                           const Grant& grant);
  // Counts a refusal of `kind` and logs it (the first 20 of a kind, then every 100th).
  void Refused(const std::string& kind, const std::string& detail);
  // TerminalOptions::request_timeout_s and page_idle_timeout_s.
  std::chrono::steady_clock::duration request_time() const { return request_time_; }
  std::chrono::steady_clock::duration page_idle_time() const { return page_idle_time_; }

  // Whether `operator_id` may send one more command over HTTP now. On the io thread only.
  bool AllowHttpCommand(const std::string& operator_id) {
    return http_rates_[operator_id].Allow(SteadySeconds());
  }

  // Requests that take long (the reports) and run on their own thread.
  static bool IsSlow(const http::request<http::string_body>& request) {
    return request.target().starts_with("/reports");
  }
  template <typename Work>
  void RunSlow(Work work) {
    net::post(slow_, std::move(work));
  }

  // On the io thread only.
  void Register(const std::shared_ptr<PageSession>& s) {
    sessions_.insert(s);
    s->state()->session = s;
    std::lock_guard<std::mutex> lock(pages_mutex_);
    pages_.push_back(s->state());
  }
  void Unregister(const std::shared_ptr<PageSession>& s) {
    sessions_.erase(s);
    std::lock_guard<std::mutex> lock(pages_mutex_);
    std::erase(pages_, s->state());
  }
  // A frame to a page that had no room for it (PageSession::Send).
  void Dropped() { ++frames_dropped_; }

 private:
  void Accept();
  void Serve(tcp::socket socket);
  void RefuseConnection(tcp::socket socket);
  // Runs the io context until the server stops; a handler that throws is logged and the
  // terminal goes on.
  void RunIo();
  // Pushes a snapshot to every page whenever the fleet's version moves past `sent`, the version
  // read before any page could connect (so no change a page has not seen can be mistaken for one
  // it has): a queue change within kQueueFrame, a fleet change within kFleetFrame, a page's new
  // view within kViewPoll_s. Each page gets its own frame (its robots, what it holds). The robots
  // go at most every kFleetFrame: a frame between leaves them out (the page keeps its tiles), so
  // the queue's frames stay small and the tiles are not redrawn at the queue's rate.
  void BroadcastLoop(orchestrator::FleetVersion sent);
  // Makes one frame of `queue` for `page`, with its robots if `with_robots` (or the page must be
  // sent everything again), and sends it (nothing reaches a page that is gone).
  void SendFrame(PageState& page, const operator_queue::QueueView& queue, const std::string& policy,
                 bool with_robots);

  orchestrator::OperatorClient& client_;
  orchestrator::FleetView& view_;
  net::io_context ioc_;
  tcp::acceptor acceptor_;
  net::steady_timer retry_;  // the next accept after one failed (no spinning on EMFILE)
  std::optional<ssl::context> tls_;
  AccessRules rules_;
  std::string bind_;
  uint16_t port_ = 0;
  int max_connections_ = 64;
  std::chrono::steady_clock::duration request_time_ = std::chrono::seconds(15);
  std::chrono::steady_clock::duration page_idle_time_ = std::chrono::seconds(300);
  std::atomic<int> connections_{0};
  std::function<core::Result<std::string>(const std::string&)> reports_;
  std::function<nlohmann::json()> health_;
  const core::Clock* clock_ = &core::SystemClock();  // the fleet's (TerminalOptions::clock)
  std::set<std::shared_ptr<PageSession>> sessions_;
  std::mutex pages_mutex_;
  std::vector<std::shared_ptr<PageState>> pages_;  // guarded by pages_mutex_
  std::atomic<uint64_t> frames_sent_{0}, frames_dropped_{0}, frame_bytes_max_{0};
  std::map<std::string, CommandRate> http_rates_;
  core::RefusalCounts refusals_;
  std::atomic<bool> stop_{false};
  std::thread io_thread_;
  std::thread broadcaster_;
  net::thread_pool slow_{1};
};

template <typename Stream>
class WsSession : public PageSession, public std::enable_shared_from_this<WsSession<Stream>> {
 public:
  WsSession(Stream stream, Server& server, std::shared_ptr<ConnectionSlot> slot,
            std::string operator_id, bool watch)
      : ws_(std::move(stream)),
        server_(server),
        slot_(std::move(slot)),
        operator_id_(std::move(operator_id)),
        watch_(watch) {
    state_->operator_id = operator_id_;
  }
  void Run(http::request<http::string_body> request);
  void Send(std::shared_ptr<const std::string> frame) override;

 private:
  void DoRead();
  void DoWrite();

  websocket::stream<Stream> ws_;
  Server& server_;
  std::shared_ptr<ConnectionSlot> slot_;
  std::string operator_id_;
  bool watch_;
  CommandRate rate_;
  CommandRate view_rate_;
  beast::flat_buffer buffer_;
  std::deque<std::shared_ptr<const std::string>> out_;
};

template <typename Stream>
class HttpSession : public std::enable_shared_from_this<HttpSession<Stream>> {
 public:
  HttpSession(Stream stream, Server& server, std::shared_ptr<ConnectionSlot> slot)
      : stream_(std::move(stream)), server_(server), slot_(std::move(slot)) {}

  void Run() {
    if constexpr (kTls<Stream>) {
      beast::get_lowest_layer(stream_).expires_after(server_.request_time());
      stream_.async_handshake(ssl::stream_base::server,
                              [self = this->shared_from_this()](beast::error_code ec) {
                                if (ec) {
                                  self->server_.Refused("tls", "TLS handshake: " + ec.message());
                                  return;
                                }
                                self->DoRead();
                              });
    } else {
      DoRead();
    }
  }

 private:
  void DoRead() {
    parser_.emplace();
    parser_->header_limit(kMaxHeaderBytes);
    parser_->body_limit(kMaxCommandBytes);
    beast::get_lowest_layer(stream_).expires_after(server_.request_time());
    http::async_read(stream_, buffer_, *parser_,
                     beast::bind_front_handler(&HttpSession::OnRead, this->shared_from_this()));
  }

  void OnRead(beast::error_code ec, size_t) {
    if (ec == http::error::body_limit || ec == http::error::header_limit) {
      server_.Refused("too_large", "a request over the limit");
      return Respond(http::status::payload_too_large, "text/plain",
                     "a request is at most " + std::to_string(kMaxCommandBytes) +
                         " bytes of body and " + std::to_string(kMaxHeaderBytes) + " of head\n",
                     /*close=*/true);
    }
    if (ec == beast::error::timeout && parser_->got_some()) {
      server_.Refused("idle", "a request not sent in full within the request time");
      return Close();
    }
    if (ec == http::error::end_of_stream || ec == beast::error::timeout) return Close();
    if (ec) {
      server_.Refused("malformed", "an unreadable request: " + ec.message());
      return Close();
    }
    request_ = parser_->release();
    const std::string target(request_.target());
    const std::string path = target.substr(0, target.find('?'));
    const RequestKind kind = KindOf(request_, path);
    const std::string token = QueryValue(target, "token");
    auto header = [this](http::field f) {
      const beast::string_view v = request_[f];
      return std::string_view(v.data(), v.size());
    };
    const RequestFacts facts{kind,
                             header(http::field::host),
                             header(http::field::origin),
                             header(http::field::cookie),
                             header(http::field::authorization),
                             header(http::field::content_type),
                             token};
    const Verdict verdict = Admit(server_.rules(), facts);
    if (verdict.status != 200) {
      server_.Refused(verdict.kind, verdict.reason);
      if (kind == RequestKind::kCommand) {
        const nlohmann::json reply = {{"type", "result"}, {"ok", false}, {"error", verdict.reason}};
        return Respond(static_cast<http::status>(verdict.status), "application/json",
                       JsonText(reply), kind == RequestKind::kWebSocket);
      }
      return Respond(static_cast<http::status>(verdict.status), "text/plain", verdict.reason + "\n",
                     kind == RequestKind::kWebSocket);
    }
    if (verdict.token_in_address) {
      // The cookie keeps the token; the address loses it.
      auto r = std::make_shared<http::response<http::string_body>>(http::status::see_other,
                                                                   request_.version());
      r->set(http::field::server, "guidefleet");
      r->set(http::field::location, WithoutToken(target));
      r->set(http::field::set_cookie, TokenCookie(server_.rules(), verdict.token));
      r->set(http::field::cache_control, "no-store");
      r->set("Referrer-Policy", "no-referrer");
      r->keep_alive(request_.keep_alive());
      r->prepare_payload();
      return Write(r);
    }
    const Grant grant = *verdict.grant;
    if (kind == RequestKind::kWebSocket) {
      if (path != "/ws") {
        return Respond(http::status::not_found, "text/plain", "no WebSocket at " + path + "\n",
                       true);
      }
      const bool watch = !grant.answers || QueryValue(target, "watch") == "1";
      beast::get_lowest_layer(stream_).expires_never();
      std::make_shared<WsSession<Stream>>(std::move(stream_), server_, slot_, grant.operator_id,
                                          watch)
          ->Run(std::move(request_));
      return;
    }
    if (kind == RequestKind::kCommand && !server_.AllowHttpCommand(grant.operator_id)) {
      server_.Refused("rate", "operator " + grant.operator_id + " over its command rate");
      return Respond(http::status::too_many_requests, "application/json",
                     JsonText(TooManyCommands()), false);
    }
    if (Server::IsSlow(request_)) {
      // Reports read the database: off the io thread, so pages keep getting their snapshots.
      server_.RunSlow([self = this->shared_from_this(), grant] {
        auto response = std::make_shared<http::response<http::string_body>>(
            self->server_.Handle(self->request_, grant));
        net::post(self->stream_.get_executor(), [self, response] { self->Write(response); });
      });
      return;
    }
    Write(std::make_shared<http::response<http::string_body>>(server_.Handle(request_, grant)));
  }

  void Respond(http::status status, std::string_view type, std::string body, bool close) {
    auto r = std::make_shared<http::response<http::string_body>>(status, request_.version());
    r->set(http::field::server, "guidefleet");
    r->set(http::field::content_type, std::string(type));
    r->set(http::field::cache_control, "no-store");
    r->keep_alive(!close && request_.keep_alive());
    r->body() = std::move(body);
    r->prepare_payload();
    Write(r);
  }

  void Write(std::shared_ptr<http::response<http::string_body>> response) {
    beast::get_lowest_layer(stream_).expires_after(server_.request_time());
    http::async_write(stream_, *response,
                      [self = this->shared_from_this(), response](beast::error_code e, size_t) {
                        if (e) return;
                        if (response->need_eof()) {
                          self->Close();
                        } else {
                          self->DoRead();
                        }
                      });
  }

  void Close() {
    beast::error_code ec;
    if constexpr (kTls<Stream>) {
      beast::get_lowest_layer(stream_).expires_after(std::chrono::seconds(2));
      stream_.async_shutdown([self = this->shared_from_this()](beast::error_code) {});
    } else {
      stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    }
  }

  Stream stream_;
  Server& server_;
  std::shared_ptr<ConnectionSlot> slot_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  http::request<http::string_body> request_;
};

template <typename Stream>
void WsSession<Stream>::Run(http::request<http::string_body> request) {
  websocket::stream_base::timeout timeouts =
      websocket::stream_base::timeout::suggested(beast::role_type::server);
  timeouts.idle_timeout = server_.page_idle_time();
  ws_.set_option(timeouts);
  ws_.read_message_max(kMaxCommandBytes);  // a longer message closes the page's connection
  ws_.async_accept(request, [self = this->shared_from_this()](beast::error_code ec) {
    if (ec) return;
    self->server_.Register(self);
    spdlog::info("terminal: operator {} connected{}", self->operator_id_,
                 self->watch_ ? " (watching)" : "");
    nlohmann::json hello = {
        {"type", "hello"}, {"operator", self->operator_id_}, {"watch", self->watch_}};
    self->Send(std::make_shared<const std::string>(JsonText(hello)));
    self->DoRead();  // its first snapshot comes from the broadcaster (PageState::wants_frame)
  });
}

template <typename Stream>
void WsSession<Stream>::DoRead() {
  ws_.async_read(buffer_, [self = this->shared_from_this()](beast::error_code ec, size_t) {
    if (ec) {
      if (ec == websocket::error::message_too_big) {
        self->server_.Refused(
            "too_large", "a WebSocket message over the limit from operator " + self->operator_id_);
      }
      self->server_.Unregister(self);
      return;
    }
    const std::string text = beast::buffers_to_string(self->buffer_.data());
    self->buffer_.consume(self->buffer_.size());
    nlohmann::json reply;
    // A view message is small and acts on nothing but this page: it has a rate of its own, so
    // that scrolling never uses up the operator's commands.
    const nlohmann::json message = text.size() <= kMaxViewBytes
                                       ? nlohmann::json::parse(text, nullptr, false)
                                       : nlohmann::json();
    const bool view = IsViewMessage(message);
    if (!(view ? self->view_rate_ : self->rate_).Allow(SteadySeconds())) {
      self->server_.Refused("rate",
                            "a page of operator " + self->operator_id_ + " over its command rate");
      reply = TooManyCommands();
    } else if (view) {
      auto query = ParseRobotQuery(message);
      if (query.ok()) {
        {
          std::lock_guard<std::mutex> lock(self->state_->mutex);
          self->state_->robots = *query;
        }
        self->state_->wants_frame = true;
        reply = {{"type", "result"}, {"op", "view"}, {"ok", true}};
      } else {
        reply = {{"type", "result"}, {"op", "view"}, {"ok", false}, {"error", query.message()}};
      }
    } else {
      reply = RunCommand(self->server_.client(), self->operator_id_, text, self->watch_);
    }
    const std::string op = reply.value("op", "");
    if ((op != "drawn" && op != "view") || !reply.value("ok", false))
      self->Send(std::make_shared<const std::string>(JsonText(reply)));
    self->DoRead();
  });
}

template <typename Stream>
void WsSession<Stream>::Send(std::shared_ptr<const std::string> frame) {
  if (out_.size() >= kMaxQueuedFrames) {
    state_->resync = true;  // what this frame carried once must come again
    server_.Dropped();
    return;
  }
  out_.push_back(std::move(frame));
  if (out_.size() == 1) DoWrite();
}

template <typename Stream>
void WsSession<Stream>::DoWrite() {
  ws_.text(true);
  ws_.async_write(net::buffer(*out_.front()),
                  [self = this->shared_from_this()](beast::error_code ec, size_t) {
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
  if (options.tokens.empty()) {
    return core::Status::Error("terminal: no access token (nobody could come in)");
  }
  beast::error_code ec;
  const auto address = net::ip::make_address(options.bind, ec);
  if (ec) return core::Status::Error("terminal: '" + options.bind + "' is not an IP address");
  if (options.tls_cert_file.empty() != options.tls_key_file.empty()) {
    return core::Status::Error("terminal: TLS needs both a certificate and its key");
  }
  if (!address.is_loopback() && options.tls_cert_file.empty()) {
    return core::Status::Error(
        "terminal: listening on " + options.bind +
        " (beyond loopback) needs TLS: give --tls-cert and --tls-key (`guidefleet security tls "
        "DIR` makes a self-signed pair for a lab)");
  }
  if (!options.tls_cert_file.empty()) {
    tls_.emplace(ssl::context::tls_server);
    tls_->set_options(ssl::context::default_workarounds | ssl::context::no_sslv2 |
                      ssl::context::no_sslv3 | ssl::context::no_tlsv1 | ssl::context::no_tlsv1_1 |
                      ssl::context::single_dh_use);
    tls_->use_certificate_chain_file(options.tls_cert_file, ec);
    if (ec) {
      return core::Status::Error("terminal: cannot use the certificate " + options.tls_cert_file +
                                 ": " + ec.message());
    }
    tls_->use_private_key_file(options.tls_key_file, ssl::context::pem, ec);
    if (ec) {
      return core::Status::Error("terminal: cannot use the key " + options.tls_key_file + ": " +
                                 ec.message());
    }
  }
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
  max_connections_ = options.max_connections;
  request_time_ = Duration(options.request_timeout_s);
  page_idle_time_ = Duration(options.page_idle_timeout_s);
  reports_ = options.reports;
  health_ = options.health;
  if (options.clock != nullptr) clock_ = options.clock;
  rules_.tokens = options.tokens;
  rules_.port = port_;
  rules_.tls = tls_.has_value();
  rules_.bind = options.bind;
  rules_.hosts = options.allow_hosts;
  rules_.origins = options.allow_origins;
  // Read before the first page can connect: every change after it reaches every page.
  const orchestrator::FleetVersion start = view_.WaitForChange({}, 0.0);
  Accept();
  io_thread_ = std::thread([this] { RunIo(); });
  broadcaster_ = std::thread([this, start] { BroadcastLoop(start); });
  return core::Status::Ok();
}

void Server::RunIo() {
  while (!stop_) {
    try {
      ioc_.run();
      return;
    } catch (const std::exception& e) {
      spdlog::error("terminal: a connection's handler failed, the terminal goes on: {}", e.what());
    } catch (...) {
      spdlog::error("terminal: a connection's handler failed, the terminal goes on");
    }
  }
}

void Server::Accept() {
  acceptor_.async_accept(net::make_strand(ioc_), [this](beast::error_code ec, tcp::socket socket) {
    if (stop_) return;
    if (ec) {
      // Out of descriptors (EMFILE) and the like: try again a little later, not at once.
      spdlog::warn("terminal: cannot accept a connection: {}", ec.message());
      retry_.expires_after(std::chrono::milliseconds(250));
      retry_.async_wait([this](beast::error_code) {
        if (!stop_) Accept();
      });
      return;
    }
    if (connections_.load() >= max_connections_) {
      Refused("connections",
              "at the limit of " + std::to_string(max_connections_) + " open connections");
      RefuseConnection(std::move(socket));
    } else {
      Serve(std::move(socket));
    }
    Accept();
  });
}

void Server::Serve(tcp::socket socket) {
  auto slot = std::make_shared<ConnectionSlot>(connections_);
  // A snapshot is written the moment it is made: with Nagle's algorithm a frame waited for the
  // page's acknowledgement of the one before, which a browser delays by up to 40 ms.
  beast::error_code ignored;
  socket.set_option(tcp::no_delay(true), ignored);
  if (tls_) {
    std::make_shared<HttpSession<TlsStream>>(TlsStream(std::move(socket), *tls_), *this,
                                             std::move(slot))
        ->Run();
  } else {
    std::make_shared<HttpSession<PlainStream>>(PlainStream(std::move(socket)), *this,
                                               std::move(slot))
        ->Run();
  }
}

void Server::RefuseConnection(tcp::socket socket) {
  static const std::string kBusy =
      "HTTP/1.1 503 Service Unavailable\r\nContent-Type: text/plain\r\nConnection: close\r\n"
      "Content-Length: 44\r\n\r\ntoo many connections to this terminal now.\r\n";
  auto held = std::make_shared<tcp::socket>(std::move(socket));
  if (tls_) {  // a TLS client would not read plain text: just close
    beast::error_code ignored;
    held->close(ignored);
    return;
  }
  net::async_write(*held, net::buffer(kBusy), [held](beast::error_code, size_t) {
    beast::error_code ignored;
    held->shutdown(tcp::socket::shutdown_both, ignored);
    held->close(ignored);
  });
}

void Server::Refused(const std::string& kind, const std::string& detail) {
  const uint64_t n = refusals_.Count(kind);
  if (core::RefusalCounts::WorthLogging(n))
    spdlog::warn("terminal: refused ({}, {}): {}", kind, n, detail);
}

void Server::SendFrame(PageState& page, const operator_queue::QueueView& queue,
                       const std::string& policy, bool with_robots) {
  orchestrator::RobotQuery query;
  {
    std::lock_guard<std::mutex> lock(page.mutex);
    query = page.robots;
  }
  if (page.resync.exchange(false)) {
    page.memory.Forget();
    with_robots = true;
  }
  std::optional<orchestrator::RobotPage> robots;
  if (with_robots) robots = view_.Page(query);
  auto frame = std::make_shared<const std::string>(JsonText(Snapshot(
      {queue, robots ? &*robots : nullptr, query, policy, clock_->NowNs()}, &page.memory)));
  ++frames_sent_;
  for (uint64_t seen = frame_bytes_max_.load();
       frame->size() > seen && !frame_bytes_max_.compare_exchange_weak(seen, frame->size());) {
  }
  net::post(ioc_, [session = page.session, frame] {
    if (auto s = session.lock()) s->Send(frame);
  });
}

void Server::BroadcastLoop(orchestrator::FleetVersion sent) {
  using Clock = std::chrono::steady_clock;
  Clock::time_point last_frame = Clock::now(), last_robots = last_frame;
  orchestrator::FleetVersion seen = sent;  // the latest version looked at
  std::optional<uint64_t> arrivals;  // the queue's arrivals when the previous frames were made
  while (!stop_) {
    std::vector<std::shared_ptr<PageState>> pages;
    {
      std::lock_guard<std::mutex> lock(pages_mutex_);
      pages = pages_;
    }
    const bool asked = std::any_of(pages.begin(), pages.end(),
                                   [](const auto& p) { return p->wants_frame.load(); });
    // When the next frame is due: a queue change kQueueFrame after the previous frame, a fleet
    // change kFleetFrame after the robots last went (and never sooner than a queue change); a
    // page that asked, at once.
    const Clock::time_point now = Clock::now();
    std::optional<Clock::time_point> due;
    if (seen.queue != sent.queue) due = last_frame + kQueueFrame;
    if (seen.fleet != sent.fleet) {
      const Clock::time_point fleet_due =
          std::max(last_frame + kQueueFrame, last_robots + kFleetFrame);
      due = due ? std::min(*due, fleet_due) : fleet_due;
    }
    if (!asked && (!due || now < *due)) {
      const double wait_s =
          due ? std::min(kViewPoll_s, std::chrono::duration<double>(*due - now).count())
              : kViewPoll_s;
      seen = view_.WaitForChange(seen, wait_s);
      continue;
    }
    const bool robots_due = seen.fleet != sent.fleet && now >= last_robots + kFleetFrame;
    sent.queue = seen.queue;
    if (robots_due) {
      sent.fleet = seen.fleet;
      last_robots = now;
    }
    last_frame = now;
    // The thread's top level: a frame that cannot be made is logged and skipped; the pages get
    // the next one.
    try {
      // One view of the queue for every page: its head, the first few being answered, and all
      // that these pages' operators hold.
      operator_queue::QueueQuery query;
      query.arrived_since = arrivals;
      query.claimed = kOthersClaimsShown;
      for (const auto& page : pages) query.claimed_by.insert(page->operator_id);
      const operator_queue::QueueView queue = client_.Queue(query);
      arrivals = queue.arrivals;
      const std::string policy = client_.policy();
      for (const auto& page : pages) {
        const bool asked_for_it = page->wants_frame.exchange(false);
        SendFrame(*page, queue, policy, asked_for_it || robots_due);
      }
    } catch (const std::exception& e) {
      spdlog::error("terminal: a snapshot for the pages failed: {}", e.what());
    } catch (...) {
      spdlog::error("terminal: a snapshot for the pages failed");
    }
  }
}

core::Result<std::string> Server::HttpSnapshot(std::string_view target) {
  // A count in the query: digits only, at most 9 of them.
  auto count = [&](const char* field) -> core::Result<std::optional<int64_t>> {
    const std::string v = QueryValue(target, field);
    if (v.empty()) return std::optional<int64_t>();
    if (v.size() > 9 ||
        !std::all_of(v.begin(), v.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return core::Status::Error(std::string(field) + " must be a whole number");
    return std::optional<int64_t>(std::stoll(v));
  };
  operator_queue::QueueQuery query;
  query.head = kHttpHead;
  auto head = count("head");
  if (!head.ok()) return head.status();
  if (*head) query.head = std::min(kMaxHttpHead, static_cast<size_t>(**head));
  // A request id is looked up, never parsed: any id the wire allows (idl/message_checks.h), so at
  // most kMaxIdChars bytes and no control characters.
  query.include = QueryValue(target, "request");
  if (query.include.size() > kMaxIdChars || core::HasControlCharacter(query.include))
    return core::Status::Error("request must be a request id");
  nlohmann::json view = {{"op", "view"}};
  if (const std::string show = QueryValue(target, "show"); !show.empty()) view["show"] = show;
  if (const std::string robot = QueryValue(target, "robot"); !robot.empty()) view["robot"] = robot;
  for (const char* field : {"first", "count"}) {
    auto v = count(field);
    if (!v.ok()) return v.status();
    if (*v) view[field] = **v;
  }
  auto robots = ParseRobotQuery(view);
  if (!robots.ok()) return robots.status();
  const orchestrator::RobotQuery robot_query = *robots;
  const operator_queue::QueueView queue = client_.Queue(query);
  const orchestrator::RobotPage page = view_.Page(robot_query);
  return JsonText(
      Snapshot({queue, &page, robot_query, client_.policy(), clock_->NowNs()}, nullptr));
}

std::string Server::Health() {
  size_t pages = 0;
  {
    std::lock_guard<std::mutex> lock(pages_mutex_);
    pages = pages_.size();
  }
  nlohmann::json out = health_ ? health_() : nlohmann::json::object();
  out["terminal"] = {{"pages", pages},
                     {"connections", connections_.load()},
                     {"frames_sent", frames_sent_.load()},
                     {"frames_dropped", frames_dropped_.load()},
                     {"frame_bytes_max", frame_bytes_max_.load()},
                     {"refused", refusals_.counts()}};
  return JsonText(out);
}

http::response<http::string_body> Server::Handle(const http::request<http::string_body>& request,
                                                 const Grant& grant) {
  auto respond = [&](http::status status, std::string_view type, std::string body) {
    http::response<http::string_body> r{status, request.version()};
    r.set(http::field::server, "guidefleet");
    r.set(http::field::content_type, std::string(type));
    r.set(http::field::cache_control, "no-store");
    r.set(http::field::x_frame_options, "DENY");  // no other page frames the terminal
    r.set("X-Content-Type-Options", "nosniff");
    r.keep_alive(request.keep_alive());
    r.body() = std::move(body);
    r.prepare_payload();
    return r;
  };
  std::string target(request.target());
  const std::string path = target.substr(0, target.find('?'));
  // The handler's top level: what throws (a snapshot that cannot be written, a report that
  // fails) is this request's error, never the terminal's end.
  try {
    if (request.method() == http::verb::get) {
      if (const Asset* asset = FindAsset(path == "/" ? "/index.html" : path)) {
        return respond(http::status::ok, asset->content_type, std::string(asset->text));
      }
      if (path == "/api/snapshot") {
        const core::Result<std::string> snapshot = HttpSnapshot(target);
        if (!snapshot.ok())
          return respond(http::status::bad_request, "text/plain", snapshot.message() + "\n");
        return respond(http::status::ok, "application/json", *snapshot);
      }
      if (path == "/api/health") return respond(http::status::ok, "application/json", Health());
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
      const nlohmann::json reply =
          RunCommand(client_, grant.operator_id, request.body(), !grant.answers);
      return respond(reply.value("ok", false) ? http::status::ok : http::status::conflict,
                     "application/json", JsonText(reply));
    }
  } catch (const std::exception& e) {
    spdlog::error("terminal: {} {} failed: {}", std::string(request.method_string()), path,
                  e.what());
    return respond(http::status::internal_server_error, "text/plain",
                   "this request failed; the terminal goes on\n");
  }
  return respond(http::status::not_found, "text/plain", "no such page: " + path + "\n");
}

}  // namespace

std::string AccessUrl(const TerminalServer& server, const std::string& token) {
  return server.url() + "?token=" + token;
}

core::Result<std::unique_ptr<TerminalServer>> TerminalServer::Start(
    const TerminalOptions& options, orchestrator::OperatorClient& client,
    orchestrator::FleetView& view) {
  auto server = std::make_unique<Server>(client, view);
  if (core::Status s = server->Listen(options); !s.ok()) return s;
  spdlog::info("terminal: serving {}", server->url());
  return std::unique_ptr<TerminalServer>(std::move(server));
}

}  // namespace gf::terminal
