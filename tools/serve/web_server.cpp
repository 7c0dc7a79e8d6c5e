#include "tools/serve/web_server.h"

#include <boost/asio/dispatch.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "tools/serve/static_files.h"

namespace hds {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

namespace {

// What goes out to one client, in order. A frame is its stats text, then its image.
struct Outgoing {
  std::string text;
  std::shared_ptr<const std::vector<uint8_t>> image;  // null: a text message only
};

class SocketSession : public std::enable_shared_from_this<SocketSession> {
 public:
  SocketSession(tcp::socket socket, ClientId id, const WebServer::Handlers& handlers,
                std::function<void(ClientId)> forget)
      : ws_(std::move(socket)), id_(id), handlers_(handlers), forget_(std::move(forget)) {}

  void Accept(http::request<http::string_body> request) {
    ws_.read_message_max(kMaxClientMessageBytes);
    // A frame is a small text message then a large binary one: without TCP_NODELAY, Nagle's
    // algorithm holds the second behind the client's delayed ACK of the first (tens of ms).
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().set_option(tcp::no_delay(true), ignored);
    ws_.auto_fragment(false);
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.async_accept(request,
                     beast::bind_front_handler(&SocketSession::OnAccept, shared_from_this()));
  }

  void Queue(Outgoing message) {
    net::post(ws_.get_executor(), [self = shared_from_this(), m = std::move(message)]() mutable {
      if (self->closed_) return;
      // A frame that has not started to go out is replaced by the newer one.
      if (m.image)
        for (size_t i = self->writing_ ? 1 : 0; i < self->queue_.size(); ++i)
          if (self->queue_[i].image) {
            self->queue_[i] = std::move(m);
            return;
          }
      self->queue_.push_back(std::move(m));
      if (!self->writing_) self->WriteNext();
    });
  }

 private:
  void OnAccept(beast::error_code ec) {
    if (ec) return Close();
    if (handlers_.onOpen) handlers_.onOpen(id_);
    Read();
  }

  void Read() {
    ws_.async_read(buffer_, beast::bind_front_handler(&SocketSession::OnRead, shared_from_this()));
  }

  void OnRead(beast::error_code ec, size_t) {
    // Too large a message (read_message_max) ends the connection, as RFC 6455 asks (1009).
    if (ec) return Close();
    std::string text = beast::buffers_to_string(buffer_.data());
    buffer_.consume(buffer_.size());
    if (!ws_.got_text())
      Queue({R"({"type":"error","message":"binary messages are not understood; send JSON text"})",
             nullptr});
    else if (handlers_.onMessage)
      handlers_.onMessage(id_, std::move(text));
    Read();
  }

  void WriteNext() {
    writing_ = true;
    Outgoing& m = queue_.front();
    ws_.text(true);
    ws_.async_write(net::buffer(m.text),
                    beast::bind_front_handler(&SocketSession::OnText, shared_from_this()));
  }

  void OnText(beast::error_code ec, size_t) {
    if (ec) return Close();
    Outgoing& m = queue_.front();
    if (!m.image) return Done();
    ws_.binary(true);
    ws_.async_write(net::buffer(*m.image),
                    beast::bind_front_handler(&SocketSession::OnImage, shared_from_this()));
  }

  void OnImage(beast::error_code ec, size_t) {
    if (ec) return Close();
    Done();
  }

  void Done() {
    queue_.pop_front();
    writing_ = false;
    if (!queue_.empty()) WriteNext();
  }

  void Close() {
    if (closed_) return;
    closed_ = true;
    queue_.clear();
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().close(ignored);
    if (handlers_.onClose) handlers_.onClose(id_);
    forget_(id_);
  }

  websocket::stream<beast::tcp_stream> ws_;
  ClientId id_;
  const WebServer::Handlers& handlers_;
  std::function<void(ClientId)> forget_;
  beast::flat_buffer buffer_;
  std::deque<Outgoing> queue_;
  bool writing_ = false;
  bool closed_ = false;
};

// One HTTP request: a page file, or the upgrade to the socket.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  using Upgrade = std::function<void(tcp::socket, http::request<http::string_body>)>;
  HttpSession(tcp::socket socket, Upgrade upgrade)
      : stream_(std::move(socket)), upgrade_(std::move(upgrade)) {}

