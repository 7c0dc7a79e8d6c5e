#pragma once
// The HTTP + WebSocket server of `hdstylized serve` (Boost.Beast on Boost.Asio, one network
// thread): GET serves the page's embedded files (static_files.h), /ws upgrades to the socket
// the page talks to the lookdev session over. Messages from a client arrive through
// `onMessage` on the network thread; the session answers from its own thread with Send*,
// which queue the message for that client (frames replace a frame still waiting, so a slow
// client never makes the queue grow).

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hds {

using ClientId = uint64_t;

// The largest text message a client may send (a brush stroke of a few thousand points).
constexpr size_t kMaxClientMessageBytes = size_t(256) << 10;

class WebServer {
 public:
  struct Handlers {
    std::function<void(ClientId)> onOpen;
    std::function<void(ClientId, std::string)> onMessage;
    std::function<void(ClientId)> onClose;
  };

  explicit WebServer(Handlers handlers);
  ~WebServer();  // stops the network thread and closes every connection

  // Binds and listens on `address`:`port` (0 picks a free port, see port()). False with
  // `error` when the address is not valid or the port is taken.
  bool Listen(const std::string& address, int port, std::string* error);
  int port() const;
  // Starts the network thread.
  void Start();
  void Stop();

  void SendText(ClientId client, std::string text);
  // A frame: replaces one of this client's frames that has not started to go out.
  void SendFrame(ClientId client, std::string text,
                 std::shared_ptr<const std::vector<uint8_t>> image);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hds
