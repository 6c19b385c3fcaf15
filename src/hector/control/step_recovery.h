// Stepping recovery (issue #18 item 4): when the capture point of the estimated CoM leaves the
// support polygon of the stance feet by more than a margin, the stance alone cannot stop the
// robot (the line feet bound the centre of pressure), so the controller steps: it asks the
// gait scheduler for stepping in place (zero commanded velocity), first with the leg on the
// side the capture point left to, and the swing legs' capture-point / Raibert footholds catch
// the CoM. Once the CoM is slow and its capture point is back near the feet for a while, the
// robot stops stepping and balances again on its new stance.
//
//   capture point  xi = p_C,xy + v_C,xy / omega,  omega = sqrt(g / h)   (W, linear pendulum)
//
// Standing only: while walking, the swing footholds already follow the capture point
// (swing_leg.h: CaptureFoothold laterally, Raibert's velocity feedback forward).
// No heap: fixed-size polygons.
#pragma once

#include <array>

#include "hector/common/types.h"
#include "hector/common/visit.h"

namespace hector::control {

/// Stepping recovery parameters (config/controller.yaml, key "step_recovery").
struct StepRecoveryConfig {
  bool enabled = true;
  double margin = 0.01;          // m, capture point outside the support polygon that triggers
  double settle_speed = 0.12;    // m/s, horizontal CoM speed below which stepping may end
  double settle_radius = 0.06;   // m, capture point this close to the feet's midpoint
  double settle_time = 0.4;      // s, both conditions held this long end the stepping
  double min_duration = 0.6;     // s, stepping lasts at least this long
  // the recovery steps' lateral foothold limit from the stance foot (walking keeps
  // gains.swing.max_step_width) and their length limit from it (<= 0: none)
  double max_step_width = 0.7;   // m
  double max_step_length = 0.65; // m

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("enabled", &enabled, "step when the capture point leaves the support polygon");
    a->Visit("margin", &margin,
             "capture point distance outside the support polygon that triggers a step [m]",
             Range{-0.1, 1.0});
    a->Visit("settle_speed", &settle_speed, "CoM speed below which stepping may end [m/s]",
             Range{0.0, 2.0});
    a->Visit("settle_radius", &settle_radius,
             "capture point distance from the feet's midpoint below which stepping may end [m]",
             Range{0.0, 1.0});
    a->Visit("settle_time", &settle_time, "time both settle conditions hold to stop [s]",
             Range{0.0, 10.0});
    a->Visit("min_duration", &min_duration, "shortest stepping recovery [s]", Range{0.0, 10.0});
    a->Visit("max_step_width", &max_step_width,
             "lateral foothold limit of recovery steps from the stance foot [m]",
             Range{0.0, 2.0});
    a->Visit("max_step_length", &max_step_length,
             "length limit of recovery steps from the stance foot [m] (<= 0: none)",
             Range{-1.0, 2.0});
  }
};

/// Capture point of a linear inverted pendulum of height `height` above the ground [m].
Vec2 CapturePoint(const Vec2& p_xy, const Vec2& v_xy, double height, double gravity = 9.81);

/// Support polygon of up to two line feet: the convex hull of their toe and heel points (W xy),
/// counter-clockwise; fixed capacity.
struct SupportPolygon {
  std::array<Vec2, 4> vertices{};
  int size = 0;
};

/// The support polygon of the feet in stance: foot frames (position p_WF, heading x axis of
/// R_WF projected on the ground) with the line foot [-heel_length, toe_length] along it.
SupportPolygon LineFeetSupport(const std::array<Vec3, 2>& p_WF, const std::array<Mat3, 2>& R_WF,
                               const std::array<bool, 2>& stance, double toe_length,
                               double heel_length);

/// Signed distance of `point` from the polygon: > 0 outside (distance to the nearest edge or
/// vertex), <= 0 inside (minus the distance to the nearest edge). A polygon of one vertex or
/// a segment (one line foot) has no inside: the distance is >= 0.
double DistanceOutside(const SupportPolygon& polygon, const Vec2& point);

/// What the recovery decides in one tick.
struct StepRecoveryOutput {
  bool stepping = false;     // the controller steps (requests stepping in place)
  bool started = false;      // this tick started it
  int first_swing_leg = 0;   // kLeft / kRight: the leg to lift first
  double cp_outside = 0.0;   // m, capture point distance outside the support polygon
};

/// The recovery's state machine: idle -> stepping -> idle.
class StepRecovery {
 public:
  explicit StepRecovery(const StepRecoveryConfig& config = {}) : config_(config) {}
  void set_config(const StepRecoveryConfig& config) { config_ = config; }
  const StepRecoveryConfig& config() const { return config_; }

  /// One tick at time t [s]. balancing: the controller balances on the MPC in double stance
  /// (a trigger may start); stepping_allowed: the controller is on the MPC (stepping may go
  /// on). cp_W: the capture point, p_mid_W: the feet's midpoint, v_xy: the CoM velocity (W);
  /// yaw: the trunk's heading (chooses the first swing leg).
  StepRecoveryOutput Update(double t, bool balancing, bool stepping_allowed,
                            const SupportPolygon& support, const Vec2& cp_W,
                            const Vec2& p_mid_W, const Vec2& v_xy, double yaw);
  bool stepping() const { return stepping_; }
  /// Recoveries started since construction.
  int count() const { return count_; }
  void Reset() { stepping_ = false; settled_since_ = -1.0; }

 private:
  StepRecoveryConfig config_;
  bool stepping_ = false;
  double start_time_ = 0.0;
  double settled_since_ = -1.0;
  int first_swing_leg_ = 0;
  int count_ = 0;
};

}  // namespace hector::control
