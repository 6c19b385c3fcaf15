#include "hector/hw/link_stats.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace hector::hw {
namespace {

TEST(SequenceTrackerTest, InOrderStream) {
  SequenceTracker tracker;
  for (std::uint32_t s = 100; s < 200; ++s) {
    EXPECT_EQ(tracker.Observe(s, 0.0, 0.0), PacketClass::kInOrder);
  }
  EXPECT_EQ(tracker.stats().received, 100u);
  EXPECT_EQ(tracker.stats().accepted, 100u);
  EXPECT_EQ(tracker.stats().in_order, 100u);
  EXPECT_EQ(tracker.stats().lost, 0u);
  EXPECT_EQ(tracker.newest_sequence(), 199u);
}

TEST(SequenceTrackerTest, GapCountsTheMissingOnes) {
  SequenceTracker tracker;
  EXPECT_EQ(tracker.Observe(1, 0, 0), PacketClass::kInOrder);
  EXPECT_EQ(tracker.Observe(2, 0, 0), PacketClass::kInOrder);
  EXPECT_EQ(tracker.Observe(6, 0, 0), PacketClass::kAfterGap);  // 3, 4, 5 missing
  EXPECT_EQ(tracker.Observe(7, 0, 0), PacketClass::kInOrder);
  EXPECT_EQ(tracker.Observe(17, 0, 0), PacketClass::kAfterGap);  // 9 missing
  EXPECT_EQ(tracker.stats().lost, 12u);
  EXPECT_EQ(tracker.stats().after_gap, 2u);
  EXPECT_EQ(tracker.stats().longest_gap, 9u);
  EXPECT_EQ(tracker.stats().accepted, 5u);
}

TEST(SequenceTrackerTest, DuplicateAndReorderedAreDroppedAndTold) {
  SequenceTracker tracker;
  tracker.Observe(10, 0, 0);
  tracker.Observe(12, 0, 0);  // 11 missing
  EXPECT_EQ(tracker.Observe(12, 0, 0), PacketClass::kDuplicate);
  EXPECT_EQ(tracker.Observe(10, 0, 0), PacketClass::kDuplicate);
  EXPECT_EQ(tracker.Observe(11, 0, 0), PacketClass::kReordered);
  // the same reordered packet again is now a duplicate
  EXPECT_EQ(tracker.Observe(11, 0, 0), PacketClass::kDuplicate);
  // far older than the window: reordered (old)
  EXPECT_EQ(tracker.Observe(12 - 1000, 0, 0), PacketClass::kReordered);
  EXPECT_EQ(tracker.Observe(13, 0, 0), PacketClass::kInOrder);
  const LinkStats& s = tracker.stats();
  EXPECT_EQ(s.duplicated, 3u);
  EXPECT_EQ(s.reordered, 2u);
  EXPECT_EQ(s.accepted, 3u);
  EXPECT_EQ(s.received, 8u);
  EXPECT_EQ(s.received,
            s.accepted + s.duplicated + s.reordered + s.late + s.corrupted + s.malformed);
}

TEST(SequenceTrackerTest, WrapAroundIsInOrder) {
  SequenceTracker tracker;
  EXPECT_EQ(tracker.Observe(0xFFFFFFFEu, 0, 0), PacketClass::kInOrder);
  EXPECT_EQ(tracker.Observe(0xFFFFFFFFu, 0, 0), PacketClass::kInOrder);
  EXPECT_EQ(tracker.Observe(0u, 0, 0), PacketClass::kInOrder);
  EXPECT_EQ(tracker.Observe(2u, 0, 0), PacketClass::kAfterGap);
  EXPECT_EQ(tracker.Observe(0xFFFFFFFFu, 0, 0), PacketClass::kDuplicate);
  EXPECT_EQ(tracker.Observe(1u, 0, 0), PacketClass::kReordered);
  EXPECT_EQ(tracker.stats().lost, 1u);
}

TEST(SequenceTrackerTest, LateByStalenessBound) {
  SequenceTrackerConfig config;
  config.max_age = 0.005;  // s
  SequenceTracker tracker(config);
  EXPECT_EQ(tracker.Observe(1, 1.000, 1.001), PacketClass::kInOrder);
  EXPECT_EQ(tracker.Observe(2, 1.001, 1.010), PacketClass::kLate);     // 9 ms old
  EXPECT_EQ(tracker.Observe(3, 1.009, 1.010), PacketClass::kInOrder);  // the late one is not a gap
  EXPECT_EQ(tracker.Observe(2, 1.001, 1.010), PacketClass::kDuplicate);
  EXPECT_EQ(tracker.stats().late, 1u);
  EXPECT_EQ(tracker.stats().lost, 0u);
  // in ticks: the same rule with integer-valued stamps
  SequenceTrackerConfig ticks;
  ticks.max_age = 5;
  SequenceTracker tick_tracker(ticks);
  EXPECT_EQ(tick_tracker.Observe(1, 100, 105), PacketClass::kInOrder);
  EXPECT_EQ(tick_tracker.Observe(2, 100, 106), PacketClass::kLate);
}

TEST(SequenceTrackerTest, DecodeFailuresPerKind) {
  SequenceTracker tracker;
  EXPECT_EQ(tracker.ObserveDecodeFailure(DecodeStatus::kBadCrc), PacketClass::kCorrupted);
  EXPECT_EQ(tracker.ObserveDecodeFailure(DecodeStatus::kBadCrc), PacketClass::kCorrupted);
  EXPECT_EQ(tracker.ObserveDecodeFailure(DecodeStatus::kShort), PacketClass::kMalformed);
  EXPECT_EQ(tracker.ObserveDecodeFailure(DecodeStatus::kBadVersion), PacketClass::kMalformed);
  const LinkStats& s = tracker.stats();
  EXPECT_EQ(s.corrupted, 2u);
  EXPECT_EQ(s.malformed, 2u);
  EXPECT_EQ(s.decode_failures[static_cast<int>(DecodeStatus::kBadCrc)], 2u);
  EXPECT_EQ(s.decode_failures[static_cast<int>(DecodeStatus::kShort)], 1u);
  EXPECT_EQ(s.decode_failures[static_cast<int>(DecodeStatus::kBadVersion)], 1u);
  EXPECT_EQ(s.received, 4u);
  EXPECT_EQ(s.accepted, 0u);
}

TEST(SequenceTrackerTest, ResetHistoryAcceptsARestartedPeer) {
  SequenceTracker tracker;
  tracker.Observe(5000, 0, 0);
  EXPECT_EQ(tracker.Observe(0, 0, 0), PacketClass::kReordered);
  tracker.ResetHistory();
  EXPECT_EQ(tracker.Observe(0, 0, 0), PacketClass::kInOrder);
  EXPECT_EQ(tracker.Observe(1, 0, 0), PacketClass::kInOrder);
  EXPECT_EQ(tracker.stats().received, 4u);
  tracker.ResetCounts();
  EXPECT_EQ(tracker.stats().received, 0u);
  EXPECT_EQ(tracker.Observe(2, 0, 0), PacketClass::kInOrder);
}

}  // namespace
}  // namespace hector::hw
