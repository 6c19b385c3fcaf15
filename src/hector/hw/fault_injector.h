// Fault injection for the hardware link (issue 17 item 4). Two parts:
//  - FaultInjector sits on one direction of the link and acts on datagrams: random loss,
//    burst loss, delay with jitter, reordering, duplication, byte corruption and outages
//    (scheduled in the config or triggered by the caller), each counted.
//  - SensorFaultInjector edits decoded messages: IMU spike, stuck encoder, joint velocity
//    glitch on a StateMessage, and one joint's torque lost (on a CommandMessage or on the
//    torque the robot applies).
// Both are seeded or deterministic: the same config, seed and call sequence give the same
// faults. Times (`now`, `t`, delays, durations) are in the caller's unit, seconds of one clock
// (lockstep: tick x control period, which keeps runs deterministic). No allocation after
// construction.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include "hector/common/types.h"
#include "hector/common/visit.h"
#include "hector/hw/protocol.h"

namespace hector::hw {

/// A link outage: every datagram offered in [t, t + duration) is dropped.
struct OutageWindow {
  double t = 0.0;         // s, start
  double duration = 0.0;  // s

  template <typename Archive>
  void Visit(Archive* a) {
    a->VisitRequired("t", &t, "start of the outage [s]", Range{0, 1e9});
    a->VisitRequired("duration", &duration, "length of the outage [s]", Range{0, 1e9});
  }
};

/// Datagram faults of one link direction. Probabilities are per datagram; all zero (the
/// default) passes every datagram through unchanged and undelayed.
struct LinkFaultConfig {
  int seed = 1;                        // RNG seed
  double loss_probability = 0.0;       // independent random loss
  double burst_probability = 0.0;      // probability that a datagram starts a loss burst
  int burst_length = 10;               // datagrams lost in a burst (the starting one included)
  double delay = 0.0;                  // s, added to every datagram
  double jitter = 0.0;                 // s, uniform in [0, jitter] on top (may reorder)
  double reorder_probability = 0.0;    // probability that a datagram is held back reorder_delay
  double reorder_delay = 0.0015;       // s, extra delay of a reordered datagram (> the period)
  double duplicate_probability = 0.0;  // probability that a datagram is sent twice
  double corrupt_probability = 0.0;    // probability that a datagram has bytes changed
  int corrupt_bytes = 1;               // bytes changed in a corrupted datagram
  std::vector<OutageWindow> outages;   // scheduled outages
  int max_held = 256;                  // datagrams in flight (delayed); more are dropped

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("seed", &seed, "RNG seed of this injector");
    a->Visit("loss_probability", &loss_probability, "random loss per datagram", Range{0, 1});
    a->Visit("burst_probability", &burst_probability, "probability a datagram starts a burst",
             Range{0, 1});
    a->Visit("burst_length", &burst_length, "datagrams lost per burst", Range{1, 1e6});
    a->Visit("delay", &delay, "delay of every datagram [s]", Range{0, 10});
    a->Visit("jitter", &jitter, "extra uniform delay in [0, jitter] [s]", Range{0, 10});
    a->Visit("reorder_probability", &reorder_probability,
             "probability a datagram is held back reorder_delay", Range{0, 1});
    a->Visit("reorder_delay", &reorder_delay, "extra delay of a reordered datagram [s]",
             Range{0, 10});
    a->Visit("duplicate_probability", &duplicate_probability,
             "probability a datagram is sent twice", Range{0, 1});
    a->Visit("corrupt_probability", &corrupt_probability,
             "probability a datagram has bytes changed", Range{0, 1});
    a->Visit("corrupt_bytes", &corrupt_bytes, "bytes changed per corrupted datagram", Range{1, 64});
    a->Visit("outages", &outages, "scheduled outages [{t, duration}] [s]");
    a->Visit("max_held", &max_held, "datagrams held in flight at most", Range{1, 65536});
  }
};

