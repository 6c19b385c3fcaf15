#include "hector/hw/protocol.h"

#include <bit>

#include "hector/common/error.h"
#include "hector/hw/crc32.h"

namespace hector::hw {
namespace {

// state flags (u16)
constexpr std::uint16_t kFlagVioFresh = 1u << 0;
constexpr std::uint16_t kFlagOrientationValid = 1u << 1;
constexpr std::uint16_t kKnownFlags = kFlagVioFresh | kFlagOrientationValid;
// robot status bits (u16)
constexpr std::uint16_t kStatusWatchdogTripped = 1u << 0;
constexpr std::uint16_t kStatusDampingActive = 1u << 1;
constexpr std::uint16_t kStatusCommandRejected = 1u << 2;
constexpr std::uint16_t kStatusLimitClamped = 1u << 3;
constexpr std::uint16_t kKnownStatus =
    kStatusWatchdogTripped | kStatusDampingActive | kStatusCommandRejected | kStatusLimitClamped;
constexpr std::uint16_t kMaxMode = static_cast<std::uint16_t>(CommandMode::kResetRequest);

// little-endian writer over a buffer whose size the caller checked
class Writer {
 public:
  explicit Writer(std::uint8_t* data) : data_(data) {}
  void U16(std::uint16_t v) { Unsigned(v, 2); }
  void U32(std::uint32_t v) { Unsigned(v, 4); }
  void U64(std::uint64_t v) { Unsigned(v, 8); }
  void F64(double v) { U64(std::bit_cast<std::uint64_t>(v)); }
  template <typename Vector>
  void F64s(const Vector& v, int n) {
    for (int i = 0; i < n; ++i) F64(v[i]);
  }
  std::size_t offset() const { return offset_; }

 private:
  void Unsigned(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) data_[offset_++] = static_cast<std::uint8_t>(v >> (8 * i));
  }
  std::uint8_t* data_;
  std::size_t offset_ = 0;
};

// little-endian reader over a buffer whose length the caller checked
class Reader {
 public:
  explicit Reader(const std::uint8_t* data) : data_(data) {}
  std::uint16_t U16() { return static_cast<std::uint16_t>(Unsigned(2)); }
  std::uint32_t U32() { return static_cast<std::uint32_t>(Unsigned(4)); }
  std::uint64_t U64() { return Unsigned(8); }
  double F64() { return std::bit_cast<double>(U64()); }
  template <typename Vector>
  void F64s(Vector* v, int n) {
    for (int i = 0; i < n; ++i) (*v)[i] = F64();
  }
  void Skip(std::size_t bytes) { offset_ += bytes; }
  std::size_t offset() const { return offset_; }

 private:
  std::uint64_t Unsigned(int bytes) {
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(data_[offset_++]) << (8 * i);
    return v;
  }
  const std::uint8_t* data_;
  std::size_t offset_ = 0;
};

void WriteHeader(MessageType type, std::uint32_t payload_size, const MessageHeader& header,
                 Writer* w) {
  w->U32(kProtocolMagic);
  w->U16(kProtocolVersion);
  w->U16(static_cast<std::uint16_t>(type));
  w->U32(header.sequence);
  w->U32(payload_size);
  w->F64(header.robot_time);
  w->F64(header.send_time);
}

// appends the CRC of out[0, body) at out[body, body + 4)
void WriteCrc(std::span<std::uint8_t> out, std::size_t body) {
  Writer w(out.data() + body);
  w.U32(Crc32(out.first(body)));
}

std::uint16_t JointCount(int num_joints) {
  HECTOR_DEMAND(num_joints >= 0 && num_joints <= kMaxJoints);
  return static_cast<std::uint16_t>(num_joints);
}

// the checks shared by every type: length, CRC, magic, version, header fields
DecodeStatus CheckAndReadHeader(std::span<const std::uint8_t> datagram, WireHeader* out) {
  if (datagram.size() < kHeaderSize + kCrcSize) return DecodeStatus::kShort;
  const std::size_t body = datagram.size() - kCrcSize;
  Reader crc_reader(datagram.data() + body);
  if (crc_reader.U32() != Crc32(datagram.first(body))) return DecodeStatus::kBadCrc;
  Reader r(datagram.data());
  WireHeader h;
  h.magic = r.U32();
  if (h.magic != kProtocolMagic) return DecodeStatus::kBadMagic;
  h.version = r.U16();
  if (h.version != kProtocolVersion) return DecodeStatus::kBadVersion;
  h.type = r.U16();
  h.header.sequence = r.U32();
  h.payload_size = r.U32();
  h.header.robot_time = r.F64();
  h.header.send_time = r.F64();
  *out = h;
  return DecodeStatus::kOk;
}

// the header checks of one expected type and payload size
DecodeStatus CheckTyped(std::span<const std::uint8_t> datagram, MessageType type,
                        std::size_t payload_size, WireHeader* header) {
  const DecodeStatus status = CheckAndReadHeader(datagram, header);
  if (status != DecodeStatus::kOk) return status;
  if (header->type != static_cast<std::uint16_t>(type)) return DecodeStatus::kBadType;
  if (header->payload_size != payload_size ||
      datagram.size() != kHeaderSize + payload_size + kCrcSize) {
    return DecodeStatus::kBadSize;
  }
  return DecodeStatus::kOk;
}

}  // namespace

