#pragma once
// A local HTTP server for tests of `--weather live`: one thread on 127.0.0.1 (an ephemeral
// port) that replays a fixed answer, shared by the environment unit tests and the CLI tests.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

namespace polis::test {

// One-thread HTTP/1.0 server: answers every request with `status` and `body`, or with nothing
// when `hang` (the connection stays open until the server stops), or, with `trickle_ms`, one
// byte of the answer every trickle_ms (a server that never finishes in time).
class ReplayServer {
 public:
  ReplayServer(int status, std::string body, bool hang = false, int trickle_ms = 0)
      : status_(status), body_(std::move(body)), hang_(hang), trickle_ms_(trickle_ms) {
    listener_ = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = 0;  // ephemeral
    if (bind(listener_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
        listen(listener_, 8) != 0)
      throw std::runtime_error("test server: cannot listen on 127.0.0.1");
    socklen_t length = sizeof address;
    getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &length);
    port_ = ntohs(address.sin_port);
    thread_ = std::thread([this] { serve(); });
  }
  ~ReplayServer() {
    stop_ = true;
    thread_.join();
    close(listener_);
  }
  // Base URL (the path Open-Meteo's would have); the query string is appended to it.
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1/forecast"; }
  int requests() const { return requests_; }
  std::string lastRequestLine() const { return last_line_; }

 private:
  void serve() {
    while (!stop_) {
      pollfd p{listener_, POLLIN, 0};
      if (poll(&p, 1, 20) <= 0) continue;
      const int client = accept(listener_, nullptr, nullptr);
      if (client < 0) continue;
      std::string request;
      char buffer[2048];
      while (request.find("\r\n\r\n") == std::string::npos) {
        const ssize_t n = recv(client, buffer, sizeof buffer, 0);
        if (n <= 0) break;
        request.append(buffer, size_t(n));
      }
      ++requests_;
      last_line_ = request.substr(0, request.find("\r\n"));
      if (hang_) {
        while (!stop_) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      } else {
        const std::string response = "HTTP/1.0 " + std::to_string(status_) + " X\r\nContent-Type: application/json\r\nContent-Length: " +
                                     std::to_string(body_.size()) + "\r\n\r\n" + body_;
        if (trickle_ms_ <= 0) {
          send(client, response.data(), response.size(), MSG_NOSIGNAL);
        } else {
          for (std::size_t i = 0; i < response.size() && !stop_; ++i) {
            if (send(client, response.data() + i, 1, MSG_NOSIGNAL) != 1) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(trickle_ms_));
          }
        }
      }
      close(client);
    }
  }

  int status_;
  std::string body_;
  bool hang_;
  int trickle_ms_;
  int listener_ = -1;
  uint16_t port_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<int> requests_{0};
  std::string last_line_;
  std::thread thread_;
};

}  // namespace polis::test
