// Scenario metrics and pass checks (SPEC section 10). Everything here is judged on the plant's
// ground truth, never on the controller's estimate.
//
// The recorder stores one sample per control tick into buffers sized at construction
// (allocation-free Record()); Finish() computes the metrics and Judge() compares them with the
// scenario's pass criteria.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "hector/common/types.h"
#include "hector/robot/ground_truth.h"
#include "hector/robot/robot_interface.h"
#include "hector/scenario/scenario_config.h"

namespace hector::scenario {

/// Scenario fall definition (SPEC section 10), on ground truth.
struct FallCheck {
  double min_trunk_height = 0.35;  // m, trunk origin above the terrain below it
  double max_tilt = 0.6;           // rad, |roll| or |pitch|
};

/// One tick of what the checker needs.
struct MetricsSample {
  double t = 0.0;
  Vec3 p_WC = Vec3::Zero();      // m, whole-robot CoM
  Vec3 p_WB = Vec3::Zero();      // m, trunk origin
  double roll = 0.0, pitch = 0.0, yaw = 0.0;  // rad, trunk Z-Y-X Euler angles (yaw unwrapped)
  double yaw_rate_W = 0.0;       // rad/s, trunk angular velocity about W z
  std::array<Vec3, kNumLegs> p_WF{Vec3::Zero(), Vec3::Zero()};
  std::array<bool, kNumLegs> contact{false, false};
  double max_torque_fraction = 0.0;  // max_j |commanded tau_j| / peak_j this tick
  bool saturated = false;            // any joint saturated this tick
  double cmd_vx = 0.0, cmd_vy = 0.0, cmd_yaw_rate = 0.0;
  // the controller's trunk state of this tick against the truth the sensors were read at
  // (issue #13): filled when the state estimator runs, has_estimate false otherwise
  bool has_estimate = false;
  Vec3 est_p_WB = Vec3::Zero();    // m, estimate - truth of the trunk origin
  Vec3 est_v_err_W = Vec3::Zero(); // m/s, estimate - truth of the trunk origin velocity
  Vec3 est_rpy_err = Vec3::Zero(); // rad, roll, pitch, yaw of R_true^T R_est
  Vec3 true_p_WB = Vec3::Zero();   // m, the truth the estimate is judged against
  // the payload (issue #15 item 4): the mass held in the plant (ground truth) and the
  // controller's online estimate (NaN without the product controller or without arms)
  double payload_mass_true = 0.0;  // kg
  double payload_mass_est = std::numeric_limits<double>::quiet_NaN();  // kg
  double payload_offset_err = std::numeric_limits<double>::quiet_NaN();  // m, |p_BO est - true|
  // N, the plant's total vertical contact force of the ground on both feet (W z)
  double ground_force_z = 0.0;
  // N, the vertical contact force of the scene (floor, table, conveyor) on the held payload
  // (W z; 0 without one): the part of its weight the robot does not carry
  double payload_support_z = 0.0;
};

/// Windows of the ground force rise at a pick [s], relative to the pick time: before it (the
/// robot alone) and after it, once the pick's transient has settled (robot and payload).
inline constexpr std::array<double, 2> kPickForceWindowBefore = {-0.5, 0.0};
inline constexpr std::array<double, 2> kPickForceWindowAfter = {0.5, 1.5};
/// Shortest window [s] a ground force mean is taken over (the after window is cut at the
/// drop and at the end of the run).
inline constexpr double kPickForceMinWindow = 0.25;

/// The vertical ground force rise at one pick (issue #15 "Done when": the measured vertical
/// ground force rises by m_o g after each pick), on the plant's ground truth: the mean of
/// MetricsSample::ground_force_z over a window before the pick and one after it
/// (kPickForceWindowBefore / kPickForceWindowAfter, the after window cut at the drop and the
/// run's end). NaN when a window is shorter than kPickForceMinWindow.
struct PickForceRise {
  std::array<double, 2> window_before{kNaN2};  // s, absolute [t0, t1)
  std::array<double, 2> window_after{kNaN2};   // s, absolute [t0, t1)
  double force_before = std::numeric_limits<double>::quiet_NaN();  // N, mean F_z
  double force_after = std::numeric_limits<double>::quiet_NaN();   // N, mean F_z
  double rise = std::numeric_limits<double>::quiet_NaN();          // N, after - before
  double mass = std::numeric_limits<double>::quiet_NaN();  // kg, mean held m_o, after window
  double weight = std::numeric_limits<double>::quiet_NaN();  // N, m_o g
  double ratio = std::numeric_limits<double>::quiet_NaN();   // rise / (m_o g)
  // N, mean over the after window of the scene's vertical contact force on the held payload
  // (MetricsSample::payload_support_z): rise + support = m_o g when the robot carries the rest
  double support_after = std::numeric_limits<double>::quiet_NaN();

