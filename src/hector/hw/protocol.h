// The hardware link's wire protocol, version 1 (issue 17 item 1, SPEC section 12; byte tables
// in docs/hw_protocol.md). Two fixed-size little-endian datagrams:
//   StateMessage   robot -> controller, once per robot tick (IMU, joints, VIO, status)
//   CommandMessage controller -> robot, once per control tick (per-joint tau_ff, q_des,
//                  qd_des, kp, kd and a mode)
// Each datagram is header (32 bytes) + payload + CRC-32 (IEEE 802.3, crc32.h) over header and
// payload. Fields are serialised byte by byte (never memcpy of a struct): integers
// little-endian, reals IEEE 754 binary64 (f64) little-endian, so the lockstep link is
// bit-identical to the in-process run, NaN and infinity included (the robot-side safety layer
// sees exactly what the controller sent).
//
// Every value is JOINT-side (rad, rad/s, N m, N m/rad, N m s/rad at the joint, in the joint
// order of robot/robot_interface.h); a motor board converts with the transmission mapping
// (hw/transmission.h). All 16 joint slots are always on the wire; slots at and above
// num_joints carry whatever the sender put there and receivers ignore them.
//
// Versioning: kProtocolVersion changes whenever a byte's meaning changes (layout, units,
// flags); a receiver decodes only its own version (kBadVersion otherwise). Message types are
// never reused.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "hector/common/types.h"
#include "hector/common/visit.h"
#include "hector/robot/robot_interface.h"

