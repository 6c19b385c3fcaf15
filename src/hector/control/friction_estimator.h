// Friction estimate from slipping stance feet (issue #14: wet grass, mu 0.4, walked blind). The
// MPC's friction pyramid starts at the configured mu (mpc.mu, 0.6); a stance foot that slides (in
// contact for at least settle_time, its horizontal speed above slip_speed for slip_ticks
// consecutive ticks and, in that run of ticks, over slip_distance) is evidence of less friction:
// the estimate drops to max(mu_min, decrease * estimate), at most once per stance of each foot.
// Without slips it recovers towards the configured mu with time constant recovery_time, so one
// slippery patch does not make the robot timid for good. A robot walking on a slope without
// sliding down proves friction of at least the slope's tangent: the estimate stays above sqrt(2)
// slope_margin times the estimated plane's tilt (the MPC's inscribed pyramid then still holds the
// robot on it), and with `sole_slopes` above a steeper stance sole's too. Off by default: a sole
// pitched on a loose board's edge reads the tilted board as a slope, and its floor undid the slip
// the board slid in (biped wet grass, issue #14); the plane's drop rule (ground_plane.h) now
// tells a ramp's top edge at once, the case the sole's floor was for. With `anisotropic` the MPC
// gets two estimates, mu() along the sole (contact frame x) and mu_lateral() across it, each
// above its own tangent: a sole pitched by theta needs tan(theta) of its normal force along it,
// and none across it. A sole pitched on the edge of a loose board (30 deg for a stance) then no
// longer lifts the lateral estimate after a slip: that lift let the biped's sway ask a board on
// wet grass (mu 0.4) for 0.44 of the normal force sideways, and it slid out (issue #14). Off by
// default: measured over seeds and layouts it moves failures between terrains (docs/terrain.md).
//
// A line foot that rolls onto a slope (heel strike, then the sole pitches down about the heel)
// or lifts its heel moves its centre while one end stays put: that is not a slip. The speed
// that counts is SoleSlipSpeed: the horizontal speed of the slower of the two sole ends (toe and
// heel). Both ends move only when the sole slides.
//
// Frames and units: W world, F foot (x forward along the sole), m/s, s. No heap.
#pragma once

#include <array>

#include "hector/common/types.h"
#include "hector/common/visit.h"

namespace hector::control {

/// Tangents of a stance sole's contact frame C (mpc::SoleContactFrame): the tangential part
/// of a vertical support force per unit of its normal part, along the sole (|C_zx| / C_zz),
/// across it (|C_zy| / C_zz) and in all (tan of the frame's tilt, sqrt(1 - C_zz^2) / C_zz).
/// All 0 when C_zz <= 0.1.
struct SoleSlope {
  double along = 0.0;
  double lateral = 0.0;
  double tilt = 0.0;
};
SoleSlope SoleSlopes(const Mat3& R_WC);

/// Friction estimate settings (config/controller.yaml, key friction).
struct FrictionEstimatorConfig {
  bool use = true;              // false: the MPC keeps mpc.mu
  double slip_speed = 0.2;      // m/s, stance foot horizontal speed counted as slip
  int slip_ticks = 5;           // consecutive ticks above slip_speed
  // m, distance slid in those ticks: a foot touching down on a ramp skids up to ~1.5 cm and
  // stops (40 ms at most, measured on the 18 deg slopes, mu 0.7); on wet grass (mu 0.4) the
  // slides that precede falls run 1.5-9 cm over 50-140 ms (docs/terrain.md)
  double slip_distance = 0.02;
  double settle_time = 0.03;    // s in contact before a foot can slip (touchdown impact)
  // of m g / 2: the torque-implied normal force a sliding foot must carry for the slide to
  // count (a foot scraping along a board's edge or riding a tipping board while the other
  // foot holds the robot says nothing about friction); 0: any (off, docs/terrain.md)
  double slip_force_fraction = 0.0;
  double decrease = 0.8;        // factor on the estimate at each slip
  double mu_min = 0.4;          // lowest estimate
  double recovery_time = 5.0;   // s, time constant back towards mpc.mu
  double slope_margin = 1.15;   // each estimate stays >= sqrt(2) slope_margin |its slope|
  // true: the floors along the sole and across it apart (mu() and mu_lateral()); false: both
  // estimates above the steepest tilt (off, docs/terrain.md)
  bool anisotropic = false;
  // true: a stance sole steeper than the estimated plane raises the floor too (the plane lags
  // at a ramp's edges); false: the plane's slope alone (default: on loose boards a sole pitched
  // on a board's edge read as a slope and undid the slip it slid in, docs/terrain.md)
  bool sole_slopes = false;

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("use", &use, "lower the MPC's friction coefficient when stance feet slip");
    a->Visit("slip_speed", &slip_speed, "stance foot speed counted as slip [m/s]",
             Range{0.01, 10});
    a->Visit("slip_ticks", &slip_ticks, "consecutive ticks of slip speed", Range{1, 1000});
    a->Visit("slip_distance", &slip_distance,
             "distance slid in those consecutive ticks counted as a slip [m]", Range{0, 1});
    a->Visit("settle_time", &settle_time, "time in contact before a foot can slip [s]",
             Range{0, 1});
    a->Visit("slip_force_fraction", &slip_force_fraction,
             "normal force a sliding foot must carry for a slip, of m g / 2", Range{0, 10});
    a->Visit("decrease", &decrease, "factor on the estimate at each slip", Range{0.1, 1});
    a->Visit("mu_min", &mu_min, "lowest friction estimate", Range{0.05, 2});
    a->Visit("recovery_time", &recovery_time,
             "time constant of the recovery towards mpc.mu [s]", Range{0.01, 1e4});
    a->Visit("anisotropic", &anisotropic,
             "slope floors along and across the sole apart (false: both from the full tilt)");
    a->Visit("sole_slopes", &sole_slopes,
             "a stance sole steeper than the estimated plane raises the slope floor");
    a->Visit("slope_margin", &slope_margin,
             "each estimate stays above sqrt(2) x this x its ground slope", Range{0, 10});
  }
};

