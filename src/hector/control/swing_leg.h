// Swing leg (SPEC section 7): Raibert foothold, a smooth swing trajectory to it, and a
// Cartesian PD through the foot Jacobian (tau = J^T [F; M], no minus: the leg pushes its own
// foot, not the ground).
//
// Foothold, in the yaw frame Y at touchdown (x forward, y left, z up):
//   p_des = p_hip(t_td) + v_c T_stance / 2 + k_c (v_c - v_cmd),   z = ground height,
// p_hip(t_td) = trunk origin moved with the commanded velocity and yaw rate until touchdown
// plus the hip offset (hip yaw joint origin in B, x and y, plus hip_offset_x forward and
// hip_extra_width outward). The Raibert offset is clamped to |x| <= max_step_x,
// |y| <= max_step_y, and the foothold kept at least min_foot_width on its own side of the
// trunk's centre line (no crossing).
//
// Trajectory, phase s in [0, 1] of the swing (re-planned every tick with the latest foothold,
// continuous because the foothold enters weighted by b(s)):
//   xy(s) = xy0 + (xy_f - xy0) b(s),  b(s) = 10 s^3 - 15 s^4 + 6 s^5 (zero velocity and
//   acceleration at both ends);
//   z(s) rises from z0 to z_apex = max(z0, z_f) + apex_height over s in [0, 1/2] and falls to
//   z_f over [1/2, 1], each half with the same b, so the velocity is zero at liftoff, apex and
//   touchdown.
//
// Foot orientation: a 5-DoF leg cannot set the foot roll (about the foot's x axis) apart from
// the foot position: with hip yaw, hip roll and three pitch joints the foot roll follows the
// trunk roll and the hip roll that the foot's lateral position needs. So the task is 5-D,
// [F_W (3); M_F,y; M_F,z]: position (3), foot pitch (flat foot) and foot yaw. The desired
// foot frame is R_des = Rz(yaw_des(s)) (flat), yaw_des blending (b(s)) from the liftoff yaw to
// the body's yaw at mid-stance of the coming stance,
//   yaw_td = yaw_now + yaw_rate_cmd (T_swing_remaining + T_stance / 2).
// With e_F = log(R_WF^T R_des) (rotation vector, foot frame) and the angular velocity error
// in F, M_F = [0; Kp_R e_y + Kd_R de_y; Kp_R e_z + Kd_R de_z] and
//   tau = J_v,W^T F_W + J_w,W^T (R_WF M_F) + gravity holding of the leg links,
//   F_W = R_WY (Kp .* R_WY^T (p_des - p_WF) + Kd .* R_WY^T (v_des - v_WF)),
// J_W the 6x5 world-frame foot Jacobian (joint columns), Kp/Kd per Y axis. Velocities include
// the trunk's motion: v_WF = v_WB + w_W x (p_WF - p_WB) + J_v,W qd.
// No heap after construction.
#pragma once

#include "hector/common/types.h"
#include "hector/common/visit.h"
#include "hector/control/ground_plane.h"
#include "hector/estimation/base_state.h"
#include "hector/model/kinematics.h"
#include "hector/model/robot_model.h"

