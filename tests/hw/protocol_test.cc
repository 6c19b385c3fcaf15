#include "hector/hw/protocol.h"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "common/alloc_counter.h"
#include "hector/hw/crc32.h"

namespace hector::hw {
namespace {

using Buffer = std::array<std::uint8_t, kMaxMessageSize>;

template <typename V>
void FillRandom(std::mt19937* rng, V* v) {
  std::normal_distribution<double> n(0.0, 10.0);
  for (int i = 0; i < v->size(); ++i) (*v)[i] = n(*rng);
}

StateMessage RandomState(std::mt19937* rng) {
  std::uniform_int_distribution<std::uint32_t> u32;
  StateMessage m;
  m.header.sequence = u32(*rng);
  m.header.robot_time = std::uniform_real_distribution<double>(0, 1e4)(*rng);
  m.header.send_time = std::uniform_real_distribution<double>(0, 1e4)(*rng);
  m.robot_tick = (static_cast<std::uint64_t>(u32(*rng)) << 32) | u32(*rng);
  m.last_command_sequence = u32(*rng);
  m.applied_mode = static_cast<CommandMode>(u32(*rng) % 3);
  m.status.watchdog_tripped = u32(*rng) % 2;
  m.status.damping_active = u32(*rng) % 2;
  m.status.command_rejected = u32(*rng) % 2;
  m.status.limit_clamped = u32(*rng) % 2;
  m.status.rejected_commands = u32(*rng);
  m.status.late_commands = u32(*rng);
  m.status.clamped_commands = u32(*rng);
  m.status.watchdog_trips = u32(*rng);
  m.num_joints = static_cast<int>(u32(*rng) % (kMaxJoints + 1));
  FillRandom(rng, &m.imu.gyro_B);
  FillRandom(rng, &m.imu.accel_B);
  FillRandom(rng, &m.joints.q);
  FillRandom(rng, &m.joints.qd);
  FillRandom(rng, &m.joints.tau);
  m.vio.fresh = u32(*rng) % 2;
  m.vio.stamp = std::uniform_real_distribution<double>(0, 1e4)(*rng);
  FillRandom(rng, &m.vio.p_WB);
  FillRandom(rng, &m.vio.quat_WB);
  FillRandom(rng, &m.vio.v_WB);
  m.orientation.valid = u32(*rng) % 2;
  FillRandom(rng, &m.orientation.quat_WB);
  return m;
}

CommandMessage RandomCommand(std::mt19937* rng) {
  std::uniform_int_distribution<std::uint32_t> u32;
  CommandMessage m;
  m.header.sequence = u32(*rng);
  m.header.robot_time = std::uniform_real_distribution<double>(0, 1e4)(*rng);
  m.header.send_time = std::uniform_real_distribution<double>(0, 1e4)(*rng);
  m.state_sequence = u32(*rng);
  m.mode = static_cast<CommandMode>(u32(*rng) % 4);
  m.num_joints = static_cast<int>(u32(*rng) % (kMaxJoints + 1));
  FillRandom(rng, &m.command.tau_ff);
  FillRandom(rng, &m.command.q_des);
  FillRandom(rng, &m.command.qd_des);
  FillRandom(rng, &m.command.kp);
  FillRandom(rng, &m.command.kd);
  return m;
}

// bit equality of doubles (NaN payloads included)
bool Same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
template <typename V>
bool SameVector(const V& a, const V& b) {
  for (int i = 0; i < a.size(); ++i) {
    if (!Same(a[i], b[i])) return false;
  }
  return true;
}

void ExpectSameHeader(const MessageHeader& a, const MessageHeader& b) {
  EXPECT_EQ(a.sequence, b.sequence);
  EXPECT_TRUE(Same(a.robot_time, b.robot_time));
  EXPECT_TRUE(Same(a.send_time, b.send_time));
}

void ExpectSameState(const StateMessage& a, const StateMessage& b) {
  ExpectSameHeader(a.header, b.header);
  EXPECT_EQ(a.robot_tick, b.robot_tick);
  EXPECT_EQ(a.last_command_sequence, b.last_command_sequence);
  EXPECT_EQ(a.applied_mode, b.applied_mode);
  EXPECT_EQ(a.status.watchdog_tripped, b.status.watchdog_tripped);
  EXPECT_EQ(a.status.damping_active, b.status.damping_active);
  EXPECT_EQ(a.status.command_rejected, b.status.command_rejected);
  EXPECT_EQ(a.status.limit_clamped, b.status.limit_clamped);
  EXPECT_EQ(a.status.rejected_commands, b.status.rejected_commands);
  EXPECT_EQ(a.status.late_commands, b.status.late_commands);
  EXPECT_EQ(a.status.clamped_commands, b.status.clamped_commands);
  EXPECT_EQ(a.status.watchdog_trips, b.status.watchdog_trips);
  EXPECT_EQ(a.num_joints, b.num_joints);
  EXPECT_TRUE(SameVector(a.imu.gyro_B, b.imu.gyro_B));
  EXPECT_TRUE(SameVector(a.imu.accel_B, b.imu.accel_B));
  EXPECT_TRUE(SameVector(a.joints.q, b.joints.q));
  EXPECT_TRUE(SameVector(a.joints.qd, b.joints.qd));
  EXPECT_TRUE(SameVector(a.joints.tau, b.joints.tau));
  EXPECT_EQ(a.vio.fresh, b.vio.fresh);
  EXPECT_TRUE(Same(a.vio.stamp, b.vio.stamp));
  EXPECT_TRUE(SameVector(a.vio.p_WB, b.vio.p_WB));
  EXPECT_TRUE(SameVector(a.vio.quat_WB, b.vio.quat_WB));
  EXPECT_TRUE(SameVector(a.vio.v_WB, b.vio.v_WB));
  EXPECT_EQ(a.orientation.valid, b.orientation.valid);
  EXPECT_TRUE(SameVector(a.orientation.quat_WB, b.orientation.quat_WB));
}

void ExpectSameCommand(const CommandMessage& a, const CommandMessage& b) {
  ExpectSameHeader(a.header, b.header);
  EXPECT_EQ(a.state_sequence, b.state_sequence);
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.num_joints, b.num_joints);
  EXPECT_TRUE(SameVector(a.command.tau_ff, b.command.tau_ff));
  EXPECT_TRUE(SameVector(a.command.q_des, b.command.q_des));
  EXPECT_TRUE(SameVector(a.command.qd_des, b.command.qd_des));
  EXPECT_TRUE(SameVector(a.command.kp, b.command.kp));
  EXPECT_TRUE(SameVector(a.command.kd, b.command.kd));
}

std::uint32_t ReadU32(const Buffer& b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 |
         static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}

double ReadF64(const Buffer& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(b[at + i]) << (8 * i);
  return std::bit_cast<double>(v);
}

// rewrites the CRC after a deliberate edit, so the later checks are reached
void Reseal(Buffer* b, std::size_t size) {
  const std::uint32_t crc = Crc32(std::span<const std::uint8_t>(b->data(), size - kCrcSize));
  for (int i = 0; i < 4; ++i) (*b)[size - kCrcSize + i] = static_cast<std::uint8_t>(crc >> (8 * i));
}

TEST(ProtocolTest, SizesAreTheDocumentedOnes) {
  EXPECT_EQ(kHeaderSize, 32u);
  EXPECT_EQ(kStatePayloadSize, 588u);
  EXPECT_EQ(kCommandPayloadSize, 648u);
  EXPECT_EQ(kStateMessageSize, 624u);
  EXPECT_EQ(kCommandMessageSize, 684u);
}

TEST(ProtocolTest, StateRoundTripIsBitIdentical) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    StateMessage in = RandomState(&rng);
    Buffer buffer{};
    ASSERT_EQ(Encode(in, buffer), kStateMessageSize);
    StateMessage out;
    ASSERT_EQ(Decode(std::span(buffer.data(), kStateMessageSize), &out), DecodeStatus::kOk);
    ExpectSameState(in, out);
  }
}