  static constexpr std::array<double, 2> kNaN2 = {std::numeric_limits<double>::quiet_NaN(),
                                                  std::numeric_limits<double>::quiet_NaN()};
};

/// What happened to one payload of the scene (ground truth, W, SI units; NaN: not
/// applicable, e.g. landing values of a payload never released).
struct PayloadMetrics {
  bool picked = false;
  bool released = false;
  double release_time = 0.0;            // s
  Vec3 release_point = Vec3::Zero();    // m, payload centre at the release
  double release_speed = 0.0;           // m/s, payload speed at the release
  double hands_speed = 0.0;             // m/s, the hands' speed at the release
  bool landed = false;                  // touched something after the release
  double landing_time = 0.0;            // s, first contact after the release
  Vec3 landing_point = Vec3::Zero();    // m, its contact point
  std::string landing_on;               // geom it first touched (e.g. floor, object_conveyor_1)
  double landing_distance_release = 0.0;  // m, horizontal, landing point - release point
  double landing_distance_trunk = 0.0;    // m, horizontal, landing point - trunk at release
  Vec3 final_position = Vec3::Zero();   // m, payload centre at the end
  double final_speed_relative = 0.0;    // m/s, |v_payload - v_touched body| at the end
  std::string rests_on;                 // geom it touches at the end ("" none)
  // m, B: the payload's centre from the hands' midpoint (biped: from its strap point) at the
  // pick, where the weld holds it (NaN when not picked)
  Vec3 grasp_offset_B = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  PickForceRise ground_force;           // the feet's load before and after the pick
};

/// Metrics of a run (SI units). Values not applicable to the scenario are NaN (JSON null).
struct ScenarioMetrics {
  double duration = 0.0;            // s simulated
  bool fell = false;
  double fall_time = -1.0;          // s, first tick of a fall, -1 if none
  std::string fall_reason;          // "trunk_height", "tilt", "body_contact"
  double max_com_drift = 0.0;       // m, horizontal CoM distance from its start
  // m, max over the judged pushes of the horizontal CoM error at (push end + recovery_time)
  // against the CoM just before the push; NaN when no push was judged
  double max_recovery_error = 0.0;
  // pushes whose check time (push end + recovery_time) lies after the end of the run: the run
  // cannot show their recovery, so a max_recovery_error criterion fails while any is left
  int unjudged_pushes = 0;
  double max_foot_slip = 0.0;       // m, horizontal stance-foot displacement while in contact
  double mean_speed = 0.0;          // m/s, forward (initial heading) over the speed window
  double mean_commanded_speed = 0.0;
  double max_lateral_drift = 0.0;   // m, |lateral CoM offset| from the commanded path
  double max_heading_error = 0.0;   // rad, |yaw - integrated commanded yaw| in the window
  double max_yaw_rate_rmse = 0.0;   // rad/s, worst hold of a nonzero yaw-rate command
  std::vector<double> yaw_rate_rmse_per_hold;
  double max_torque_fraction = 0.0; // commanded |tau| / peak, before saturation
  double saturation_fraction = 0.0; // fraction of ticks with any joint saturated
  double max_x = 0.0;               // m, furthest trunk x
  // crossing: W x the trunk must pass (end of the terrain field + pass.cross_margin; NaN on
  // terrain without a field) and the first time it did, before any fall (NaN if never)
  double cross_x = 0.0;             // m
  double cross_time = 0.0;          // s
  double final_height = 0.0;        // m, trunk origin z at the end
  // the state estimator against ground truth (issue #13); NaN when the run is on ground truth
  double est_position_error_final = 0.0;  // m, |p_WB estimate - truth| at the end
  double est_position_error_max = 0.0;    // m, its maximum over the run
  double est_distance = 0.0;              // m, horizontal path length of the true trunk
  double est_drift_percent = 0.0;         // final horizontal error / distance, % (NaN < 0.5 m)
  double est_velocity_rmse = 0.0;         // m/s, RMS of |v_WB estimate - truth|
  double est_roll_error_max = 0.0;        // rad
  double est_pitch_error_max = 0.0;       // rad
  double est_yaw_error_max = 0.0;         // rad
  std::vector<PayloadMetrics> payloads;   // one per payloads[] entry (filled by the plant side)
  // ticks x hands whose scripted target lay beyond the arm's reach and was pulled onto it
  // (the controller's count; 0 with the fixture or across a link)
  std::int64_t hand_target_clamps = 0;
  // the online payload estimate against the plant's held mass (issue #15 item 4); NaN
  // without a held payload or without an estimate. A pick is the truth's mass leaving 0, a
  // drop its return to 0; the band is max(payload_band_fraction m, payload_band_kg)
  double payload_est_rms = 0.0;           // kg, RMS of (estimate - truth) over the held time
  double payload_est_error_after_pick = 0.0;  // kg, max over picks of |error| 1 s after it
  double payload_est_converge_time = 0.0; // s, max over picks of the time from the pick until
                                          // the error stays inside the band (until the drop)
  double payload_est_after_drop = 0.0;    // kg, max over drops of the estimate 1 s after it
  double payload_offset_rms = 0.0;        // m, RMS of |p_BO estimate - truth| over held time
  std::vector<double> payload_est_error_after_pick_per_pick;  // kg
  std::vector<double> payload_est_converge_time_per_pick;     // s (NaN: never inside)
};

/// Band of the payload convergence metrics (issue #15: within max(10 %, 0.2 kg) standing).
inline constexpr double kPayloadBandFraction = 0.10;
inline constexpr double kPayloadBandKg = 0.2;
/// Time after a pick (or drop) at which the payload estimate error is taken [s].
inline constexpr double kPayloadCheckDelay = 1.0;

/// One line of the verdict.
struct CriterionResult {
  std::string name;
  double value = 0.0;
  double threshold = 0.0;
  bool passed = true;
};

struct Verdict {
  bool passed = true;
  std::vector<CriterionResult> criteria;
};

class MetricsRecorder {
 public:
  /// max_ticks: capacity (duration / control period + 1); peak torque per joint [N m].
  /// Throws ConfigError when pass.cross is set on terrain without a field to cross.
  MetricsRecorder(const ScenarioConfig& scenario, int max_ticks, const FallCheck& fall = {});