namespace hector::control {

/// Swing leg gains and foothold parameters (config/gains.yaml, key "swing").
struct SwingConfig {
  Vec3 kp = Vec3(1500.0, 1500.0, 1500.0);  // N/m, foot position gain per Y axis
  Vec3 kd = Vec3(40.0, 40.0, 40.0);     // N s/m
  double kp_orientation = 300.0;        // N m/rad, foot pitch and yaw (config/gains.yaml: why)
  double kd_orientation = 4.0;          // N m s/rad
  double apex_height = 0.08;            // m, above the higher of liftoff and touchdown
  double k_c = 0.05;                    // s, Raibert velocity feedback gain
  double hip_extra_width = 0.0;         // m, added to the hip's lateral offset (outward)
  double hip_offset_x = 0.0;            // m, added to the hip's forward offset
  double max_step_x = 0.25;             // m, clamp of the Raibert offset, forward/backward
  double max_step_y = 0.15;             // m, clamp of the Raibert offset, lateral
  double min_foot_width = 0.04;         // m, foothold at least this far on its own side
  bool gravity_compensation = true;     // hold the leg links against gravity
  // capture-point (LIP) foothold, see CaptureFoothold(); false: RaibertFoothold()
  bool lip_foothold = true;
  double step_width = 0.18;             // m, nominal lateral distance between the feet
  double min_step_width = 0.12;         // m, lateral foothold distance from the stance foot
  double max_step_width = 0.40;         // m
  double lip_velocity_gain = 0.0;       // s, K_v of the lateral feedback; 0 = deadbeat
  double late_descent_speed = 0.3;      // m/s, target descent after a missed touchdown
  // feed-forward of the trajectory's acceleration through the leg's own inertia,
  // tau += M_leg(q) qdd_des (model/leg_motion.h), so the foot follows the planned swing
  // (position and yaw) without the PD's lag; the MPC predicts the legs' momentum from that
  // plan (control/leg_momentum_plan.h)
  bool inertia_feedforward = true;

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("kp", &kp, "foot position gain per yaw-frame axis [N/m]", Range{0, 1e5});
    a->Visit("kd", &kd, "foot velocity gain per yaw-frame axis [N s/m]", Range{0, 1e4});
    a->Visit("kp_orientation", &kp_orientation, "foot pitch/yaw gain [N m/rad]", Range{0, 1e3});
    a->Visit("kd_orientation", &kd_orientation, "foot pitch/yaw rate gain [N m s/rad]",
             Range{0, 1e2});
    a->Visit("apex_height", &apex_height, "swing apex above liftoff/touchdown [m]",
             Range{0.0, 0.4});
    a->Visit("k_c", &k_c, "Raibert velocity feedback gain [s]", Range{0.0, 1.0});
    a->Visit("hip_extra_width", &hip_extra_width, "extra lateral hip offset, outward [m]",
             Range{-0.2, 0.2});
    a->Visit("hip_offset_x", &hip_offset_x, "extra forward hip offset [m]", Range{-0.2, 0.2});
    a->Visit("max_step_x", &max_step_x, "Raibert offset clamp, forward [m]", Range{0, 1});
    a->Visit("max_step_y", &max_step_y, "Raibert offset clamp, lateral [m]", Range{0, 1});
    a->Visit("min_foot_width", &min_foot_width, "foothold distance from the centre line [m]",
             Range{0, 0.5});
    a->Visit("gravity_compensation", &gravity_compensation,
             "hold the swing leg's links against gravity");
    a->Visit("lip_foothold", &lip_foothold,
             "capture-point (LIP) foothold instead of the hip-based Raibert foothold");
    a->Visit("step_width", &step_width, "nominal lateral distance between the feet [m]",
             Range{0.0, 1.0});
    a->Visit("min_step_width", &min_step_width,
             "smallest lateral foothold distance from the stance foot [m]", Range{0.0, 1.0});
    a->Visit("max_step_width", &max_step_width,
             "largest lateral foothold distance from the stance foot [m]", Range{0.0, 2.0});
    a->Visit("lip_velocity_gain", &lip_velocity_gain,
             "lateral velocity feedback gain of the LIP foothold [s] (0: deadbeat)",
             Range{0.0, 2.0});
    a->Visit("late_descent_speed", &late_descent_speed,
             "swing target descent speed after a missed touchdown [m/s]", Range{0.0, 5.0});
    a->Visit("inertia_feedforward", &inertia_feedforward,
             "feed the trajectory's acceleration forward through the leg's inertia");
  }
};