TEST(ProtocolTest, CommandRoundTripIsBitIdentical) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 200; ++trial) {
    CommandMessage in = RandomCommand(&rng);
    Buffer buffer{};
    ASSERT_EQ(Encode(in, buffer), kCommandMessageSize);
    CommandMessage out;
    ASSERT_EQ(Decode(std::span(buffer.data(), kCommandMessageSize), &out), DecodeStatus::kOk);
    ExpectSameCommand(in, out);
  }
}

TEST(ProtocolTest, NonFiniteValuesTravelUnchanged) {
  CommandMessage in;
  in.num_joints = 16;
  in.command.tau_ff[0] = std::numeric_limits<double>::quiet_NaN();
  in.command.tau_ff[1] = std::numeric_limits<double>::infinity();
  in.command.kp[2] = -std::numeric_limits<double>::infinity();
  in.command.q_des[3] = std::bit_cast<double>(std::uint64_t{0x7FF4000000000123u});  // signalling
  in.command.qd_des[4] = -0.0;
  in.command.kd[5] = std::numeric_limits<double>::denorm_min();
  Buffer buffer{};
  Encode(in, buffer);
  CommandMessage out;
  ASSERT_EQ(Decode(std::span(buffer.data(), kCommandMessageSize), &out), DecodeStatus::kOk);
  ExpectSameCommand(in, out);
  EXPECT_TRUE(std::signbit(out.command.qd_des[4]));
}

