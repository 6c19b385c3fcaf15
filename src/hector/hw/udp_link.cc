#include "hector/hw/udp_link.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>

#include "hector/common/error.h"
#include "hector/hw/fault_injector.h"

namespace hector::hw {
namespace {

std::string Url(const std::string& host, int port) {
  return "udp://" + host + ":" + std::to_string(port);
}

// resolves an IPv4 host name or dotted address (setup only: may allocate)
sockaddr_in Resolve(const std::string& host, int port) {
  if (port < 0 || port > 65535) {
    throw ConfigError("", 0, Url(host, port), "port must be in [0, 65535]");
  }
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &address.sin_addr) == 1) return address;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (rc != 0 || found == nullptr) {
    throw ConfigError("", 0, Url(host, port),
                      std::string("cannot resolve host: ") + gai_strerror(rc));
  }
  address.sin_addr = reinterpret_cast<const sockaddr_in*>(found->ai_addr)->sin_addr;
  freeaddrinfo(found);
  return address;
}

using Clock = std::chrono::steady_clock;

}  // namespace

UdpAddress ParseUdpAddress(std::string_view text, const std::string& key) {
  const std::string original(text);
  constexpr std::string_view kScheme = "udp://";
  if (text.substr(0, kScheme.size()) == kScheme) text.remove_prefix(kScheme.size());
  const std::size_t colon = text.rfind(':');
  if (colon == std::string_view::npos || colon == 0 || colon + 1 == text.size()) {
    throw ConfigError("", 0, key, "'" + original + "' is not udp://HOST:PORT");
  }
  UdpAddress address;
  address.host = std::string(text.substr(0, colon));
  const std::string_view port_text = text.substr(colon + 1);
  int port = -1;
  const auto [end, error] =
      std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (error != std::errc() || end != port_text.data() + port_text.size() || port < 0 ||
      port > 65535) {
    throw ConfigError("", 0, key, "'" + original + "': port must be an integer in [0, 65535]");
  }
  address.port = port;
  return address;
}

UdpSocket::UdpSocket(const std::string& bind_host, int bind_port) {
  const sockaddr_in address = Resolve(bind_host, bind_port);
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    throw ConfigError("", 0, Url(bind_host, bind_port),
                      std::string("cannot create a UDP socket: ") + std::strerror(errno));
  }
  if (bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
    const int err = errno;
    Close();
    throw ConfigError("", 0, Url(bind_host, bind_port),
                      std::string("cannot bind: ") + std::strerror(err));
  }
}

UdpSocket::~UdpSocket() { Close(); }

UdpSocket::UdpSocket(UdpSocket&& other) noexcept { *this = std::move(other); }

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    Close();
    fd_ = other.fd_;
    peer_ = other.peer_;
    has_peer_ = other.has_peer_;
    peer_fixed_ = other.peer_fixed_;
    sent_ = other.sent_;
    send_errors_ = other.send_errors_;
    received_ = other.received_;
    truncated_ = other.truncated_;
    other.fd_ = -1;
  }
  return *this;
}

void UdpSocket::Close() {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
}

void UdpSocket::SetPeer(const std::string& host, int port) {
  peer_ = Resolve(host, port);
  has_peer_ = true;
  peer_fixed_ = true;
}

int UdpSocket::local_port() const {
  sockaddr_in address{};
  socklen_t length = sizeof(address);
  if (getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length) != 0) return -1;
  return ntohs(address.sin_port);
}

bool UdpSocket::Send(std::span<const std::uint8_t> datagram) {
  if (!has_peer_) {
    ++send_errors_;
    return false;
  }
  const ssize_t n = sendto(fd_, datagram.data(), datagram.size(), MSG_DONTWAIT,
                           reinterpret_cast<const sockaddr*>(&peer_), sizeof(peer_));
  if (n != static_cast<ssize_t>(datagram.size())) {
    ++send_errors_;
    return false;
  }
  ++sent_;
  return true;
}

