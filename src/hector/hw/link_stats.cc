#include "hector/hw/link_stats.h"

#include <algorithm>

#include "hector/common/error.h"

namespace hector::hw {

PacketClass SequenceTracker::Observe(std::uint32_t sequence, double stamp, double now) {
  ++stats_.received;
  // serial-number difference: positive = newer than the newest seen
  const std::int32_t ahead = static_cast<std::int32_t>(sequence - newest_);
  PacketClass result;
  if (!has_newest_ || ahead > 0) {
    // newer: advance the window over the skipped sequence numbers
    const std::uint64_t skipped = has_newest_ ? static_cast<std::uint64_t>(ahead) - 1 : 0;
    window_ = (has_newest_ && ahead < kWindow) ? (window_ << ahead) | 1u : 1u;
    newest_ = sequence;
    has_newest_ = true;
    stats_.lost += skipped;
    stats_.longest_gap = std::max(stats_.longest_gap, skipped);
    if (now - stamp > config_.max_age) {
      result = PacketClass::kLate;
    } else {
      result = skipped == 0 ? PacketClass::kInOrder : PacketClass::kAfterGap;
    }
  } else {
    // not newer: a duplicate if the window remembers it, else reordered (dropped either way)
    const std::uint32_t behind = newest_ - sequence;
    const bool seen = behind < static_cast<std::uint32_t>(kWindow) && ((window_ >> behind) & 1u);
    if (seen) {
      result = PacketClass::kDuplicate;
    } else {
      result = PacketClass::kReordered;
      if (behind < static_cast<std::uint32_t>(kWindow)) window_ |= std::uint64_t{1} << behind;
    }
  }
  switch (result) {
    case PacketClass::kInOrder:
      ++stats_.in_order;
      ++stats_.accepted;
      break;
    case PacketClass::kAfterGap:
      ++stats_.after_gap;
      ++stats_.accepted;
      break;
    case PacketClass::kDuplicate:
      ++stats_.duplicated;
      break;
    case PacketClass::kReordered:
      ++stats_.reordered;
      break;
    case PacketClass::kLate:
      ++stats_.late;
      break;
    case PacketClass::kCorrupted:
    case PacketClass::kMalformed:
      break;
  }
  return result;
}

PacketClass SequenceTracker::ObserveDecodeFailure(DecodeStatus status) {
  HECTOR_DEMAND(status != DecodeStatus::kOk);
  ++stats_.received;
  ++stats_.decode_failures[static_cast<int>(status)];
  if (status == DecodeStatus::kBadCrc) {
    ++stats_.corrupted;
    return PacketClass::kCorrupted;
  }
  ++stats_.malformed;
  return PacketClass::kMalformed;
}

void SequenceTracker::ResetHistory() {
  has_newest_ = false;
  newest_ = 0;
  window_ = 0;
}

}  // namespace hector::hw