/// Magnitudes of the sensor and actuator faults (defaults of the Start* calls that take none).
struct SensorFaultConfig {
  double imu_spike_gyro = 20.0;    // rad/s, added to every gyro axis during a spike
  double imu_spike_accel = 100.0;  // m/s^2, added to every accelerometer axis during a spike
  double velocity_glitch = 50.0;   // rad/s, added to the joint velocity during a glitch

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("imu_spike_gyro", &imu_spike_gyro, "gyro offset of an IMU spike [rad/s]");
    a->Visit("imu_spike_accel", &imu_spike_accel, "accelerometer offset of a spike [m/s^2]");
    a->Visit("velocity_glitch", &velocity_glitch, "joint velocity offset of a glitch [rad/s]");
  }
};

/// Faults of both link directions and of the sensors (YAML section, e.g. `faults:`).
struct FaultConfig {
  LinkFaultConfig state_link;    // robot -> controller datagrams
  LinkFaultConfig command_link;  // controller -> robot datagrams
  SensorFaultConfig sensors;

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("state_link", &state_link, "faults of the state datagrams (robot -> controller)");
    a->Visit("command_link", &command_link,
             "faults of the command datagrams (controller -> robot)");
    a->Visit("sensors", &sensors, "sensor and actuator fault magnitudes");
  }
};

/// Counters of a FaultInjector, by what happened to the datagrams offered.
struct FaultCounts {
  std::uint64_t offered = 0;   // Push() calls
  std::uint64_t released = 0;  // datagrams handed out by Pop() (duplicates included)
  std::uint64_t dropped_random = 0;
  std::uint64_t dropped_burst = 0;
  std::uint64_t dropped_outage = 0;
  std::uint64_t dropped_overflow = 0;  // more than max_held in flight
  std::uint64_t delayed = 0;           // held for a positive delay
  std::uint64_t reordered = 0;         // held back reorder_delay
  std::uint64_t duplicated = 0;
  std::uint64_t corrupted = 0;
  std::uint64_t bursts = 0;   // bursts started
  std::uint64_t outages = 0;  // outages started (scheduled windows count when first hit)
};

/// Datagram faults of one link direction: Push() each datagram offered for sending (or just
/// received), Pop() the ones due. A datagram without faults is due at once.
class FaultInjector {
 public:
  /// Largest datagram handled (longer ones are cut to this length).
  static constexpr std::size_t kMaxDatagram = kMaxMessageSize + 1;

  explicit FaultInjector(const LinkFaultConfig& config);

  /// Offers one datagram at time now: it is dropped, or held (possibly corrupted,
  /// duplicated) until its due time.
  void Push(std::span<const std::uint8_t> datagram, double now);
  /// Moves the next datagram due at `now` (earliest due first, then offer order) into out and
  /// returns its size; 0 when none is due. out must hold kMaxDatagram bytes.
  std::size_t Pop(double now, std::span<std::uint8_t> out);
  /// Datagrams held (delayed, not yet popped).
  int held() const { return held_; }

  /// One-shot faults, on top of the configured rates.
  /// Drops every datagram offered in [t, t + duration) (replaces an earlier triggered one).
  void StartOutage(double t, double duration);
  /// Drops the next `count` datagrams offered (a loss burst).
  void DropNext(int count);
  /// Corrupts the next `count` datagrams offered.
  void CorruptNext(int count);
  /// Duplicates the next `count` datagrams offered.
  void DuplicateNext(int count);
  /// Holds the next datagram back by reorder_delay, so later ones overtake it.
  void ReorderNext(int count);
  /// Delays the next `count` datagrams by `delay` seconds (on top of the configured delay).
  void DelayNext(int count, double delay);

  /// True if a datagram offered at `now` would be dropped by an outage.
  bool InOutage(double now) const;
  const FaultCounts& counts() const { return counts_; }
  const LinkFaultConfig& config() const { return config_; }

 private:
  struct Slot {
    bool used = false;
    double due = 0.0;
    std::uint64_t order = 0;
    std::size_t size = 0;
    std::vector<std::uint8_t> bytes;  // kMaxDatagram, allocated at construction
  };
  bool Chance(double p);
  void Hold(std::span<const std::uint8_t> datagram, double due, bool corrupt);

  LinkFaultConfig config_;
  std::mt19937_64 rng_;
  std::vector<Slot> slots_;
  int held_ = 0;
  std::uint64_t next_order_ = 0;
  FaultCounts counts_;
  int burst_left_ = 0;
  int corrupt_next_ = 0;
  int duplicate_next_ = 0;
  int reorder_next_ = 0;
  int delay_next_ = 0;
  double delay_next_amount_ = 0.0;
  // the triggered outage [start, end) (a new one replaces it)
  double outage_start_ = 0.0;
  double outage_end_ = -std::numeric_limits<double>::infinity();
  std::vector<bool> window_started_;  // per scheduled outage: counted once
};

