// POSIX UDP endpoints of the hardware link (issue 17 item 1, SPEC section 12). A UdpSocket is
// bound at construction (port 0: an ephemeral port), non-blocking, and sends to a peer that is
// either set with SetPeer() or learnt from the last datagram received (the robot side answers
// whoever commands it). Send and Receive work on caller-provided buffers and never allocate;
// Receive waits with poll(2) up to a timeout.
//
// MessageLink puts the protocol on top: encode into its own buffer, optional fault injection
// on the way out and in (hw/fault_injector.h), decode, and classify with a SequenceTracker.
#pragma once

#include <netinet/in.h>

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "hector/hw/link_stats.h"
#include "hector/hw/protocol.h"

namespace hector::hw {

class FaultInjector;

/// A UDP address as given by a user: "udp://HOST:PORT" or "HOST:PORT" (HOST a name or an
/// IPv4 address, PORT 0..65535).
struct UdpAddress {
  std::string host = "127.0.0.1";
  int port = 0;
};

/// Parses "udp://HOST:PORT" or "HOST:PORT". Throws ConfigError naming `key` (the option or
/// YAML key the text came from) and the reason on bad input.
UdpAddress ParseUdpAddress(std::string_view text, const std::string& key = "robot");

/// The outcome of one Receive().
enum class ReceiveStatus { kData, kTimeout, kError };

/// One bound, non-blocking IPv4 UDP socket. Move-only; closes on destruction.
class UdpSocket {
 public:
  /// Binds to bind_host:bind_port (port 0: ephemeral, see local_port()). Throws ConfigError
  /// naming "udp://host:port" if the address does not resolve or the bind fails.
  UdpSocket(const std::string& bind_host, int bind_port);
  ~UdpSocket();
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// Sets the peer Send() writes to (resolved once here). Throws ConfigError like the
  /// constructor.
  void SetPeer(const std::string& host, int port);
  /// True once a peer is set or a datagram was received (the sender becomes the peer unless
  /// SetPeer() fixed one).
  bool has_peer() const { return has_peer_; }

  /// Sends one datagram to the peer. Returns false (and counts a send error) if there is no
  /// peer or the kernel refused it (e.g. a full buffer: non-blocking, never waits). No
  /// allocation.
  bool Send(std::span<const std::uint8_t> datagram);
  /// Receives one datagram into `buffer`, waiting up to timeout_s seconds (0: only what is
  /// queued; negative: forever). On kData, *size is the datagram length, clipped to the buffer
  /// (a longer datagram is counted as truncated and then fails to decode). No allocation.
  ReceiveStatus Receive(std::span<std::uint8_t> buffer, double timeout_s, std::size_t* size);

  /// The bound port (the ephemeral one when bound with port 0).
  int local_port() const;
  int fd() const { return fd_; }
  std::uint64_t sent() const { return sent_; }
  std::uint64_t send_errors() const { return send_errors_; }
  std::uint64_t received() const { return received_; }
  std::uint64_t truncated() const { return truncated_; }

 private:
  void Close();

  int fd_ = -1;
  sockaddr_in peer_{};
  bool has_peer_ = false;
  bool peer_fixed_ = false;
  std::uint64_t sent_ = 0;
  std::uint64_t send_errors_ = 0;
  std::uint64_t received_ = 0;
  std::uint64_t truncated_ = 0;
};

/// Messages over a UdpSocket: encode, inject faults, send; receive, inject faults, decode,
/// classify. The injectors are optional (nullptr: none) and not owned. `now` is the caller's
/// clock (seconds, or tick x period in lockstep) used by the injectors and the staleness
/// check (SequenceTrackerConfig::max_age, compared with the message's header.robot_time, so
/// pass the receiver's estimate of the sender's robot time). No allocation after construction.
class MessageLink {
 public:
  /// `socket` must outlive the link.
  MessageLink(UdpSocket* socket, SequenceTrackerConfig tracker = {},
              FaultInjector* outgoing = nullptr, FaultInjector* incoming = nullptr);

  /// Encodes and sends (through the outgoing injector: it may drop, hold back, duplicate or
  /// corrupt the datagram, and releases held ones that are due). Returns false on a send
  /// error of this datagram (an injected drop is not an error).
  bool Send(const StateMessage& message, double now);
  bool Send(const CommandMessage& message, double now);
  /// Sends the datagrams the outgoing injector holds and are due at `now`.
  void Flush(double now);

  /// Receives until a message of the type of *out is accepted (in order or after a gap) or
  /// timeout_s passes (0: only what is queued); every datagram on the way is classified and
  /// counted. kData: *out holds the accepted message. kTimeout: nothing accepted (*out is
  /// untouched). kError: the socket failed.
  ReceiveStatus Receive(StateMessage* out, double timeout_s, double now);
  ReceiveStatus Receive(CommandMessage* out, double timeout_s, double now);

  const LinkStats& stats() const { return tracker_.stats(); }
  SequenceTracker& tracker() { return tracker_; }
  UdpSocket& socket() { return *socket_; }

 private:
  bool SendBytes(std::size_t size, double now);
  template <typename Message>
  ReceiveStatus ReceiveMessage(Message* out, double timeout_s, double now);

  UdpSocket* socket_;
  SequenceTracker tracker_;
  FaultInjector* outgoing_;
  FaultInjector* incoming_;
  std::array<std::uint8_t, kMaxMessageSize> send_buffer_{};
  // one byte more than the largest message, so an oversized datagram shows as truncated
  std::array<std::uint8_t, kMaxMessageSize + 1> receive_buffer_{};
  std::array<std::uint8_t, kMaxMessageSize + 1> release_buffer_{};
};

}  // namespace hector::hw