std::size_t Encode(const StateMessage& m, std::span<std::uint8_t> out) {
  HECTOR_DEMAND(out.size() >= kStateMessageSize);
  Writer w(out.data());
  WriteHeader(MessageType::kState, kStatePayloadSize, m.header, &w);
  std::uint16_t flags = 0;
  if (m.vio.fresh) flags |= kFlagVioFresh;
  if (m.orientation.valid) flags |= kFlagOrientationValid;
  std::uint16_t status = 0;
  if (m.status.watchdog_tripped) status |= kStatusWatchdogTripped;
  if (m.status.damping_active) status |= kStatusDampingActive;
  if (m.status.command_rejected) status |= kStatusCommandRejected;
  if (m.status.limit_clamped) status |= kStatusLimitClamped;
  w.U64(m.robot_tick);
  w.U32(m.last_command_sequence);
  w.U16(JointCount(m.num_joints));
  w.U16(flags);
  w.U16(status);
  w.U16(static_cast<std::uint16_t>(m.applied_mode));
  w.U32(m.status.rejected_commands);
  w.U32(m.status.late_commands);
  w.U32(m.status.clamped_commands);
  w.U32(m.status.watchdog_trips);
  w.F64s(m.imu.gyro_B, 3);
  w.F64s(m.imu.accel_B, 3);
  w.F64s(m.joints.q, kMaxJoints);
  w.F64s(m.joints.qd, kMaxJoints);
  w.F64s(m.joints.tau, kMaxJoints);
  w.F64(m.vio.stamp);
  w.F64s(m.vio.p_WB, 3);
  w.F64s(m.vio.quat_WB, 4);
  w.F64s(m.vio.v_WB, 3);
  w.F64s(m.orientation.quat_WB, 4);
  HECTOR_DEMAND(w.offset() == kHeaderSize + kStatePayloadSize);
  WriteCrc(out, w.offset());
  return kStateMessageSize;
}

std::size_t Encode(const CommandMessage& m, std::span<std::uint8_t> out) {
  HECTOR_DEMAND(out.size() >= kCommandMessageSize);
  Writer w(out.data());
  WriteHeader(MessageType::kCommand, kCommandPayloadSize, m.header, &w);
  w.U32(m.state_sequence);
  w.U16(JointCount(m.num_joints));
  w.U16(static_cast<std::uint16_t>(m.mode));
  w.F64s(m.command.tau_ff, kMaxJoints);
  w.F64s(m.command.q_des, kMaxJoints);
  w.F64s(m.command.qd_des, kMaxJoints);
  w.F64s(m.command.kp, kMaxJoints);
  w.F64s(m.command.kd, kMaxJoints);
  HECTOR_DEMAND(w.offset() == kHeaderSize + kCommandPayloadSize);
  WriteCrc(out, w.offset());
  return kCommandMessageSize;
}

DecodeStatus DecodeHeader(std::span<const std::uint8_t> datagram, WireHeader* out) {
  return CheckAndReadHeader(datagram, out);
}

