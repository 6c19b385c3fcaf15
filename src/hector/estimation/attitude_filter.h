// Trunk attitude from the 6-axis IMU (SPEC section 9, issue #13 item 2): a Mahony-type
// complementary filter with gyro bias estimation.
//
// Why this filter and not an error-state Kalman filter: the attitude is only an input to the
// linear position/velocity Kalman filter (state_estimator.h), as in the MIT Cheetah estimator
// (Bledt 2018), so it needs no covariance; a complementary filter costs a few dozen flops per
// tick, has four gains with a physical meaning (tilt and yaw time constants, bias integral
// gains), and is well known to be robust to the impacts of walking when the gravity correction
// is down-weighted as |accel| departs from g. An error-state filter would add a 6x6 (or 9x9)
// covariance without changing what is observable: roll and pitch from gravity, yaw only from
// VIO.
//
// What it does each tick (frames: W world, z up; B trunk):
//  - integrates the bias-corrected gyro: q_WB <- q_WB * exp((w_B - b_B + k_p e_B) dt / 2);
//  - tilt correction: e_B = g_B_meas x g_B_est, where g_B_meas is the normalized specific force
//    (optionally with the trunk's linear acceleration removed) and g_B_est = R_WB^T e_z; weight
//    1 at |f| = g, falling linearly to 0 at ||f| - g| = accel_gate; the gyro bias integrates
//    -k_i e_B (roll/pitch axes only: gravity says nothing about rotation about itself);
//  - zero-rate update: while the robot stands still (flagged by the caller from the legs) the
//    gyro reads its bias: b_B <- b_B + zaru_gain dt (gyro_B - b_B), all three axes;
//  - yaw from VIO: a VIO orientation refers to its stamp (10-50 ms old); its yaw is compared
//    with the filter's yaw at that stamp from a short history (each entry keeps the yaw
//    corrections applied since, so a correction is never counted twice) and a fraction of the
//    error is applied now, rotating about W z; the gyro bias along the body's image of W z
//    integrates the same error.
#pragma once

#include <vector>

#include "hector/common/types.h"
#include "hector/common/visit.h"

namespace hector::estimation {

/// Gains of the attitude filter (config/estimator.yaml, key `estimator.attitude`).
struct AttitudeConfig {
  double tilt_gain = 1.0;            // rad/s per unit error (k_p): tilt time constant ~1/k_p s
  double tilt_bias_gain = 0.05;      // rad/s^2 per unit error (k_i): roll/pitch gyro bias
  double accel_gate = 2.0;           // m/s^2: gravity weight falls to 0 at ||f| - g| = gate
  double vio_yaw_gain = 0.02;        // fraction of the VIO yaw error applied per sample
  double vio_yaw_bias_gain = 0.002;  // rad/s of yaw-axis gyro bias per rad of error per sample
  double zaru_gain = 2.0;            // 1/s, gyro bias convergence while standing still
  double history_s = 0.1;            // s, yaw history (longest VIO latency it can fuse)

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("tilt_gain", &tilt_gain, "roll/pitch correction gain from gravity [rad/s]",
             Range{0, 100});
    a->Visit("tilt_bias_gain", &tilt_bias_gain, "gyro bias integral gain from gravity [rad/s^2]",
             Range{0, 100});
    a->Visit("accel_gate", &accel_gate,
             "gravity correction off when ||accel| - g| exceeds this [m/s^2]", Range{1e-3, 100});
    a->Visit("vio_yaw_gain", &vio_yaw_gain, "fraction of the VIO yaw error applied per sample",
             Range{0, 1});
    a->Visit("vio_yaw_bias_gain", &vio_yaw_bias_gain,
             "yaw gyro bias correction per rad of VIO yaw error per sample [rad/s/rad]",
             Range{0, 1});
    a->Visit("zaru_gain", &zaru_gain, "gyro bias gain while standing still [1/s]",
             Range{0, 1000});
    a->Visit("history_s", &history_s, "yaw history length: longest fusable VIO latency [s]",
             Range{1e-3, 2});
  }
};

/// Complementary attitude filter with gyro bias (see the file comment). Setup() allocates the
/// yaw history; Reset() and the updates do not allocate.
class AttitudeFilter {
 public:
  /// Sizes the yaw history for the control period `dt` [s] (allocates).
  void Setup(const AttitudeConfig& config, double dt);
  /// Starts at orientation R_WB at `time` [s] with gyro bias `gyro_bias_B` [rad/s].
  void Reset(double time, const Mat3& R_WB, const Vec3& gyro_bias_B = Vec3::Zero());
  /// One IMU tick at `time` [s]: `gyro_B` raw rate [rad/s]; `gravity_ref_B` the specific force
  /// [m/s^2] to align with W up (raw accel, or accel minus the trunk's linear acceleration in
  /// B); `stationary` enables the zero-rate bias update.
  void Update(double time, const Vec3& gyro_B, const Vec3& gravity_ref_B, bool stationary);
  /// Fuses the yaw of a VIO orientation R_WB_vio measured at `stamp` [s] (<= the last Update
  /// time). Returns false (and changes nothing) when the stamp is older than the history.
  bool FuseYaw(double stamp, const Mat3& R_WB_vio);

  /// Current orientation of B in W.
  const Mat3& R_WB() const { return R_WB_; }
  /// Current orientation as a unit quaternion.
  const Quat& q_WB() const { return q_WB_; }
  /// Bias-corrected angular velocity of B in W, expressed in B [rad/s] (last Update).
  const Vec3& w_B() const { return w_B_; }
  /// Gyro bias estimate [rad/s], in B.
  const Vec3& gyro_bias_B() const { return gyro_bias_B_; }
  /// Gravity weight of the last Update (0 .. 1).
  double gravity_weight() const { return gravity_weight_; }
  /// Last yaw error seen from VIO [rad] (measured minus filter at the stamp).
  double last_yaw_error() const { return last_yaw_error_; }

 private:
  struct YawEntry {
    double time = 0.0;
    double yaw = 0.0;           // rad, filter yaw at `time`
    double correction = 0.0;    // rad, sum of VIO yaw corrections applied up to `time`
  };
  AttitudeConfig config_;
  double dt_ = 1e-3;
  Quat q_WB_ = Quat::Identity();
  Mat3 R_WB_ = Mat3::Identity();
  Vec3 w_B_ = Vec3::Zero();
  Vec3 gyro_bias_B_ = Vec3::Zero();
  double gravity_weight_ = 0.0;
  double last_yaw_error_ = 0.0;
  double yaw_correction_ = 0.0;  // rad, sum of all VIO yaw corrections applied
  std::vector<YawEntry> history_;  // ring, sized in Setup()
  int head_ = -1;                  // index of the newest entry
  int count_ = 0;                  // valid entries
};

}  // namespace hector::estimation