  /// Adds one tick; returns true while the robot has not fallen. No heap allocation.
  bool Record(const MetricsSample& sample, const robot::GroundTruth& truth);

  bool fell() const { return fell_; }
  int num_samples() const { return num_samples_; }
  const MetricsSample& sample(int i) const { return samples_[i]; }

  /// Computes the metrics over the recorded ticks.
  ScenarioMetrics Finish() const;

  /// The ground force rise of a pick at t_pick of a payload dropped at t_drop [s] over the
  /// recorded ticks (PickForceRise; m_o g with kGravity).
  PickForceRise GroundForceRise(double t_pick, double t_drop) const;

 private:
  /// The payload_est_* and payload_offset_rms metrics of n samples.
  void ComputePayloadMetrics(int n, ScenarioMetrics* m) const;
  ScenarioConfig scenario_;
  FallCheck fall_;
  std::vector<MetricsSample> samples_;
  int num_samples_ = 0;
  bool fell_ = false;
  double fall_time_ = -1.0;
  std::string fall_reason_;
  double prev_yaw_ = 0.0;
  double yaw_offset_ = 0.0;
};

/// Compares metrics with the pass criteria; each set criterion gives one CriterionResult.
/// `cross`: value max_x, threshold cross_x; passes when the trunk crossed (finite cross_time).
Verdict Judge(const ScenarioMetrics& metrics, const PassCriteria& pass);

}  // namespace hector::scenario
