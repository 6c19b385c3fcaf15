#include "hector/hw/telemetry.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "hector/common/error.h"

namespace hector::hw {
namespace {

// longest number text: -1.2345678901234567e-308
constexpr std::size_t kMaxNumber = 32;

// lead, then name as a JSON string literal (quotes, backslash and control characters
// escaped), then ':'
std::string MemberPrefix(char lead, const std::string& name) {
  std::string out;
  out.reserve(name.size() + 4);
  out.push_back(lead);
  out.push_back('"');
  for (const char c : name) {
    if (c == '"' || c == '\\') {
      out.push_back('\\');
      out.push_back(c);
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof(escape), "\\u%04x", static_cast<unsigned>(c));
      out.append(escape);
    } else {
      out.push_back(c);
    }
  }
  out.push_back('"');
  out.push_back(':');
  return out;
}

}  // namespace

TelemetrySender::TelemetrySender(const TelemetryConfig& config,
                                 const std::vector<std::string>& columns)
    : config_(config), socket_("0.0.0.0", 0) {
  HECTOR_DEMAND(config.decimation >= 1);
  socket_.SetPeer(config.host, config.port);
  time_prefix_ = MemberPrefix('{', config.time_key);
  std::size_t worst = time_prefix_.size() + kMaxNumber + 1;
  for (const std::string& name : columns) {
    prefixes_.push_back(name == config.time_key ? std::string() : MemberPrefix(',', name));
    worst += prefixes_.back().size() + kMaxNumber;
  }
  if (worst > kMaxDatagram) {
    std::string reason = std::to_string(columns.size());
    reason += " columns may need ";
    reason += std::to_string(worst);
    reason += " bytes, more than one UDP datagram (";
    reason += std::to_string(kMaxDatagram);
    reason += ")";
    throw ConfigError("", 0, "telemetry", reason);
  }
  buffer_.resize(worst + 1);
}

std::string_view TelemetrySender::Format(double t_s, std::span<const double> row) {
  HECTOR_DEMAND(row.size() == prefixes_.size());
  char* out = buffer_.data();
  std::size_t n = 0;
  // appends text (sized at construction, so it always fits)
  const auto append = [&](const char* text, std::size_t size) {
    std::memcpy(out + n, text, size);
    n += size;
  };
  const auto number = [&](double v) {
    if (!std::isfinite(v)) {
      append("null", 4);
      return;
    }
    const int written = std::snprintf(out + n, kMaxNumber, "%.17g", v);
    n += static_cast<std::size_t>(written);
  };
  append(time_prefix_.data(), time_prefix_.size());
  number(t_s);
  for (std::size_t i = 0; i < prefixes_.size(); ++i) {
    if (prefixes_[i].empty()) continue;
    append(prefixes_[i].data(), prefixes_[i].size());
    number(row[i]);
  }
  append("}", 1);
  length_ = n;
  return {buffer_.data(), length_};
}

bool TelemetrySender::Send(double t_s, std::span<const double> row) {
  const bool due = rows_ % static_cast<std::uint64_t>(config_.decimation) == 0;
  ++rows_;
  if (!due) return false;
  const std::string_view text = Format(t_s, row);
  if (!socket_.Send({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()})) {
    return false;
  }
  ++sent_;
  return true;
}

}  // namespace hector::hw
