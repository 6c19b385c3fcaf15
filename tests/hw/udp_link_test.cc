#include "hector/hw/udp_link.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "common/alloc_counter.h"
#include "hector/common/error.h"
#include "hector/hw/fault_injector.h"

namespace hector::hw {
namespace {

// a generous timeout for loopback datagrams that were already sent (not a timing assertion:
// the receive returns as soon as the datagram is there)
constexpr double kWait = 2.0;

TEST(UdpAddressTest, Parses) {
  UdpAddress a = ParseUdpAddress("udp://127.0.0.1:9870");
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 9870);
  a = ParseUdpAddress("localhost:0");
  EXPECT_EQ(a.host, "localhost");
  EXPECT_EQ(a.port, 0);
}

TEST(UdpAddressTest, BadInputIsAConfigErrorNamingTheKey) {
  for (const char* bad : {"udp://127.0.0.1", "udp://:9000", "127.0.0.1:", "host:65536", "host:-1",
                          "host:12ab", "udp://"}) {
    try {
      ParseUdpAddress(bad, "--robot");
      ADD_FAILURE() << bad << " parsed";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "--robot") << bad;
    }
  }
}

TEST(UdpSocketTest, BindToABadAddressIsAConfigError) {
  EXPECT_THROW(UdpSocket("", 0), ConfigError);
  EXPECT_THROW(UdpSocket("127.0.0.1", 70000), ConfigError);
  UdpSocket taken("127.0.0.1", 0);
  EXPECT_THROW(UdpSocket("127.0.0.1", taken.local_port()), ConfigError);
}

TEST(UdpSocketTest, LoopbackDatagramBothWays) {
  UdpSocket robot("127.0.0.1", 0);
  UdpSocket controller("127.0.0.1", 0);
  ASSERT_GT(robot.local_port(), 0);
  EXPECT_FALSE(controller.has_peer());
  std::array<std::uint8_t, 16> out{};
  EXPECT_FALSE(controller.Send(out));  // no peer yet
  EXPECT_EQ(controller.send_errors(), 1u);
  controller.SetPeer("127.0.0.1", robot.local_port());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<std::uint8_t>(i + 1);
  ASSERT_TRUE(controller.Send(out));
  std::array<std::uint8_t, 64> in{};
  std::size_t size = 0;
  ASSERT_EQ(robot.Receive(in, kWait, &size), ReceiveStatus::kData);
  ASSERT_EQ(size, out.size());
  for (std::size_t i = 0; i < size; ++i) EXPECT_EQ(in[i], out[i]);
  // the robot answers whoever sent to it
  EXPECT_TRUE(robot.has_peer());
  ASSERT_TRUE(robot.Send(std::span<const std::uint8_t>(in.data(), 3)));
  ASSERT_EQ(controller.Receive(in, kWait, &size), ReceiveStatus::kData);
  EXPECT_EQ(size, 3u);
  // nothing queued: timeout 0 returns at once
  EXPECT_EQ(controller.Receive(in, 0.0, &size), ReceiveStatus::kTimeout);
  EXPECT_EQ(controller.Receive(in, 0.002, &size), ReceiveStatus::kTimeout);
}

TEST(UdpSocketTest, OversizedDatagramIsTruncatedAndCounted) {
  UdpSocket a("127.0.0.1", 0);
  UdpSocket b("127.0.0.1", 0);
  a.SetPeer("127.0.0.1", b.local_port());
  std::array<std::uint8_t, 100> big{};
  ASSERT_TRUE(a.Send(big));
  std::array<std::uint8_t, 10> small{};
  std::size_t size = 0;
  ASSERT_EQ(b.Receive(small, kWait, &size), ReceiveStatus::kData);
  EXPECT_EQ(size, small.size());
  EXPECT_EQ(b.truncated(), 1u);
}

TEST(MessageLinkTest, StateAndCommandOverLoopback) {
  UdpSocket robot_socket("127.0.0.1", 0);
  UdpSocket controller_socket("127.0.0.1", 0);
  controller_socket.SetPeer("127.0.0.1", robot_socket.local_port());
  MessageLink robot(&robot_socket);
  MessageLink controller(&controller_socket);
  for (std::uint32_t k = 0; k < 20; ++k) {
    CommandMessage command;
    command.header.sequence = k;
    command.header.robot_time = 0.001 * k;
    command.num_joints = 16;
    command.command.tau_ff[3] = 1.5 * k;
    ASSERT_TRUE(controller.Send(command, 0.001 * k));
    CommandMessage got;
    ASSERT_EQ(robot.Receive(&got, kWait, 0.001 * k), ReceiveStatus::kData);
    EXPECT_EQ(got.header.sequence, k);
    EXPECT_EQ(got.command.tau_ff[3], 1.5 * k);
    StateMessage state;
    state.header.sequence = k;
    state.header.robot_time = 0.001 * k;
    state.last_command_sequence = got.header.sequence;
    state.num_joints = 16;
    ASSERT_TRUE(robot.Send(state, 0.001 * k));
    StateMessage state_got;
    ASSERT_EQ(controller.Receive(&state_got, kWait, 0.001 * k), ReceiveStatus::kData);
    EXPECT_EQ(state_got.last_command_sequence, k);
  }
  EXPECT_EQ(robot.stats().in_order, 20u);
  EXPECT_EQ(controller.stats().in_order, 20u);
  EXPECT_EQ(robot.stats().lost, 0u);
}