TEST(ProtocolTest, ByteLayoutIsLittleEndianAsDocumented) {
  StateMessage m;
  m.header.sequence = 0x01020304u;
  m.header.robot_time = 1.5;
  m.header.send_time = -2.25;
  m.robot_tick = 0x1122334455667788u;
  m.last_command_sequence = 0xA1B2C3D4u;
  m.num_joints = 10;
  m.vio.fresh = true;
  m.status.damping_active = true;
  m.status.limit_clamped = true;
  m.applied_mode = CommandMode::kDamping;
  m.status.rejected_commands = 7;
  m.imu.gyro_B = Vec3(0.1, 0.2, 0.3);
  m.joints.q[0] = 0.5;
  m.joints.tau[15] = -3.0;
  m.orientation.quat_WB = Vec4(0.9, 0.1, 0.2, 0.3);
  Buffer b{};
  Encode(m, b);
  // header
  EXPECT_EQ(b[0], 'H');
  EXPECT_EQ(b[1], 'E');
  EXPECT_EQ(b[2], 'C');
  EXPECT_EQ(b[3], 'T');
  EXPECT_EQ(b[4], kProtocolVersion);
  EXPECT_EQ(b[5], 0);
  EXPECT_EQ(b[6], 1);  // kState
  EXPECT_EQ(b[8], 0x04);
  EXPECT_EQ(b[9], 0x03);
  EXPECT_EQ(b[10], 0x02);
  EXPECT_EQ(b[11], 0x01);
  EXPECT_EQ(ReadU32(b, 12), kStatePayloadSize);
  EXPECT_EQ(ReadF64(b, 16), 1.5);
  EXPECT_EQ(ReadF64(b, 24), -2.25);
  // payload offsets of docs/hw_protocol.md (from the start of the datagram)
  EXPECT_EQ(b[32], 0x88);
  EXPECT_EQ(b[39], 0x11);
  EXPECT_EQ(ReadU32(b, 40), 0xA1B2C3D4u);
  EXPECT_EQ(b[44], 10);    // num_joints
  EXPECT_EQ(b[46], 0x01);  // flags: vio fresh
  EXPECT_EQ(b[48], 0x0A);  // status: damping active | limit clamped
  EXPECT_EQ(b[50], 1);     // applied mode: damping
  EXPECT_EQ(ReadU32(b, 52), 7u);
  EXPECT_EQ(ReadF64(b, 68), 0.1);
  EXPECT_EQ(ReadF64(b, 84), 0.3);
  EXPECT_EQ(ReadF64(b, 116), 0.5);                                // q[0]
  EXPECT_EQ(ReadF64(b, 116 + 8 * (32 + 15)), -3.0);               // tau[15]
  EXPECT_EQ(ReadF64(b, kStateMessageSize - kCrcSize - 32), 0.9);  // orientation w
  EXPECT_EQ(ReadU32(b, kStateMessageSize - kCrcSize),
            Crc32(std::span<const std::uint8_t>(b.data(), kStateMessageSize - kCrcSize)));
}