/// Which sensor or actuator fault.
enum class SensorFaultKind { kImuSpike, kStuckEncoder, kVelocityGlitch, kTorqueLoss };
inline constexpr EnumName<SensorFaultKind> kSensorFaultKindNames[] = {
    {SensorFaultKind::kImuSpike, "imu_spike"},
    {SensorFaultKind::kStuckEncoder, "stuck_encoder"},
    {SensorFaultKind::kVelocityGlitch, "velocity_glitch"},
    {SensorFaultKind::kTorqueLoss, "torque_loss"}};
/// Name table of SensorFaultKind (common/visit.h).
constexpr std::span<const EnumName<SensorFaultKind>> EnumNames(SensorFaultKind) {
  return kSensorFaultKindNames;
}
inline constexpr int kNumSensorFaultKinds = 4;

/// Sensor faults on state messages and an actuator fault on commands or applied torques.
/// Each Start* schedules a fault over [t, t + duration); Apply* edits what passes during it.
class SensorFaultInjector {
 public:
  explicit SensorFaultInjector(const SensorFaultConfig& config = {}) : config_(config) {}

  /// IMU spike: gyro_B and accel_B get these offsets (rad/s, m/s^2, body frame).
  void StartImuSpike(double t, double duration, const Vec3& gyro_offset_B,
                     const Vec3& accel_offset_B);
  /// IMU spike with the configured magnitudes on every axis.
  void StartImuSpike(double t, double duration);
  /// Stuck encoder: joint's q (and its finite-difference qd = 0) hold the value seen at the
  /// first message of the fault.
  void StartStuckEncoder(int joint, double t, double duration);
  /// Velocity glitch: joint's qd gets qd_offset (rad/s) added.
  void StartVelocityGlitch(int joint, double t, double duration, double qd_offset);
  /// Velocity glitch of the configured magnitude.
  void StartVelocityGlitch(int joint, double t, double duration);
  /// Actuator fault: joint's torque is lost (zero torque at that joint).
  void StartTorqueLoss(int joint, double t, double duration);

  /// Applies the sensor faults active at `now` to a state message (the robot's outgoing
  /// state, or the controller's received one).
  void Apply(double now, StateMessage* state);
  /// Applies the actuator fault to a command: tau_ff, kp and kd of the joint set to 0 (in
  /// damping the robot's own damping still acts: use ApplyToTorque for the torque itself).
  void Apply(double now, CommandMessage* command);
  /// Applies the actuator fault to the joint torques the robot is about to apply (N m).
  void ApplyToTorque(double now, JointVector* tau);

  /// True if a fault of `kind` is active at `now` (any joint).
  bool Active(SensorFaultKind kind, double now) const;
  /// Faults started, by kind.
  std::uint64_t started(SensorFaultKind kind) const { return started_[static_cast<int>(kind)]; }
  /// Messages (or torque vectors) edited, by kind.
  std::uint64_t applied(SensorFaultKind kind) const { return applied_[static_cast<int>(kind)]; }
  const SensorFaultConfig& config() const { return config_; }

 private:
  struct Window {
    double start = 0.0;
    double end = -std::numeric_limits<double>::infinity();
    bool Contains(double now) const { return now >= start && now < end; }
  };
  SensorFaultConfig config_;
  Window imu_;
  Vec3 gyro_offset_B_ = Vec3::Zero();
  Vec3 accel_offset_B_ = Vec3::Zero();
  std::array<Window, kMaxJoints> stuck_{};
  std::array<bool, kMaxJoints> stuck_captured_{};
  JointVector stuck_q_ = JointVector::Zero();
  std::array<Window, kMaxJoints> glitch_{};
  JointVector glitch_offset_ = JointVector::Zero();
  std::array<Window, kMaxJoints> torque_loss_{};
  std::array<std::uint64_t, kNumSensorFaultKinds> started_{};
  std::array<std::uint64_t, kNumSensorFaultKinds> applied_{};
};

}  // namespace hector::hw
