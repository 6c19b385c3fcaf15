// Ground plane under the robot, estimated blind from the stance feet (issue #14: the paper
// walks without a terrain map). The controller uses it for the walking height reference and
// its rise along the path on a slope, the trunk pitch reference, the height and tilt of the
// swing foot's touchdown, and the contact frames of planned footholds.
//
// Model: z = z_c + g . (xy - xy_c) in W, gradient g = (dz/dx, dz/dy), written in the yaw frame
// of the feet's heading as g = g_fwd h + g_lat l (h forward, l left).
//  - g_fwd, the slope along the heading, is read off the soles: a line foot in firm contact
//    (in contact for settle_time) lies on the ground, so its x axis f gives the slope along
//    it, f_z / |f_xy|. Each stance gives one reading (the mean over its firm part); the
//    estimate follows the median of the stance in progress and the last two finished ones,
//    low-passed (time_constant). So one foot rocking on the edge of a slat (a sole tilted by
//    30 deg for one stance) does not tilt the plane, a slope is believed from its second step,
//    and footholds at different heights (slats) do not tilt it: a flat top keeps the sole level.
//    Except when a sole settles more than drop_height below the plane's height under it (its
//    stance began in the air: the ground fell away ahead, over the top of a ramp): then the
//    stance in progress alone tells the slope. Waiting for the second stance on a downslope
//    let the second foot, too, touch down in the air, the stance force pushed both feet 3-7 cm
//    back before they landed, and the robot ran away downhill (issue #14).
//  - g_lat is not seen by a line foot (it rolls freely about its x axis): it comes from the
//    height difference of the two feet when both are in firm contact side by side (|dx| <
//    lateral_max_dx along h, |dy| > lateral_min_dy), (dz - g_fwd dx) / dy, low-passed with
//    lateral_time_constant; otherwise it is held.
//  - the height: each foot's last firm stance position p_i; z_c, xy_c their mean.
// g is clamped to max_slope_deg. A robot that stops on a slope keeps its estimate.
//
// Frames and units: W world (z up), m, rad, s. No heap.
#pragma once

#include <array>

#include "hector/common/types.h"
#include "hector/common/visit.h"

namespace hector::control {

/// Ground-plane estimate settings (config/controller.yaml, key ground_plane).
struct GroundPlaneConfig {
  bool use = true;                   // false: flat ground at the stance feet's height
  double settle_time = 0.03;         // s in contact before a sole counts as on the ground
  double time_constant = 0.05;       // s, low pass of the slope along the heading
  double lateral_time_constant = 0.5;  // s, low pass of the lateral slope
  double lateral_min_dy = 0.1;       // m, feet this far apart sideways tell the lateral slope
  double lateral_max_dx = 0.05;      // m, ... when at most this far apart along the heading
  double max_slope_deg = 30.0;       // deg, largest slope believed
  double pitch_gain = 0.0;           // fraction of the ground pitch along the heading that the
                                     // trunk pitch reference follows
  double foot_gain = 1.0;            // fraction of the ground tilt the swing foot lands with
  /// m, a sole that settles this far below the plane's height (stance began in the air: the
  /// ground fell away ahead, over the top of a ramp or off a stack) tells the slope at once,
  /// without waiting for the median of three stances (0: never)
  double drop_height = 0.015;

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("use", &use, "estimate the ground plane from the stance feet (false: flat)");
    a->Visit("settle_time", &settle_time,
             "time in contact before a sole counts as lying on the ground [s]", Range{0, 1});
    a->Visit("time_constant", &time_constant, "low pass of the slope along the heading [s]",
             Range{0, 10});
    a->Visit("lateral_time_constant", &lateral_time_constant,
             "low pass of the lateral slope [s]", Range{0, 100});
    a->Visit("lateral_min_dy", &lateral_min_dy,
             "lateral foot distance that tells the lateral slope [m]", Range{0.01, 1});
    a->Visit("lateral_max_dx", &lateral_max_dx,
             "largest foot distance along the heading for the lateral slope [m]", Range{0, 1});
    a->Visit("max_slope_deg", &max_slope_deg, "largest slope believed [deg]", Range{0, 60});
    a->Visit("pitch_gain", &pitch_gain,
             "fraction of the ground pitch the trunk pitch reference follows", Range{0, 1});
    a->Visit("foot_gain", &foot_gain,
             "fraction of the ground tilt the swing foot lands with", Range{0, 1});
    a->Visit("drop_height", &drop_height,
             "a sole settling this far below the plane tells the slope at once [m] (0: never)",
             Range{0, 1});
  }
};

/// The plane estimate, for a reader.
struct GroundPlane {
  Vec3 point_W = Vec3::Zero();  // m, a point of the plane (the footholds' centroid)
  Vec2 gradient = Vec2::Zero(); // dz/dx, dz/dy in W (filtered)
  /// m, height of the plane at (x, y) in W
  double HeightAt(double x, double y) const {
    return point_W.z() + gradient.x() * (x - point_W.x()) + gradient.y() * (y - point_W.y());
  }
  /// unit normal in W (z up)
  Vec3 Normal() const { return Vec3(-gradient.x(), -gradient.y(), 1.0).normalized(); }
  /// rad, the plane's pitch along heading `yaw` (positive: the ground rises ahead, so a
  /// trunk following it pitches nose up, which is a negative pitch angle about the yaw frame y)
  double RiseAlong(double yaw) const;
};

/// Estimator of the ground plane from the stance feet (see the file comment).
class GroundPlaneEstimator {
 public:
  void Setup(const GroundPlaneConfig& config);
  /// Starts flat at the two feet standing at p_WF.
  void Reset(const std::array<Vec3, kNumLegs>& p_WF);
  /// One tick of dt seconds with each foot's contact, contact point p_WF and orientation R_WF.
  void Update(double dt, const std::array<bool, kNumLegs>& contact,
              const std::array<Vec3, kNumLegs>& p_WF, const std::array<Mat3, kNumLegs>& R_WF);
  const GroundPlane& plane() const { return plane_; }
  const GroundPlaneConfig& config() const { return config_; }

 private:
  GroundPlaneConfig config_;
  std::array<Vec3, kNumLegs> last_p_W_{};        // m, last firm stance position of each foot
  std::array<double, kNumLegs> in_contact_s_{};  // s, time in the current contact
  // sole slope readings: the stance in progress of each leg (sum, count) and the last two
  // finished stances of either leg (newest first)
  std::array<double, kNumLegs> reading_sum_{};
  std::array<int, kNumLegs> reading_count_{};
  std::array<bool, kNumLegs> dropped_{};  // the stance in progress settled below the plane
  std::array<double, 2> finished_{0.0, 0.0};
  double g_fwd_ = 0.0, g_lat_ = 0.0;             // slope along and across the heading
  double heading_ = 0.0;                         // rad, yaw of the feet's mean heading
  GroundPlane plane_;
};

}  // namespace hector::control