TEST(ProtocolTest, CommandByteLayout) {
  CommandMessage m;
  m.state_sequence = 0x0BADBEEFu;
  m.num_joints = 16;
  m.mode = CommandMode::kResetRequest;
  m.command.tau_ff[0] = 1.0;
  m.command.kd[15] = 2.0;
  Buffer b{};
  Encode(m, b);
  EXPECT_EQ(b[6], 2);  // kCommand
  EXPECT_EQ(ReadU32(b, 12), kCommandPayloadSize);
  EXPECT_EQ(ReadU32(b, 32), 0x0BADBEEFu);
  EXPECT_EQ(b[36], 16);
  EXPECT_EQ(b[38], 3);
  EXPECT_EQ(ReadF64(b, 40), 1.0);
  EXPECT_EQ(ReadF64(b, 40 + 8 * (4 * 16 + 15)), 2.0);
}

TEST(ProtocolTest, EachErrorKind) {
  std::mt19937 rng(3);
  const StateMessage state = RandomState(&rng);
  Buffer good{};
  Encode(state, good);
  const std::size_t n = kStateMessageSize;
  StateMessage out;
  const auto decode = [&](const Buffer& b, std::size_t size) {
    return Decode(std::span<const std::uint8_t>(b.data(), size), &out);
  };

  EXPECT_EQ(decode(good, 0), DecodeStatus::kShort);
  EXPECT_EQ(decode(good, kHeaderSize + kCrcSize - 1), DecodeStatus::kShort);
  // a truncated datagram: its last four bytes are not its CRC
  EXPECT_EQ(decode(good, n - 1), DecodeStatus::kBadCrc);
  Buffer b = good;
  b[100] ^= 0x40;
  EXPECT_EQ(decode(b, n), DecodeStatus::kBadCrc);
  b = good;
  b[n - 1] ^= 0x01;
  EXPECT_EQ(decode(b, n), DecodeStatus::kBadCrc);

  b = good;
  b[0] = 'X';
  Reseal(&b, n);
  EXPECT_EQ(decode(b, n), DecodeStatus::kBadMagic);
  b = good;
  b[4] = kProtocolVersion + 1;
  Reseal(&b, n);
  EXPECT_EQ(decode(b, n), DecodeStatus::kBadVersion);
  b = good;
  b[6] = 9;
  Reseal(&b, n);
  EXPECT_EQ(decode(b, n), DecodeStatus::kBadType);
  b = good;
  b[12] ^= 0x01;  // payload size field
  Reseal(&b, n);
  EXPECT_EQ(decode(b, n), DecodeStatus::kBadSize);
  // the right header with extra bytes appended
  b = good;
  Reseal(&b, n + 8);
  EXPECT_EQ(decode(b, n + 8), DecodeStatus::kBadSize);
  // fields out of range
  b = good;
  b[44] = kMaxJoints + 1;
  Reseal(&b, n);
  EXPECT_EQ(decode(b, n), DecodeStatus::kBadField);
  b = good;
  b[47] = 0x80;  // unknown flag bit
  Reseal(&b, n);
  EXPECT_EQ(decode(b, n), DecodeStatus::kBadField);
  b = good;
  b[50] = 4;  // mode
  Reseal(&b, n);
  EXPECT_EQ(decode(b, n), DecodeStatus::kBadField);

  // a valid command is the wrong type for a state decoder, and the other way round
  CommandMessage command = RandomCommand(&rng);
  Buffer c{};
  Encode(command, c);
  EXPECT_EQ(decode(c, kCommandMessageSize), DecodeStatus::kBadType);
  CommandMessage command_out;
  EXPECT_EQ(Decode(std::span<const std::uint8_t>(good.data(), n), &command_out),
            DecodeStatus::kBadType);
  c[38] = 7;  // command mode
  Reseal(&c, kCommandMessageSize);
  EXPECT_EQ(Decode(std::span<const std::uint8_t>(c.data(), kCommandMessageSize), &command_out),
            DecodeStatus::kBadField);
}

