// `hector run --telemetry udp://HOST:PORT`: every log row of the run streamed as JSON over UDP
// (hw/telemetry.h; PlotJuggler's UDP server, format in docs/hw_protocol.md), as a log row sink
// of the closed loop (scenario/closed_loop.h).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hector/hw/telemetry.h"
#include "hector/scenario/closed_loop.h"

namespace hector::app {

/// Streams the closed loop's log rows; the sender is made once the columns are known (setup),
/// so OnRow does not allocate.
class TelemetrySink : public scenario::LogRowSink {
 public:
  explicit TelemetrySink(const hw::TelemetryConfig& config) : config_(config) {}
  void Begin(const std::vector<std::string>& columns) override {
    sender_ = std::make_unique<hw::TelemetrySender>(config_, columns);
  }
  void OnRow(double t_s, std::span<const double> row) override {
    if (sender_ != nullptr) sender_->Send(t_s, row);
  }
  /// Datagrams sent so far (0 before the first run).
  std::uint64_t sent() const { return sender_ != nullptr ? sender_->sent() : 0; }

 private:
  hw::TelemetryConfig config_;
  std::unique_ptr<hw::TelemetrySender> sender_;
};

}  // namespace hector::app
