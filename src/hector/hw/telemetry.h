// Live telemetry (issue 17 item 5; format in docs/hw_protocol.md): the log row streamed over
// UDP as JSON, one object per datagram, to PlotJuggler's "UDP Server" (message protocol JSON,
// default port 9870):
//   {"t_s":12.345,"com_x_m":0.0123,"tau_left_knee_Nm":-8.5,...}
// The time comes first under time_key ("t_s"; PlotJuggler's "use field as timestamp"), then
// every column in log order under its log column name (a column named like time_key is not
// repeated). Numbers are printed with 17 significant digits (they parse back to the same
// double); NaN and +-inf, which JSON cannot carry, are null. The JSON text is built into a
// buffer sized at construction: Send() does not allocate.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hector/common/visit.h"
#include "hector/hw/udp_link.h"

namespace hector::hw {

/// Where and how often to stream (YAML section, e.g. `telemetry:`).
struct TelemetryConfig {
  bool enabled = false;
  std::string host = "127.0.0.1";
  int port = 9870;               // PlotJuggler's UDP server default
  int decimation = 10;           // send every decimation-th row (10: 100 Hz at 1 kHz)
  std::string time_key = "t_s";  // JSON key of the time

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("enabled", &enabled, "stream the log row as JSON over UDP");
    a->Visit("host", &host, "receiver host (PlotJuggler UDP server)");
    a->Visit("port", &port, "receiver UDP port", Range{1, 65535});
    a->Visit("decimation", &decimation, "send every n-th row", Range{1, 1e6});
    a->Visit("time_key", &time_key, "JSON key of the time [s]");
  }
};

/// Streams rows of named doubles as JSON datagrams.
class TelemetrySender {
 public:
  /// Largest datagram UDP over IPv4 carries.
  static constexpr std::size_t kMaxDatagram = 65507;

  /// Binds an ephemeral local port and sends to config.host:config.port. `columns` are the
  /// log's column names in row order. Throws ConfigError if the address is bad or the rows
  /// could not fit one datagram (too many columns).
  TelemetrySender(const TelemetryConfig& config, const std::vector<std::string>& columns);

  /// Sends {"t_s": t_s, columns[i]: row[i] ...} if this row is one of every `decimation`
  /// (the first row always is). row.size() must equal the column count (HECTOR_DEMAND).
  /// Returns true if a datagram was sent. No allocation.
  bool Send(double t_s, std::span<const double> row);
  /// Builds the JSON text of a row into the internal buffer without sending it (for tests
  /// and logs); the view is valid until the next Send/Format.
  std::string_view Format(double t_s, std::span<const double> row);

  std::uint64_t sent() const { return sent_; }
  std::uint64_t send_errors() const { return socket_.send_errors(); }
  int num_columns() const { return static_cast<int>(prefixes_.size()); }

 private:
  TelemetryConfig config_;
  UdpSocket socket_;
  std::string time_prefix_;            // {"t_s":
  std::vector<std::string> prefixes_;  // ,"name":  ("" for a column named time_key)
  std::vector<char> buffer_;
  std::size_t length_ = 0;
  std::uint64_t rows_ = 0;
  std::uint64_t sent_ = 0;
};

}  // namespace hector::hw