ReceiveStatus UdpSocket::Receive(std::span<std::uint8_t> buffer, double timeout_s,
                                 std::size_t* size) {
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(std::max(timeout_s, 0.0)));
  while (true) {
    sockaddr_in from{};
    socklen_t from_length = sizeof(from);
    const ssize_t n = recvfrom(fd_, buffer.data(), buffer.size(), MSG_DONTWAIT | MSG_TRUNC,
                               reinterpret_cast<sockaddr*>(&from), &from_length);
    if (n >= 0) {
      ++received_;
      if (static_cast<std::size_t>(n) > buffer.size()) ++truncated_;
      *size = std::min(static_cast<std::size_t>(n), buffer.size());
      // the sender becomes the peer unless one was set
      if (!peer_fixed_) {
        peer_ = from;
        has_peer_ = true;
      }
      return ReceiveStatus::kData;
    }
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) return ReceiveStatus::kError;
    // wait for the socket to become readable, up to the deadline
    int wait_ms = -1;
    if (timeout_s >= 0.0) {
      const auto left = deadline - Clock::now();
      if (left <= Clock::duration::zero()) return ReceiveStatus::kTimeout;
      wait_ms =
          static_cast<int>(std::ceil(std::chrono::duration<double, std::milli>(left).count()));
    }
    pollfd p{fd_, POLLIN, 0};
    const int ready = poll(&p, 1, wait_ms);
    if (ready < 0 && errno != EINTR) return ReceiveStatus::kError;
  }
}

MessageLink::MessageLink(UdpSocket* socket, SequenceTrackerConfig tracker, FaultInjector* outgoing,
                         FaultInjector* incoming)
    : socket_(socket), tracker_(tracker), outgoing_(outgoing), incoming_(incoming) {
  HECTOR_DEMAND(socket_ != nullptr);
}

bool MessageLink::SendBytes(std::size_t size, double now) {
  const std::span<const std::uint8_t> datagram(send_buffer_.data(), size);
  if (outgoing_ == nullptr) return socket_->Send(datagram);
  outgoing_->Push(datagram, now);
  const std::uint64_t errors_before = socket_->send_errors();
  Flush(now);
  return socket_->send_errors() == errors_before;
}

bool MessageLink::Send(const StateMessage& message, double now) {
  return SendBytes(Encode(message, send_buffer_), now);
}

bool MessageLink::Send(const CommandMessage& message, double now) {
  return SendBytes(Encode(message, send_buffer_), now);
}

void MessageLink::Flush(double now) {
  if (outgoing_ == nullptr) return;
  while (true) {
    const std::size_t size = outgoing_->Pop(now, release_buffer_);
    if (size == 0) break;
    socket_->Send(std::span<const std::uint8_t>(release_buffer_.data(), size));
  }
}

template <typename Message>
ReceiveStatus MessageLink::ReceiveMessage(Message* out, double timeout_s, double now) {
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(std::max(timeout_s, 0.0)));
  // classifies one datagram; true if it was accepted into *out
  const auto take = [&](std::span<const std::uint8_t> datagram) {
    Message decoded;
    const DecodeStatus status = Decode(datagram, &decoded);
    if (status != DecodeStatus::kOk) {
      tracker_.ObserveDecodeFailure(status);
      return false;
    }
    const PacketClass c = tracker_.Observe(decoded.header.sequence, decoded.header.robot_time, now);
    if (!IsAccepted(c)) return false;
    *out = decoded;
    return true;
  };
  while (true) {
    // datagrams the incoming injector held back and are due now
    if (incoming_ != nullptr) {
      std::size_t size = incoming_->Pop(now, release_buffer_);
      while (size > 0) {
        if (take(std::span<const std::uint8_t>(release_buffer_.data(), size))) {
          return ReceiveStatus::kData;
        }
        size = incoming_->Pop(now, release_buffer_);
      }
    }
    double left = 0.0;
    if (timeout_s < 0.0) {
      left = -1.0;
    } else {
      left = std::max(0.0, std::chrono::duration<double>(deadline - Clock::now()).count());
    }
    std::size_t size = 0;
    const ReceiveStatus status = socket_->Receive(receive_buffer_, left, &size);
    if (status != ReceiveStatus::kData) return status;
    const std::span<const std::uint8_t> datagram(receive_buffer_.data(), size);
    if (incoming_ != nullptr) {
      incoming_->Push(datagram, now);
      continue;
    }
    if (take(datagram)) return ReceiveStatus::kData;
  }
}

ReceiveStatus MessageLink::Receive(StateMessage* out, double timeout_s, double now) {
  return ReceiveMessage(out, timeout_s, now);
}

ReceiveStatus MessageLink::Receive(CommandMessage* out, double timeout_s, double now) {
  return ReceiveMessage(out, timeout_s, now);
}

}  // namespace hector::hw