TEST(ProtocolTest, FailedDecodeLeavesOutputUntouched) {
  std::mt19937 rng(4);
  const StateMessage sent = RandomState(&rng);
  Buffer b{};
  Encode(sent, b);
  b[200] ^= 0xFF;
  StateMessage out = RandomState(&rng);
  const StateMessage before = out;
  EXPECT_EQ(Decode(std::span<const std::uint8_t>(b.data(), kStateMessageSize), &out),
            DecodeStatus::kBadCrc);
  ExpectSameState(out, before);
}

TEST(ProtocolTest, DecodeHeaderDispatchesOnType) {
  CommandMessage m;
  m.header.sequence = 42;
  m.header.robot_time = 3.0;
  Buffer b{};
  Encode(m, b);
  WireHeader h;
  ASSERT_EQ(DecodeHeader(std::span<const std::uint8_t>(b.data(), kCommandMessageSize), &h),
            DecodeStatus::kOk);
  EXPECT_EQ(h.type, static_cast<std::uint16_t>(MessageType::kCommand));
  EXPECT_EQ(h.payload_size, kCommandPayloadSize);
  EXPECT_EQ(h.header.sequence, 42u);
  EXPECT_EQ(h.header.robot_time, 3.0);
}

// random byte strings and mutated valid datagrams: every result is a status, and whatever
// decodes as kOk re-encodes to the same bytes (nothing is read outside the datagram)
TEST(ProtocolTest, FuzzRandomAndMutatedBuffers) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> byte(0, 255);
  std::array<int, kNumDecodeStatus> counts{};
  StateMessage state;
  CommandMessage command;
  for (int trial = 0; trial < 20000; ++trial) {
    const bool as_state = trial % 2 == 0;
    std::vector<std::uint8_t> data;
    const int kind = trial % 5;
    if (kind == 0) {
      // random length, random bytes
      data.resize(static_cast<std::size_t>(byte(rng)) * 3);
      for (std::uint8_t& x : data) x = static_cast<std::uint8_t>(byte(rng));
    } else {
      Buffer b{};
      const std::size_t size =
          as_state ? Encode(RandomState(&rng), b) : Encode(RandomCommand(&rng), b);
      data.assign(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(size));
      // flip 1..8 random bytes, maybe truncate or extend, maybe reseal the CRC
      const int flips = 1 + byte(rng) % 8;
      for (int f = 0; f < flips; ++f) {
        const std::size_t at = static_cast<std::size_t>(byte(rng) * 997) %
                               (kind == 4 ? kHeaderSize + 16 : data.size());
        data[at] ^= static_cast<std::uint8_t>(1 + byte(rng) % 255);
      }
      if (kind == 2) data.resize(static_cast<std::size_t>(byte(rng)) * data.size() / 255);
      if (kind == 3) data.resize(data.size() + 1 + static_cast<std::size_t>(byte(rng) % 9));
      if ((kind == 3 || kind == 4) && data.size() >= kCrcSize) {
        const std::uint32_t crc =
            Crc32(std::span<const std::uint8_t>(data).first(data.size() - kCrcSize));
        for (int i = 0; i < 4; ++i)
          data[data.size() - kCrcSize + i] = static_cast<std::uint8_t>(crc >> (8 * i));
      }
    }
    const DecodeStatus status = as_state ? Decode(data, &state) : Decode(data, &command);
    ++counts[static_cast<int>(status)];
    if (status == DecodeStatus::kOk) {
      Buffer again{};
      const std::size_t size = as_state ? Encode(state, again) : Encode(command, again);
      ASSERT_EQ(size, data.size());
      for (std::size_t i = 0; i < size; ++i) ASSERT_EQ(again[i], data[i]) << "byte " << i;
    }
  }
  // unsealed mutations are all caught by the CRC; the resealed ones reach the later checks
  EXPECT_GT(counts[static_cast<int>(DecodeStatus::kBadCrc)], 10000);
  EXPECT_GT(counts[static_cast<int>(DecodeStatus::kShort)], 0);
  EXPECT_GT(counts[static_cast<int>(DecodeStatus::kBadMagic)], 0);
  EXPECT_GT(counts[static_cast<int>(DecodeStatus::kBadSize)], 0);
  EXPECT_GT(counts[static_cast<int>(DecodeStatus::kBadField)], 0);
  EXPECT_GT(counts[static_cast<int>(DecodeStatus::kOk)], 0);
}