DecodeStatus Decode(std::span<const std::uint8_t> datagram, StateMessage* out) {
  WireHeader header;
  DecodeStatus status = CheckTyped(datagram, MessageType::kState, kStatePayloadSize, &header);
  if (status != DecodeStatus::kOk) return status;
  // range checks of the integer fields before anything is written to *out
  Reader check(datagram.data() + kHeaderSize + 12);
  const std::uint16_t num_joints = check.U16();
  const std::uint16_t flags = check.U16();
  const std::uint16_t status_bits = check.U16();
  const std::uint16_t mode = check.U16();
  if (num_joints > kMaxJoints || (flags & ~kKnownFlags) != 0 ||
      (status_bits & ~kKnownStatus) != 0 || mode > kMaxMode) {
    return DecodeStatus::kBadField;
  }
  Reader r(datagram.data() + kHeaderSize);
  StateMessage& m = *out;
  m.header = header.header;
  m.robot_tick = r.U64();
  m.last_command_sequence = r.U32();
  r.Skip(8);  // num_joints, flags, status, mode: read above
  m.num_joints = num_joints;
  m.vio.fresh = (flags & kFlagVioFresh) != 0;
  m.orientation.valid = (flags & kFlagOrientationValid) != 0;
  m.status.watchdog_tripped = (status_bits & kStatusWatchdogTripped) != 0;
  m.status.damping_active = (status_bits & kStatusDampingActive) != 0;
  m.status.command_rejected = (status_bits & kStatusCommandRejected) != 0;
  m.status.limit_clamped = (status_bits & kStatusLimitClamped) != 0;
  m.applied_mode = static_cast<CommandMode>(mode);
  m.status.rejected_commands = r.U32();
  m.status.late_commands = r.U32();
  m.status.clamped_commands = r.U32();
  m.status.watchdog_trips = r.U32();
  r.F64s(&m.imu.gyro_B, 3);
  r.F64s(&m.imu.accel_B, 3);
  r.F64s(&m.joints.q, kMaxJoints);
  r.F64s(&m.joints.qd, kMaxJoints);
  r.F64s(&m.joints.tau, kMaxJoints);
  m.vio.stamp = r.F64();
  r.F64s(&m.vio.p_WB, 3);
  r.F64s(&m.vio.quat_WB, 4);
  r.F64s(&m.vio.v_WB, 3);
  r.F64s(&m.orientation.quat_WB, 4);
  HECTOR_DEMAND(r.offset() == kStatePayloadSize);
  return DecodeStatus::kOk;
}

DecodeStatus Decode(std::span<const std::uint8_t> datagram, CommandMessage* out) {
  WireHeader header;
  DecodeStatus status = CheckTyped(datagram, MessageType::kCommand, kCommandPayloadSize, &header);
  if (status != DecodeStatus::kOk) return status;
  Reader r(datagram.data() + kHeaderSize);
  const std::uint32_t state_sequence = r.U32();
  const std::uint16_t num_joints = r.U16();
  const std::uint16_t mode = r.U16();
  if (num_joints > kMaxJoints || mode > kMaxMode) return DecodeStatus::kBadField;
  CommandMessage& m = *out;
  m.header = header.header;
  m.state_sequence = state_sequence;
  m.num_joints = num_joints;
  m.mode = static_cast<CommandMode>(mode);
  r.F64s(&m.command.tau_ff, kMaxJoints);
  r.F64s(&m.command.q_des, kMaxJoints);
  r.F64s(&m.command.qd_des, kMaxJoints);
  r.F64s(&m.command.kp, kMaxJoints);
  r.F64s(&m.command.kd, kMaxJoints);
  HECTOR_DEMAND(r.offset() == kCommandPayloadSize);
  return DecodeStatus::kOk;
}

void SensorsToState(const robot::Sensors& sensors, StateMessage* message) {
  message->header.robot_time = sensors.time;
  message->num_joints = sensors.num_joints;
  message->imu = sensors.imu;
  message->joints = sensors.joints;
  message->vio = sensors.vio;
  message->orientation = sensors.orientation;
}

void StateToSensors(const StateMessage& message, robot::Sensors* sensors) {
  sensors->time = message.header.robot_time;
  sensors->num_joints = message.num_joints;
  sensors->imu = message.imu;
  sensors->joints = message.joints;
  sensors->vio = message.vio;
  sensors->orientation = message.orientation;
}

}  // namespace hector::hw