  void Run() {
    parser_.emplace();
    parser_->body_limit(64 << 10);  // the page only GETs
    parser_->header_limit(16 << 10);
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, *parser_,
                     beast::bind_front_handler(&HttpSession::OnRead, shared_from_this()));
  }

 private:
  void OnRead(beast::error_code ec, size_t) {
    if (ec) return;  // a malformed or oversized request: the connection just closes
    http::request<http::string_body> request = parser_->release();
    if (websocket::is_upgrade(request) && request.target() == "/ws") {
      stream_.expires_never();
      return upgrade_(stream_.release_socket(), std::move(request));
    }
    StaticResponse page = request.method() == http::verb::get
                              ? ServeStatic(std::string(request.target()))
                              : StaticResponse{405, "text/plain", "only GET\n"};
    auto response = std::make_shared<http::response<http::string_body>>(http::status(page.status),
                                                                        request.version());
    response->set(http::field::server, "hdstylized serve");
    response->set(http::field::content_type, page.contentType);
    response->set(http::field::cache_control, "no-store");
    response->body() = std::move(page.body);
    response->keep_alive(false);
    response->prepare_payload();
    http::async_write(stream_, *response,
                      [self = shared_from_this(), response](beast::error_code, size_t) {
                        beast::error_code ignored;
                        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
                      });
  }

  beast::tcp_stream stream_;
  Upgrade upgrade_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

}  // namespace

struct WebServer::Impl {
  Handlers handlers;
  net::io_context io{1};
  tcp::acceptor acceptor{io};
  std::thread thread;
  std::mutex mutex;
  std::map<ClientId, std::weak_ptr<SocketSession>> clients;
  ClientId nextId = 1;

  void Accept() {
    acceptor.async_accept(net::make_strand(io), [this](beast::error_code ec, tcp::socket socket) {
      if (ec) {
        if (ec != net::error::operation_aborted) Accept();
        return;
      }
      std::make_shared<HttpSession>(std::move(socket), [this](tcp::socket s, auto request) {
        ClientId id;
        std::shared_ptr<SocketSession> session;
        {
          std::lock_guard<std::mutex> lock(mutex);
          id = nextId++;
          session =
              std::make_shared<SocketSession>(std::move(s), id, handlers, [this](ClientId gone) {
                std::lock_guard<std::mutex> l(mutex);
                clients.erase(gone);
              });
          clients[id] = session;
        }
        session->Accept(std::move(request));
      })->Run();
      Accept();
    });
  }

  std::shared_ptr<SocketSession> Find(ClientId id) {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = clients.find(id);
    return it == clients.end() ? nullptr : it->second.lock();
  }
};

WebServer::WebServer(Handlers handlers) : impl_(std::make_unique<Impl>()) {
  impl_->handlers = std::move(handlers);
}

WebServer::~WebServer() { Stop(); }

bool WebServer::Listen(const std::string& address, int port, std::string* error) {
  beast::error_code ec;
  const net::ip::address ip = net::ip::make_address(address, ec);
  if (ec) {
    *error = "'" + address + "' is not an IP address";
    return false;
  }
  const tcp::endpoint endpoint(ip, static_cast<unsigned short>(port));
  impl_->acceptor.open(endpoint.protocol(), ec);
  if (!ec) impl_->acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) impl_->acceptor.bind(endpoint, ec);
  if (!ec) impl_->acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) {
    *error = "cannot listen on " + address + ":" + std::to_string(port) + ": " + ec.message();
    return false;
  }
  return true;
}

int WebServer::port() const { return impl_->acceptor.local_endpoint().port(); }

void WebServer::Start() {
  impl_->Accept();
  impl_->thread = std::thread([this] { impl_->io.run(); });
}

void WebServer::Stop() {
  if (!impl_->thread.joinable()) return;
  impl_->io.stop();
  impl_->thread.join();
}

void WebServer::SendText(ClientId client, std::string text) {
  if (auto session = impl_->Find(client)) session->Queue({std::move(text), nullptr});
}

void WebServer::SendFrame(ClientId client, std::string text,
                          std::shared_ptr<const std::vector<uint8_t>> image) {
  if (auto session = impl_->Find(client)) session->Queue({std::move(text), std::move(image)});
}

}  // namespace hds