namespace hector::hw {

/// "HECT" on the wire (bytes 0x48 0x45 0x43 0x54), read as a little-endian u32.
inline constexpr std::uint32_t kProtocolMagic = 0x54434548u;
/// Protocol version written into and required in every header.
inline constexpr std::uint16_t kProtocolVersion = 1;

/// Header bytes: magic u32, version u16, type u16, sequence u32, payload size u32,
/// robot time f64, send time f64.
inline constexpr std::size_t kHeaderSize = 32;
/// The CRC-32 trailer.
inline constexpr std::size_t kCrcSize = 4;
/// State payload: tick u64, last command sequence u32, num_joints u16, flags u16, status
/// u16, applied mode u16, 4 counters u32, gyro 3, accel 3, q/qd/tau 3 x 16, VIO stamp 1,
/// p 3, quat 4, v 3, orientation quat 4 (f64).
inline constexpr std::size_t kStatePayloadSize =
    8 + 4 + 2 + 2 + 2 + 2 + 4 * 4 + 8 * (3 + 3 + 3 * kMaxJoints + 1 + 3 + 4 + 3 + 4);
/// Command payload: state sequence u32, num_joints u16, mode u16, tau_ff/q_des/qd_des/kp/kd
/// 5 x 16 f64.
inline constexpr std::size_t kCommandPayloadSize = 4 + 2 + 2 + 8 * 5 * kMaxJoints;
/// Whole datagrams.
inline constexpr std::size_t kStateMessageSize = kHeaderSize + kStatePayloadSize + kCrcSize;
inline constexpr std::size_t kCommandMessageSize = kHeaderSize + kCommandPayloadSize + kCrcSize;
inline constexpr std::size_t kMaxMessageSize =
    kStateMessageSize > kCommandMessageSize ? kStateMessageSize : kCommandMessageSize;
static_assert(kStateMessageSize == 624 && kCommandMessageSize == 684,
              "docs/hw_protocol.md gives these sizes; a change needs a new kProtocolVersion");

/// Message type field of the header (u16). Values are never reused.
enum class MessageType : std::uint16_t { kState = 1, kCommand = 2 };

/// What the controller asks the robot to do (u16 on the wire), and in the state message the
/// mode the robot applies (never kResetRequest there).
///   kNormal        apply tau = tau_ff + kp (q_des - q) + kd (qd_des - qd)
///   kDamping       ignore the command values, damp every joint (tau = -kd_damp qd)
///   kPassive       zero torque on every joint
///   kResetRequest  leave a latched damping state (the way back: damping -> passive); the
///                  robot answers by applying kPassive once its own checks pass
enum class CommandMode : std::uint16_t {
  kNormal = 0,
  kDamping = 1,
  kPassive = 2,
  kResetRequest = 3
};
inline constexpr EnumName<CommandMode> kCommandModeNames[] = {
    {CommandMode::kNormal, "normal"},
    {CommandMode::kDamping, "damping"},
    {CommandMode::kPassive, "passive"},
    {CommandMode::kResetRequest, "reset_request"}};
/// Name table of CommandMode (common/visit.h).
constexpr std::span<const EnumName<CommandMode>> EnumNames(CommandMode) {
  return kCommandModeNames;
}

/// The result of decoding a datagram. Checks run in this order: kShort (fewer bytes than a
/// header and a CRC), kBadCrc (the last 4 bytes are not the CRC-32 of the rest), kBadMagic,
/// kBadVersion, kBadType (not the type asked for, or unknown), kBadSize (payload size field
/// wrong for the type, or datagram length not header + payload + CRC), kBadField (num_joints
/// above 16, an unknown mode, unknown flag bits).
enum class DecodeStatus {
  kOk,
  kShort,
  kBadCrc,
  kBadMagic,
  kBadVersion,
  kBadType,
  kBadSize,
  kBadField
};
inline constexpr EnumName<DecodeStatus> kDecodeStatusNames[] = {
    {DecodeStatus::kOk, "ok"},
    {DecodeStatus::kShort, "short"},
    {DecodeStatus::kBadCrc, "bad_crc"},
    {DecodeStatus::kBadMagic, "bad_magic"},
    {DecodeStatus::kBadVersion, "bad_version"},
    {DecodeStatus::kBadType, "bad_type"},
    {DecodeStatus::kBadSize, "bad_size"},
    {DecodeStatus::kBadField, "bad_field"}};
/// Name table of DecodeStatus (common/visit.h).
constexpr std::span<const EnumName<DecodeStatus>> EnumNames(DecodeStatus) {
  return kDecodeStatusNames;
}
/// Number of DecodeStatus values (for per-kind counters indexed by the enum).
inline constexpr int kNumDecodeStatus = 8;

/// The per-message part of the header the sender fills in (magic, version, type and payload
/// size are written by the encoder).
struct MessageHeader {
  std::uint32_t sequence = 0;  // per sender and message type, +1 per datagram, wraps at 2^32
  double robot_time = 0.0;     // s, robot time the message refers to (state: the sensors'
                               // time; command: the time of the state it answers)
  double send_time = 0.0;      // s, sender's monotonic clock when sent (lockstep: robot time)
};

/// The whole header as decoded.
struct WireHeader {
  std::uint32_t magic = 0;
  std::uint16_t version = 0;
  std::uint16_t type = 0;  // MessageType as an integer (an unknown value stays visible)
  std::uint32_t payload_size = 0;
  MessageHeader header;
};

/// Robot-side status bits and counters of the state message.
struct RobotStatus {
  bool watchdog_tripped = false;        // no valid command within the watchdog time: damping
  bool damping_active = false;          // the robot damps the joints (watchdog, request or latch)
  bool command_rejected = false;        // the last command was rejected (non-finite, out of limits)
  bool limit_clamped = false;           // the last applied torque was clamped to the joint limits
  std::uint32_t rejected_commands = 0;  // since start: commands rejected by the robot's checks
  std::uint32_t late_commands = 0;      // since start: commands dropped as stale/old/duplicate
  std::uint32_t clamped_commands = 0;   // since start: commands whose torque was clamped
  std::uint32_t watchdog_trips = 0;     // since start: times the watchdog fired
};

/// Robot -> controller, once per robot tick. The sensor fields are those of robot::Sensors
/// (SensorsToState / StateToSensors convert; Sensors::time travels as header.robot_time).
struct StateMessage {
  MessageHeader header;
  std::uint64_t robot_tick = 0;                     // robot control ticks since start
  std::uint32_t last_command_sequence = 0;          // sequence of the last command applied
  CommandMode applied_mode = CommandMode::kNormal;  // what the robot applies now
  RobotStatus status;
  int num_joints = 0;  // 10 (biped) or 16 (humanoid); 0..16 on the wire
  robot::ImuReading imu;
  robot::JointReading joints;
  robot::VioReading vio;
  robot::OrientationReading orientation;
};

/// Controller -> robot, once per control tick. Joint-side values (see the file comment).
struct CommandMessage {
  MessageHeader header;
  std::uint32_t state_sequence = 0;  // sequence of the state message this command answers
  CommandMode mode = CommandMode::kNormal;
  int num_joints = 0;  // 0..16 on the wire
  robot::JointCommand command;
};

/// Writes `message` as a kStateMessageSize datagram into out[0, kStateMessageSize) and returns
/// kStateMessageSize. out must hold at least that many bytes (HECTOR_DEMAND), and num_joints
/// must be in [0, 16]. No allocation.
std::size_t Encode(const StateMessage& message, std::span<std::uint8_t> out);
/// Writes `message` as a kCommandMessageSize datagram; as above.
std::size_t Encode(const CommandMessage& message, std::span<std::uint8_t> out);

/// Decodes one datagram (exactly the received bytes) into *out. Any byte string is safe: the
/// result is a status, never undefined behaviour; *out is written only on kOk. No allocation.
DecodeStatus Decode(std::span<const std::uint8_t> datagram, StateMessage* out);
/// Decodes a command datagram; as above.
DecodeStatus Decode(std::span<const std::uint8_t> datagram, CommandMessage* out);
/// Checks length, CRC, magic and version and decodes the header only (any type), e.g. to
/// dispatch on header->type. *out is written only on kOk.
DecodeStatus DecodeHeader(std::span<const std::uint8_t> datagram, WireHeader* out);

/// Copies robot sensors into a state message (time into header.robot_time); the other fields
/// of *message are left as they are.
void SensorsToState(const robot::Sensors& sensors, StateMessage* message);
/// Copies the sensor fields of a state message into *sensors (header.robot_time into time).
void StateToSensors(const StateMessage& message, robot::Sensors* sensors);

}  // namespace hector::hw
