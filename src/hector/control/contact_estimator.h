// Contact estimate of each foot (issue #13 item 3; SPEC sections 7-9), after the fusion of
// Bledt et al. 2018 (MIT Cheetah 3), kept simple: three cues and a few explicit rules.
//
// Cues, each a log-odds term, summed into `probability`:
//   schedule  the gait's prior: ~1 in the middle of a scheduled stance, ~0 in the middle of a
//             swing, 0.5 at the phase edges (width schedule_phase_width, in phase units);
//   height    the foot's height above the ground reference (below contact_height: down);
//   speed     the foot's vertical speed (below contact_speed: still);
//   force     the torque-implied normal force (FootForceFromTorques, its W z component) against
//             contact_force_fraction of the robot's weight share m g / 2.
// Decisions (the state is the foot's `contact`; hysteresis comes from the rules themselves: a
// contact ends only by the schedule, a force-based touchdown needs its cue for debounce_ticks
// consecutive ticks, and a swing foot never touches down on height alone):
//   late touchdown   a scheduled stance begins only once the foot is down: height below
//                    contact_height, or force above the threshold with the foot still (for
//                    debounce_ticks), or max_touchdown_delay after the scheduled touchdown;
//   early touchdown  a swing foot past early_min_phase whose fused probability exceeds
//                    early_probability with the force above the threshold (for debounce_ticks)
//                    is in contact before the schedule, and stays so through the scheduled
//                    stance that follows;
//   liftoff          follows the schedule, but waits while the other foot is not in contact.
// The ground reference for the height cue is the ground the owner expects under the foot
// (FootObservation::expected_ground_W, the ground plane estimate) when given, else the other
// foot's ground while it is in contact ("within contact_height of the stance foot"), else this
// foot's own last ground. On a downslope the stance foot is higher than the ground ahead: a
// swing foot measured from it counted as down 2-6 cm above the ramp, stance began in the air,
// and the foot fell 2-5 cm backwards under the stance force before it landed (issue #14).
// With detection false, contact is the schedule (no waiting, no early contact).
//
// Trust for the state estimator: 0 out of contact; in contact it rises linearly from 0 over
// trust_rise_time after the touchdown, falls linearly to 0 over the last trust_fall_time of a
// scheduled stance, is liftoff_wait_trust while a foot is held past its scheduled liftoff, and
// is scaled down when the foot moves (slip: |v_WF| above slip_speed, 0 at twice slip_speed).
// ground_height_W follows the foot's height with time constant ground_time_constant while the
// trust is 1 (firm contact), and is set at each touchdown.
//
// Frames and units: W world (z up), m, m/s, N, s. Update() does not allocate.
#pragma once

#include <array>
#include <limits>

#include "hector/common/types.h"
#include "hector/common/visit.h"
#include "hector/model/robot_model.h"

namespace hector::control {

/// Contact estimator settings (config/controller.yaml, group contact).
struct ContactEstimatorConfig {
  /// false: contact = schedule (no late or early touchdown, no waiting liftoff)
  bool detection = true;
  double schedule_phase_width = 0.1;  // phase units, width of the prior's edges
  double contact_height = 0.01;       // m, foot above the ground reference counted as down
  double height_scale = 0.0025;       // m, one log-odds unit of the height cue
  double contact_speed = 0.1;         // m/s, |v_WF z| below which the foot counts as still
  double speed_scale = 0.05;          // m/s, one log-odds unit of the speed cue
  double contact_force_fraction = 0.25;  // of m g / 2: normal force counted as contact
  double force_scale_fraction = 0.1;  // of m g / 2: one log-odds unit of the force cue
  double max_touchdown_delay = 0.08;  // s, a late foot counts as down after this long
  bool early_touchdown = true;        // a swing foot may touch down before the schedule
  double early_min_phase = 0.7;       // swing phase from which an early touchdown may count
  double early_probability = 0.95;    // fused probability needed for an early touchdown
  int debounce_ticks = 3;             // consecutive ticks a force-based touchdown cue must hold
  double trust_rise_time = 0.15;      // s, trust 0 -> 1 after a touchdown
  double trust_fall_time = 0.04;      // s, trust 1 -> 0 before the scheduled liftoff
  double liftoff_wait_trust = 0.25;   // trust of a foot held down past its scheduled liftoff
  double slip_speed = 0.25;           // m/s, foot speed above which trust falls (0: off)
  double ground_time_constant = 0.02; // s, low pass of ground_height_W in firm contact
  /// kg, the robot's mass (set from the model by the owner, not a config key)
  double robot_mass = 0.0;

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("detection", &detection,
             "estimate contact (late and early touchdown, liftoff waits for the other foot); "
             "false: contact is the schedule");
    a->Visit("schedule_phase_width", &schedule_phase_width,
             "width of the schedule prior's transitions [phase]", Range{1e-3, 0.5});
    a->Visit("contact_height", &contact_height,
             "foot height above the ground counted as touchdown [m]", Range{0, 0.2});
    a->Visit("height_scale", &height_scale, "height cue: metres per log-odds unit [m]",
             Range{1e-4, 0.1});
    a->Visit("contact_speed", &contact_speed,
             "vertical foot speed below which the foot counts as still [m/s]", Range{0, 5});
    a->Visit("speed_scale", &speed_scale, "speed cue: m/s per log-odds unit [m/s]",
             Range{1e-3, 5});
    a->Visit("contact_force_fraction", &contact_force_fraction,
             "normal force counted as contact, fraction of half the robot's weight",
             Range{0, 2});
    a->Visit("force_scale_fraction", &force_scale_fraction,
             "force cue: fraction of half the weight per log-odds unit", Range{1e-3, 2});
    a->Visit("max_touchdown_delay", &max_touchdown_delay,
             "a late foot counts as down after this long [s]", Range{0, 1});
    a->Visit("early_touchdown", &early_touchdown,
             "a swing foot that is down and loaded touches down before the schedule");
    a->Visit("early_min_phase", &early_min_phase,
             "swing phase from which an early touchdown may count", Range{0, 1});
    a->Visit("early_probability", &early_probability,
             "fused contact probability needed for an early touchdown", Range{0.5, 1});
    a->Visit("debounce_ticks", &debounce_ticks,
             "ticks a force-based touchdown cue must hold", Range{1, 100});
    a->Visit("trust_rise_time", &trust_rise_time, "trust ramp after a touchdown [s]",
             Range{0, 1});
    a->Visit("trust_fall_time", &trust_fall_time,
             "trust ramp before a scheduled liftoff [s]", Range{0, 1});
    a->Visit("liftoff_wait_trust", &liftoff_wait_trust,
             "trust of a foot held down past its scheduled liftoff", Range{0, 1});
    a->Visit("slip_speed", &slip_speed,
             "stance foot speed above which trust falls, 0 at twice it [m/s] (0: off)",
             Range{0, 10});
    a->Visit("ground_time_constant", &ground_time_constant,
             "low pass of the ground height in firm contact [s]", Range{0, 10});
  }
};