/// Inputs of the Raibert foothold (SPEC section 7).
struct FootholdInput {
  Vec3 p_WB = Vec3::Zero();     // m, trunk origin
  double yaw = 0.0;             // rad, trunk yaw now
  Vec3 v_W = Vec3::Zero();      // m/s, measured CoM (or trunk) velocity v_c in W
  Vec2 v_cmd_Y = Vec2::Zero();  // m/s, commanded (vx, vy) in the yaw frame Y
  double yaw_rate_cmd = 0.0;    // rad/s
  double time_to_touchdown = 0.0;  // s
  double stance_duration = 0.2;    // s, T_stance of the coming stance
  double ground_height = 0.0;      // m, touchdown height (current stance foot height)
  // for CaptureFoothold only
  Vec3 p_WC = Vec3::Zero();        // m, CoM
  Vec3 p_WS = Vec3::Zero();        // m, the other (stance) foot
  double step_duration = 0.2;      // s, touchdown to the other leg's next touchdown
  // stepping recovery only (step_recovery.h): the lateral foothold limit from the stance foot
  // (< 0: config max_step_width) and the step length limit from it (<= 0: none)
  double max_step_width = -1.0;    // m
  double max_step_length = -1.0;   // m
};

/// Raibert foothold in W for a hip at hip_offset_Y (x, y in the yaw frame, incl. the extra
/// width) of leg `leg` (the side for min_foot_width). z = ground_height.
Vec3 RaibertFoothold(const SwingConfig& config, int leg, const Vec2& hip_offset_Y,
                     const FootholdInput& in);

/// Capture-point foothold (linear inverted pendulum, height h = CoM above the stance foot,
/// omega = sqrt(g / h)), in W; z = ground_height. The CoM at touchdown is predicted from the
/// stance foot p_WS: laterally by the LIP, forward at constant velocity. In the touchdown yaw
/// frame Y, relative to that predicted CoM c and velocity v:
///   x = hip_x + v_x T_stance / 2 + k_c (v_x - v_cmd,x)               (Raibert, |.| clamped)
///   y = side (w - K v*) + K (v_y - v_cmd,y) + v_cmd,y T / 2
/// with T = step_duration, w = step_width / 2, v* = w omega tanh(omega T / 2) the lateral
/// speed of the periodic in-place orbit at touchdown, and K = coth(omega T) / omega (the
/// deadbeat gain of the LIP step-to-step map) unless lip_velocity_gain > 0. The foothold's
/// lateral distance from the stance foot is kept in [min_step_width, max_step_width] on the
/// leg's own side (in.max_step_width instead when >= 0; with in.max_step_length > 0 also at
/// most sqrt(max_step_length^2 - dx^2), dx the forward distance from the stance foot, but not
/// below min_step_width), and at least min_foot_width from the trunk's centre line.
Vec3 CaptureFoothold(const SwingConfig& config, int leg, const Vec2& hip_offset_Y,
                     const FootholdInput& in);

/// Touchdown yaw of the foot: the body's yaw at mid-stance of the coming stance.
double TouchdownYaw(double yaw, double yaw_rate_cmd, double time_to_touchdown,
                    double stance_duration);

/// b(s) = 10 s^3 - 15 s^4 + 6 s^5 and its derivatives db/ds, d2b/ds2; s clamped to [0, 1].
double SwingBlend(double s);
double SwingBlendRate(double s);
double SwingBlendAccel(double s);

/// Swing trajectory point at phase s in [0, 1] from liftoff p0 to touchdown pf (W) over a
/// swing of `duration` seconds: position [m] and velocity [m/s] (dpf/dt not included).
void EvaluateSwingTrajectory(const Vec3& p0, const Vec3& pf, double apex_height, double s,
                             double duration, Vec3* p, Vec3* v);

/// Acceleration [m/s^2] of the swing trajectory at phase s (the second derivative of
/// EvaluateSwingTrajectory's position in time; zero outside [0, 1]).
Vec3 EvaluateSwingAcceleration(const Vec3& p0, const Vec3& pf, double apex_height, double s,
                               double duration);