/// Horizontal speed in W [m/s] of the slower end of a line foot: the toe at +toe_length and the
/// heel at -heel_length along the foot's x axis from the foot point p_WF, with v_WF the foot
/// point's velocity, w_W the foot's angular velocity and R_WF its orientation.
double SoleSlipSpeed(const Vec3& v_WF, const Vec3& w_W, const Mat3& R_WF, double toe_length,
                     double heel_length);

/// The friction coefficients the MPC plans with (see the file comment).
class FrictionEstimator {
 public:
  /// nominal_mu: the configured friction (mpc.mu); half_weight_N: m g / 2 of the robot [N].
  void Setup(const FrictionEstimatorConfig& config, double nominal_mu, double half_weight_N);
  void Reset();
  /// One tick of dt seconds: each foot's contact, sole slip speed (SoleSlipSpeed) [m/s] and
  /// torque-implied normal force [N], the estimated ground plane's slope (tangents along the
  /// heading, across it and in all, ground_plane.h) and each sole's (SoleSlopes; used only
  /// with config.sole_slopes).
  void Update(double dt, const std::array<bool, kNumLegs>& contact,
              const std::array<double, kNumLegs>& slip_speed,
              const std::array<double, kNumLegs>& normal_force_N, SoleSlope plane = {},
              const std::array<SoleSlope, kNumLegs>& soles = {});
  /// Friction along the sole (contact frame x) and across it (y), what the MPC plans with.
  double mu() const { return mu_along_; }
  double mu_lateral() const { return mu_lateral_; }
  /// Slips counted since Setup (for logs and tests).
  int slips() const { return slips_; }

 private:
  FrictionEstimatorConfig config_;
  double nominal_ = 0.6;
  double slip_force_N_ = 0.0;  // slip_force_fraction m g / 2
  double mu_along_ = 0.6;    // along the sole: slips, kept above the slope along it
  double mu_lateral_ = 0.6;  // across it: the same slips, kept above the slope across it
  int slips_ = 0;
  std::array<double, kNumLegs> in_contact_s_{};
  std::array<int, kNumLegs> fast_ticks_{};
  std::array<double, kNumLegs> slid_m_{};  // distance slid in the current run of fast ticks
  std::array<bool, kNumLegs> slipped_this_stance_{};
};

}  // namespace hector::control