/// What the estimator is told about one foot this tick.
struct FootObservation {
  bool scheduled_contact = true;  // the gait schedule says stance now
  double phase = 0.0;             // 0..1, progress in the current scheduled phase
  double phase_duration = 0.0;    // s, duration of that phase (stance or swing); 0 standing
  Vec3 p_WF = Vec3::Zero();       // m, foot contact point in W (state estimate + kinematics)
  Vec3 v_WF = Vec3::Zero();       // m/s, its velocity in W
  Vec3 f_W = Vec3::Zero();        // N, ground force on the foot implied by the joint torques
  /// m, the ground's height under the foot as the owner expects it (the ground plane estimate
  /// at the foot's xy); NaN: none, the height cue then measures from the other foot's ground
  double expected_ground_W = std::numeric_limits<double>::quiet_NaN();
};

/// The estimate of one foot this tick.
struct FootContact {
  bool contact = true;            // the foot is in contact (what stance/swing logic uses)
  double probability = 1.0;       // 0..1, fused probability of contact from the cues
  double trust = 1.0;             // 0..1, how much the state estimator may trust this foot
  bool touchdown = false;         // contact began this tick
  bool liftoff = false;           // contact ended this tick
  double ground_height_W = 0.0;   // m, height of the ground under this foot (last contact)
  bool early = false;             // in contact before its scheduled stance (early touchdown)
  double late_s = 0.0;            // s, since the scheduled touchdown while not down (else 0)
  double height = 0.0;            // m, foot above the ground reference of the height cue
};

/// Contact estimate of both feet (see the file comment). Setup, then Reset when contacts are
/// known (balance entry), then one Update per control tick.
class ContactEstimator {
 public:
  /// Stores the config; dt [s] is the control period. HECTOR_DEMAND: dt > 0 and, with
  /// detection on, config.robot_mass > 0.
  void Setup(const ContactEstimatorConfig& config, double dt);
  /// Starts from known contacts (a foot in contact is firm: trust 1) and foot positions [m, W].
  void Reset(const std::array<bool, kNumLegs>& contact, const std::array<Vec3, kNumLegs>& p_WF);
  /// One tick: the observations of both feet in, their estimates out. No heap allocation.
  void Update(const std::array<FootObservation, kNumLegs>& obs,
              std::array<FootContact, kNumLegs>* out);

  const ContactEstimatorConfig& config() const { return config_; }
  /// The normal force [N] counted as contact (contact_force_fraction of m g / 2).
  double contact_force() const { return force_on_; }

 private:
  // log-odds of contact from the schedule, height, speed and force cues
  double FusedLogOdds(const FootObservation& o, double height) const;

  struct FootState {
    bool contact = true;
    bool early = false;             // contact began before its scheduled stance
    bool late_active = false;       // the scheduled stance has begun without contact
    double time_in_contact = 0.0;   // s
    double late_s = 0.0;            // s
    int cue_ticks = 0;              // consecutive ticks of the force-based touchdown cue
    double ground_height_W = 0.0;   // m
  };

  ContactEstimatorConfig config_;
  double dt_ = 1e-3;
  double force_on_ = 0.0;      // N
  double force_scale_ = 1.0;   // N
  std::array<FootState, kNumLegs> feet_;
};

/// Ground force on the foot [N, W] implied by the leg's joint torques tau [N m] (the torque
/// the actuators applied, minus the leg's own gravity torque), least squares through J_B^T.
/// The foot is a line contact (SPEC section 5: no moment about the foot's x axis), so the
/// unknowns are the force and the foot-frame moments M_y, M_z: 5 equations
/// tau - g(q) = -J_W^T [F_W; R_WF (0, M_y, M_z)] with J_W = blockdiag(R_WB, R_WB) J_B (the
/// stance-leg law of stance_leg.h inverted), solved by damped least squares. q: the leg's
/// joint angles [rad], R_WB: trunk orientation. The swing leg's own acceleration is not
/// modelled: in the air the result is minus the force the leg pushes with. No heap.
Vec3 FootForceFromTorques(const model::RobotModel& model, int leg, const Vec5& q,
                          const Vec5& tau, const Mat3& R_WB);

}  // namespace hector::control