TEST(MessageLinkTest, WrongTypeAndGarbageAreCountedNotAccepted) {
  UdpSocket a("127.0.0.1", 0);
  UdpSocket b("127.0.0.1", 0);
  a.SetPeer("127.0.0.1", b.local_port());
  MessageLink sender(&a);
  MessageLink receiver(&b);
  StateMessage state;  // a state where a command is expected
  sender.Send(state, 0.0);
  std::array<std::uint8_t, 7> garbage{1, 2, 3, 4, 5, 6, 7};
  a.Send(garbage);
  CommandMessage command;
  command.header.sequence = 9;
  sender.Send(command, 0.0);
  CommandMessage got;
  ASSERT_EQ(receiver.Receive(&got, kWait, 0.0), ReceiveStatus::kData);
  EXPECT_EQ(got.header.sequence, 9u);
  EXPECT_EQ(receiver.stats().malformed, 2u);
  EXPECT_EQ(receiver.stats().decode_failures[static_cast<int>(DecodeStatus::kBadType)], 1u);
  EXPECT_EQ(receiver.stats().decode_failures[static_cast<int>(DecodeStatus::kShort)], 1u);
  EXPECT_EQ(receiver.stats().accepted, 1u);
  EXPECT_EQ(receiver.Receive(&got, 0.0, 0.0), ReceiveStatus::kTimeout);
}

TEST(MessageLinkTest, InjectedFaultsAreSeenByTheReceiver) {
  UdpSocket a("127.0.0.1", 0);
  UdpSocket b("127.0.0.1", 0);
  a.SetPeer("127.0.0.1", b.local_port());
  LinkFaultConfig faults;
  FaultInjector outgoing(faults);
  MessageLink sender(&a, {}, &outgoing);
  MessageLink receiver(&b);
  const double period = 0.001;
  CommandMessage command;
  CommandMessage got;
  int accepted = 0;
  // drop 3 (seq 2..4), duplicate seq 6, corrupt seq 8, hold back seq 10 behind seq 11
  for (std::uint32_t k = 0; k < 14; ++k) {
    const double now = k * period;
    if (k == 2) outgoing.DropNext(3);
    if (k == 6) outgoing.DuplicateNext(1);
    if (k == 8) outgoing.CorruptNext(1);
    if (k == 10) outgoing.ReorderNext(1);
    command.header.sequence = k;
    sender.Send(command, now);
    while (receiver.Receive(&got, k == 13 ? 0.05 : 0.01, now) == ReceiveStatus::kData) {
      ++accepted;
    }
  }
  sender.Flush(1.0);
  while (receiver.Receive(&got, 0.05, 1.0) == ReceiveStatus::kData) ++accepted;
  const LinkStats& s = receiver.stats();
  // 2, 3, 4 dropped; 8 corrupted (a gap for the tracker); 10 arrives after 11 (a gap, then
  // reordered and dropped)
  EXPECT_EQ(s.lost, 5u);
  EXPECT_EQ(s.duplicated, 1u);
  EXPECT_EQ(s.corrupted, 1u);
  EXPECT_EQ(s.reordered, 1u);
  EXPECT_EQ(s.accepted, 9u);   // 0 1 5 6 7 9 11 12 13
  EXPECT_EQ(s.after_gap, 3u);  // 5, 9, 11
  EXPECT_EQ(accepted, static_cast<int>(s.accepted));
  EXPECT_EQ(outgoing.counts().dropped_burst, 3u);
  EXPECT_EQ(outgoing.counts().duplicated, 1u);
  EXPECT_EQ(outgoing.counts().corrupted, 1u);
  EXPECT_EQ(outgoing.counts().reordered, 1u);
}

TEST(MessageLinkTest, SendAndReceiveDoNotAllocate) {
  UdpSocket a("127.0.0.1", 0);
  UdpSocket b("127.0.0.1", 0);
  a.SetPeer("127.0.0.1", b.local_port());
  LinkFaultConfig faults;
  faults.duplicate_probability = 0.2;
  faults.jitter = 0.0005;
  FaultInjector outgoing(faults);
  FaultInjector incoming(faults);
  MessageLink sender(&a, {}, &outgoing);
  MessageLink receiver(&b, {}, nullptr, &incoming);
  StateMessage state;
  StateMessage got;
  sender.Send(state, 0.0);  // first use outside the counter
  receiver.Receive(&got, kWait, 0.0);
  test::AllocCounter counter;
  for (std::uint32_t k = 1; k < 200; ++k) {
    state.header.sequence = k;
    sender.Send(state, 0.001 * k);
    receiver.Receive(&got, 0.0, 0.001 * k);
  }
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace hector::hw
