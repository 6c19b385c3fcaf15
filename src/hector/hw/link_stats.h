// Receiver-side packet accounting of the hardware link (issue 17 item 1): every datagram that
// arrives is classified once and counted per kind. Only kInOrder and kAfterGap messages are
// handed on; duplicates, reordered (older than the newest accepted) and late (stale) messages
// are dropped, as are datagrams that failed to decode (kCorrupted: bad CRC; kMalformed: any
// other DecodeStatus).
//
// Sequence numbers are u32 and compared by serial-number arithmetic (RFC 1982: a difference
// of less than 2^31 ahead is newer), so wrap-around is handled. A 64-entry window of the
// sequence numbers just behind the newest tells a duplicate from a reordered packet; older
// than the window counts as reordered.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <span>

#include "hector/common/visit.h"
#include "hector/hw/protocol.h"

namespace hector::hw {

/// How one received datagram was classified.
enum class PacketClass {
  kInOrder,    // sequence = newest + 1 (or the first packet): accepted
  kAfterGap,   // newer than newest + 1: accepted; the missing ones are counted as lost
  kDuplicate,  // a sequence already received: dropped
  kReordered,  // older than the newest, not received before: dropped
  kLate,       // newer, but its stamp is older than the staleness bound: dropped
  kCorrupted,  // CRC mismatch: dropped
  kMalformed,  // short, bad magic/version/type/size/field: dropped
};
inline constexpr EnumName<PacketClass> kPacketClassNames[] = {
    {PacketClass::kInOrder, "in_order"},    {PacketClass::kAfterGap, "after_gap"},
    {PacketClass::kDuplicate, "duplicate"}, {PacketClass::kReordered, "reordered"},
    {PacketClass::kLate, "late"},           {PacketClass::kCorrupted, "corrupted"},
    {PacketClass::kMalformed, "malformed"}};
/// Name table of PacketClass (common/visit.h).
constexpr std::span<const EnumName<PacketClass>> EnumNames(PacketClass) {
  return kPacketClassNames;
}

/// True for the classes whose message is handed on (kInOrder, kAfterGap).
constexpr bool IsAccepted(PacketClass c) {
  return c == PacketClass::kInOrder || c == PacketClass::kAfterGap;
}

/// Counters of one receiving endpoint, since construction or ResetCounts().
struct LinkStats {
  std::uint64_t received = 0;  // datagrams classified (every class)
  std::uint64_t accepted = 0;  // in_order + after_gap
  std::uint64_t in_order = 0;
  std::uint64_t after_gap = 0;  // accepted packets that followed a gap
  std::uint64_t lost = 0;       // sequence numbers skipped at gaps (includes the ones that
                                // arrive later and are then counted as reordered)
  std::uint64_t duplicated = 0;
  std::uint64_t reordered = 0;
  std::uint64_t late = 0;
  std::uint64_t corrupted = 0;                                    // DecodeStatus::kBadCrc
  std::uint64_t malformed = 0;                                    // every other decode failure
  std::array<std::uint64_t, kNumDecodeStatus> decode_failures{};  // indexed by DecodeStatus
  std::uint64_t longest_gap = 0;  // most sequence numbers skipped at once
};

/// Staleness bound of the tracker. Stamps and `now` are in the caller's unit: seconds of one
/// clock (real time: the receiver's estimate of the sender's clock), or ticks in lockstep.
struct SequenceTrackerConfig {
  double max_age = std::numeric_limits<double>::infinity();  // now - stamp above this: late

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("max_age", &max_age, "a message older than this is late and dropped [s or ticks]",
             Range{0, std::numeric_limits<double>::infinity()});
  }
};

/// Classifies and counts received datagrams of one stream (one sender, one message type).
/// No allocation.
class SequenceTracker {
 public:
  /// Window of recent sequence numbers remembered for duplicate detection.
  static constexpr int kWindow = 64;

  explicit SequenceTracker(SequenceTrackerConfig config = {}) : config_(config) {}

  /// Classifies a decoded message with header sequence `sequence` and time `stamp` arriving at
  /// `now` (same unit as stamp), updates the counters and returns the class.
  PacketClass Observe(std::uint32_t sequence, double stamp, double now);
  /// Counts a datagram that failed to decode (status != kOk): kCorrupted or kMalformed.
  PacketClass ObserveDecodeFailure(DecodeStatus status);

  /// Forgets the sequence history (the next packet is in order, e.g. after the peer
  /// restarted); counters are kept.
  void ResetHistory();
  /// Zeroes the counters; history is kept.
  void ResetCounts() { stats_ = LinkStats{}; }

  const LinkStats& stats() const { return stats_; }
  /// True once a packet was accepted.
  bool has_newest() const { return has_newest_; }
  /// Sequence number of the newest accepted or late packet.
  std::uint32_t newest_sequence() const { return newest_; }
  const SequenceTrackerConfig& config() const { return config_; }

 private:
  SequenceTrackerConfig config_;
  LinkStats stats_;
  bool has_newest_ = false;
  std::uint32_t newest_ = 0;
  std::uint64_t window_ = 0;  // bit i: newest_ - i was received (bit 0: newest_ itself)
};

}  // namespace hector::hw