/// One tick of a swing leg.
struct SwingInput {
  estimation::BaseState base;
  Vec3 v_com_W = Vec3::Zero();   // m/s, v_c for the foothold (CoM or trunk velocity)
  Vec2 v_cmd_Y = Vec2::Zero();   // m/s, commanded (vx, vy) in Y
  double yaw_rate_cmd = 0.0;     // rad/s
  Vec5 q = Vec5::Zero();         // rad, leg joints
  Vec5 qd = Vec5::Zero();        // rad/s
  double swing_phase = 0.0;      // [0, 1] (gait::LegPhase::swing_phase)
  double swing_duration = 0.2;   // s
  double stance_duration = 0.2;  // s, of the coming stance
  double time_to_touchdown = 0.2;  // s
  double ground_height = 0.0;    // m, current stance foot height (used without `ground`)
  // the estimated ground (ground_plane.h): the foothold's height is the plane's at the
  // foothold, and the foot lands aligned with ground_normal_W (pitch and yaw are controlled)
  const GroundPlane* ground = nullptr;
  Vec3 ground_normal_W = Vec3::UnitZ();
  double apex_height = -1.0;     // m, this gait's swing apex (< 0: config apex_height)
  Vec3 p_WC = Vec3::Zero();      // m, CoM (CaptureFoothold)
  Vec3 p_WS = Vec3::Zero();      // m, the stance foot (CaptureFoothold)
  double step_duration = 0.2;    // s, touchdown to the other leg's next touchdown
  double late_s = 0.0;           // s, time since the scheduled touchdown without contact
  double max_step_width = -1.0;  // m, FootholdInput::max_step_width (stepping recovery)
  double max_step_length = -1.0; // m, FootholdInput::max_step_length (stepping recovery)
};

/// Results of one tick.
struct SwingOutput {
  Vec5 tau = Vec5::Zero();          // N m
  Vec3 foothold_W = Vec3::Zero();   // m, planned touchdown point
  double touchdown_yaw = 0.0;       // rad
  Vec3 p_des_W = Vec3::Zero();      // m, trajectory point now
  Vec3 v_des_W = Vec3::Zero();      // m/s
  double yaw_des = 0.0;             // rad, foot yaw target now
  Vec3 p_WF = Vec3::Zero();         // m, measured foot point
  Vec3 v_WF = Vec3::Zero();         // m/s
  Vec3 F_W = Vec3::Zero();          // N, Cartesian PD force on the foot
  Vec3 M_F = Vec3::Zero();          // N m, foot-frame moment (x component always 0)
};

/// Swing controller of one leg.
class SwingLeg {
 public:
  SwingLeg(const model::RobotModel& model, int leg, const SwingConfig& config);

  /// Forgets the current swing; the next Compute() starts one from the foot's pose. Call when
  /// the leg touches down. Compute() also starts a new swing when swing_phase decreases.
  void Reset() { active_ = false; }
  /// Torques and targets of this tick. No heap.
  void Compute(const SwingInput& input, SwingOutput* output);

  /// Hip offset (x, y) in the yaw frame used by the foothold, incl. the config offsets.
  const Vec2& hip_offset_Y() const { return hip_offset_Y_; }
  int leg() const { return leg_; }
  const SwingConfig& config() const { return config_; }
  /// Liftoff point of the current swing (W).
  const Vec3& liftoff_W() const { return p0_W_; }
  /// Foot yaw at the liftoff of the current swing (rad, W).
  double liftoff_yaw() const { return yaw0_; }
  /// False until Compute() has started a swing after construction or Reset().
  bool active() const { return active_; }

 private:
  const model::RobotModel* model_;
  int leg_;
  SwingConfig config_;
  Vec2 hip_offset_Y_ = Vec2::Zero();
  model::LegKinematics kin_;
  bool active_ = false;
  double last_phase_ = 0.0;
  double start_phase_ = 0.0;  // swing phase at which this swing was picked up
  Vec3 p0_W_ = Vec3::Zero();
  double yaw0_ = 0.0;
};

}  // namespace hector::control