TEST(ProtocolTest, SensorsConversionRoundTrip) {
  std::mt19937 rng(6);
  robot::Sensors sensors;
  sensors.time = 12.345;
  sensors.num_joints = 16;
  FillRandom(&rng, &sensors.imu.gyro_B);
  FillRandom(&rng, &sensors.joints.q);
  FillRandom(&rng, &sensors.joints.qd);
  sensors.vio.fresh = true;
  sensors.vio.stamp = 12.335;
  FillRandom(&rng, &sensors.vio.p_WB);
  StateMessage m;
  SensorsToState(sensors, &m);
  EXPECT_EQ(m.header.robot_time, 12.345);
  Buffer b{};
  Encode(m, b);
  StateMessage decoded;
  ASSERT_EQ(Decode(std::span<const std::uint8_t>(b.data(), kStateMessageSize), &decoded),
            DecodeStatus::kOk);
  robot::Sensors back;
  StateToSensors(decoded, &back);
  EXPECT_EQ(back.time, sensors.time);
  EXPECT_EQ(back.num_joints, 16);
  EXPECT_TRUE(SameVector(back.imu.gyro_B, sensors.imu.gyro_B));
  EXPECT_TRUE(SameVector(back.joints.q, sensors.joints.q));
  EXPECT_TRUE(SameVector(back.joints.qd, sensors.joints.qd));
  EXPECT_TRUE(back.vio.fresh);
  EXPECT_EQ(back.vio.stamp, 12.335);
  EXPECT_TRUE(SameVector(back.vio.p_WB, sensors.vio.p_WB));
}

TEST(ProtocolTest, EncodeAndDecodeDoNotAllocate) {
  std::mt19937 rng(7);
  const StateMessage state = RandomState(&rng);
  const CommandMessage command = RandomCommand(&rng);
  Buffer b{};
  StateMessage state_out;
  CommandMessage command_out;
  test::AllocCounter counter;
  for (int i = 0; i < 100; ++i) {
    Encode(state, b);
    Decode(std::span<const std::uint8_t>(b.data(), kStateMessageSize), &state_out);
    Encode(command, b);
    Decode(std::span<const std::uint8_t>(b.data(), kCommandMessageSize), &command_out);
  }
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace hector::hw
