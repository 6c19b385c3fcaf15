// IMU spike gate (issue #17's sensor faults; SPEC section 9): a gyro or accelerometer sample
// that jumps further from the last accepted one than the trunk can physically change in one
// tick is an outlier (an electrical spike, a corrupted word), not motion. The gate replaces
// it with the last accepted sample, for at most max_hold_s; a jump that persists longer is
// real (a new contact, an impact that lasts) and is accepted from then on. On the 16 kg trunk
// a sustained change of 5 rad/s within 1 ms needs about 2500 N m, beyond what the legs can
// apply; foot impacts move the accelerometer by tens of m/s^2 within a tick, so its limit
// stays above them (measured: docs/estimator.md).
#pragma once

#include "hector/common/types.h"
#include "hector/common/visit.h"

namespace hector::estimation {

/// IMU spike gate parameters (config/estimator.yaml, key "imu_gate").
struct ImuGateConfig {
  bool enabled = true;
  double gyro_jump = 5.0;     // rad/s, largest change per sample of any gyro axis
  double accel_jump = 80.0;   // m/s^2, largest change per sample of any accelerometer axis
  double max_hold_s = 0.008;  // s, longest replacement before a jump is accepted as real

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("enabled", &enabled, "replace IMU samples that jump like spikes");
    a->Visit("gyro_jump", &gyro_jump, "largest gyro change per sample [rad/s]", Range{0, 1e4});
    a->Visit("accel_jump", &accel_jump, "largest accelerometer change per sample [m/s^2]",
             Range{0, 1e5});
    a->Visit("max_hold_s", &max_hold_s, "longest replacement of an outlier [s]", Range{0, 1});
  }
};

/// The gate's state: the last accepted samples and how long a jump has been held.
class ImuGate {
 public:
  explicit ImuGate(const ImuGateConfig& config = {}) : config_(config) {}
  void set_config(const ImuGateConfig& config) { config_ = config; }
  /// Forgets the history: the next sample is accepted as it is.
  void Reset() { have_ = false; gyro_held_s_ = accel_held_s_ = 0.0; }
  /// Filters one sample taken dt [s] after the previous one; returns whether the gyro /
  /// accelerometer sample was replaced. No heap.
  void Filter(double dt, Vec3* gyro_B, Vec3* accel_B);
  bool gyro_replaced() const { return gyro_replaced_; }
  bool accel_replaced() const { return accel_replaced_; }
  /// Samples replaced since construction.
  long long replaced() const { return replaced_; }

 private:
  ImuGateConfig config_;
  bool have_ = false;
  Vec3 gyro_ = Vec3::Zero(), accel_ = Vec3::Zero();  // last accepted
  double gyro_held_s_ = 0.0, accel_held_s_ = 0.0;
  bool gyro_replaced_ = false, accel_replaced_ = false;
  long long replaced_ = 0;
};

}  // namespace hector::estimation
