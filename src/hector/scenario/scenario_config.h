// Scenario data model (SPEC section 10, STYLE.md section 8): a scenario YAML is a full
// description of one experiment: robot form and model, terrain, initial state, timed command
// script, disturbances, payload schedule, duration, seed, state source and pass criteria.
// The structs are plain data with defaults and one Visit() each; the io/ archives load, dump,
// override (--set) and document them (scenarios/README.md lists every key).
//
// Frames and units (STYLE.md section 3): positions and forces in the world frame W, SI units,
// angles in rad unless the name says _deg. Times t are seconds from the start of the run.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hector/common/types.h"
#include "hector/common/visit.h"
#include "hector/control/payload_estimator.h"
#include "hector/estimation/base_state.h"
#include "hector/gait/gait_scheduler.h"
#include "hector/sim/disturbance_config.h"
#include "hector/sim/payload_config.h"
#include "hector/sim/terrain_config.h"

namespace hector::scenario {

/// Robot form (robot): the humanoid with arms or the biped without (SPEC section 3); names the
/// default model file models/hector_<name>.xml.
enum class RobotForm { kHumanoid, kBiped };
inline constexpr EnumName<RobotForm> kRobotFormNames[] = {{RobotForm::kHumanoid, "humanoid"},
                                                          {RobotForm::kBiped, "biped"}};
/// Name table of RobotForm (common/visit.h).
constexpr std::span<const EnumName<RobotForm>> EnumNames(RobotForm) { return kRobotFormNames; }

/// MJCF keyframe a run starts from (initial.keyframe); the name is the keyframe's name in the
/// robot models.
enum class InitialKeyframe { kStand, kCrouch };
inline constexpr EnumName<InitialKeyframe> kInitialKeyframeNames[] = {
    {InitialKeyframe::kStand, "stand"}, {InitialKeyframe::kCrouch, "crouch"}};
/// Name table of InitialKeyframe (common/visit.h).
constexpr std::span<const EnumName<InitialKeyframe>> EnumNames(InitialKeyframe) {
  return kInitialKeyframeNames;
}

/// Initial robot state (the plant is reset to a keyframe, then moved and turned).
struct InitialStateConfig {
  InitialKeyframe keyframe = InitialKeyframe::kStand;  // joints and base start from it
  Vec3 position = Vec3::Zero();     // m, added to the keyframe's trunk position p_WB (W)
  double yaw = 0.0;                 // rad, trunk heading about W z

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("keyframe", &keyframe, "MJCF keyframe to start from");
    a->Visit("position", &position, "offset added to the keyframe's trunk position, W [m]");
    a->Visit("yaw", &yaw, "initial trunk heading about W z [rad]", Range{-3.2, 3.2});
  }
};

/// Hand targets of a command script entry (key `hands`, humanoid form): Cartesian positions
/// of the hand sites in the trunk frame B [m], per hand; a hand not named keeps its target.
/// The hand moves there over ramp_s (default: the entry's ramp_s; a quintic blend from where
/// its target was at the entry's t), then holds; before any entry names it, a hand holds its
/// nominal pose.
struct HandTargets {
  std::optional<Vec3> left;   // m, p_BE of the left hand, B
  std::optional<Vec3> right;  // m, p_BE of the right hand, B
  std::optional<double> ramp_s;  // s, the hands' blend time (none: the entry's ramp_s)

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("left", &left, "left hand target p_BE in the trunk frame B [m]", Range{-2.0, 2.0});
    a->Visit("right", &right, "right hand target p_BE in the trunk frame B [m]",
             Range{-2.0, 2.0});
    a->Visit("ramp_s", &ramp_s, "hands' blend time [s] (none: the entry's ramp_s)",
             Range{0.0, 1e3});
  }
};

/// One entry of the command script: held from t until the next entry (steps), or reached
/// linearly over ramp_s from the previous entry's values. Hand targets (`hands`) persist until
/// a later entry names that hand again.
struct CommandEntry {
  double t = 0.0;          // s
  double vx = 0.0;         // m/s, forward velocity in the yaw frame Y
  double vy = 0.0;         // m/s, lateral velocity in Y
  double yaw_rate = 0.0;   // rad/s
  double height = 0.0;     // m, trunk height command; 0 keeps the nominal height
  std::optional<gait::GaitId> gait;  // a gait of config/gaits.yaml; none keeps the current one
  double ramp_s = 0.0;     // s, linear blend from the previous entry (0: step)
  HandTargets hands;       // hand targets in B (none named: the hands keep theirs)

  template <typename Archive>
  void Visit(Archive* a) {
    a->VisitRequired("t", &t, "start time [s]", Range{0.0, 1e6});
    a->Visit("vx", &vx, "forward velocity in the yaw frame [m/s]", Range{-3.0, 3.0});
    a->Visit("vy", &vy, "lateral velocity in the yaw frame [m/s]", Range{-3.0, 3.0});
    a->Visit("yaw_rate", &yaw_rate, "yaw rate [rad/s]", Range{-6.0, 6.0});
    a->Visit("height", &height, "trunk height [m] (0: nominal)", Range{0.0, 2.0});
    a->Visit("gait", &gait, "gait of config/gaits.yaml from t on (none: keep the current one)");
    a->Visit("ramp_s", &ramp_s, "blend time from the previous entry [s] (0: step)",
             Range{0.0, 1e3});
    a->Visit("hands", &hands,
             "hand targets in the trunk frame B, {left: [x,y,z], right: [x,y,z], ramp_s} [m, s], "
             "reached over ramp_s (quintic) and held until named again");
  }
};

/// A payload held in the hands from t_pick to t_drop (SPEC sections 4 and 10), a MuJoCo body
/// in the scene (sim/payload.h). Entries are used in time order and may not overlap
/// (ValidatePayloads, scenario/payloads.h).
struct PayloadConfig {
  double t_pick = 0.0;                              // s, the mass is attached
  double t_drop = 1e6;                              // s, the mass is released
  double mass = 1.0;                                // kg, m_o
  Vec3 r_o = Vec3(0.3, 0.0, 0.0);                   // m, payload CoM from trunk CoM, in B
  sim::PayloadShape shape = sim::PayloadShape::kBox;
  Vec3 size = Vec3(0.15, 0.15, 0.15);               // m, box edges; ball diameter in x
  std::optional<Vec3> position;                     // m, W: rests there from t = 0
  std::vector<Vec2> mass_profile;                   // (t [s], mass [kg]) while held

  template <typename Archive>
  void Visit(Archive* a) {
    a->VisitRequired("t_pick", &t_pick, "time the payload is attached [s]", Range{0.0, 1e6});
    a->Visit("t_drop", &t_drop, "time the payload is released [s]", Range{0.0, 1e6});
    a->Visit("mass", &mass, "payload mass m_o [kg]", Range{0.0, 50.0});
    a->Visit("r_o", &r_o, "payload CoM from the trunk CoM, B [m]", Range{-2.0, 2.0});
    a->Visit("shape", &shape, "payload body: box | ball");
    a->Visit("size", &size, "box edge lengths, ball diameter in x [m]", Range{0.01, 2.0});
    a->Visit("position", &position,
             "W start position of a resting payload [m] (none: handed over at t_pick)",
             Range{-100.0, 100.0});
    a->Visit("mass_profile", &mass_profile,
             "held mass over time, [t s, mass kg] breakpoints sorted by t (none: constant)");
  }
};

/// Control options of the run.
struct ControlConfig {
  // the trunk state the controller runs on: the state estimator (what a robot has), or the
  // simulator's ground truth for comparisons (`--set control.state_source=ground_truth`)
  estimation::StateSourceKind state_source = estimation::StateSourceKind::kEstimator;
  // the payload the controller uses: the payloads[] entries' times and masses, or the online
  // estimate from the arm torques (the plant still builds and attaches the entries' bodies)
  control::PayloadSource payload_source = control::PayloadSource::kScenario;
  std::vector<CommandEntry> commands;       // timed command script, sorted by t

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("state_source", &state_source,
             "trunk state the controller runs on: estimator | ground_truth (simulator only)");
    a->Visit("payload_source", &payload_source,
             "payload the controller uses: scenario (payloads[] times and masses) | estimated "
             "(online, from the arm torques; no mass or time from the scenario)");
    a->Visit("commands", &commands, "timed command script (sorted by t)");
  }
};

/// Pass criteria (SPEC section 10). Every threshold is optional: none (null, ~) = not
/// checked. Metrics come from the plant's ground truth.
struct PassCriteria {
  bool must_not_fall = true;                    // a scenario fall fails the run
  std::optional<double> max_com_drift;          // m, horizontal CoM drift from its start
  double drift_start_time = 0.0;                // s, the CoM drift is measured from here on
  std::optional<double> max_recovery_error;     // m, CoM distance allowed after recovery_time
  std::optional<double> recovery_time;          // s after each disturbance ends
  std::optional<double> max_foot_slip;          // m, stance foot displacement
  std::optional<double> target_speed;           // m/s; none: mean commanded vx over the window
  std::optional<double> speed_tolerance;        // m/s, |mean speed - target|
  std::array<double, 2> speed_window = {3.0, 1e6};  // s, [t0, t1] of the speed average
  std::optional<double> max_lateral_drift;      // m, |y| deviation from the commanded path
  std::optional<double> max_heading_error;      // rad, final heading error
  std::optional<double> yaw_rate_rmse;          // rad/s, per hold of the yaw-rate command
  double yaw_rate_settle_s = 1.0;               // s excluded at the start of each hold
  std::optional<double> torque_fraction;        // commanded |tau| / peak before saturation
  std::optional<double> saturation_fraction;    // fraction of ticks with a saturated joint
  std::optional<double> reach_x;                // m, trunk must reach this W x ("crosses")
  // crosses (SPEC section 10): the trunk passes the end of the terrain field
  // (sim::TerrainFieldEndX) plus cross_margin within duration_s, before any fall
  bool cross = false;
  double cross_margin = 0.5;                    // m past the end of the terrain field
  std::optional<double> min_duration;           // s, must run at least this long balanced
  // every dropped payload ends resting on a scene object of this type (terrain.objects):
  // touching it and moving with it (within payload_rest_speed)
  std::optional<sim::SceneObjectType> payload_rests_on;
  double payload_rest_speed = 0.05;             // m/s, |v_payload - v_object| at the end

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("must_not_fall", &must_not_fall, "a fall (SPEC section 10 definition) fails");
    a->Visit("max_com_drift", &max_com_drift, "max horizontal CoM drift [m]", Range{0.0, 100.0});
    a->Visit("drift_start_time", &drift_start_time,
             "time from which the CoM drift is measured [s] (after the stand-up)",
             Range{0.0, 1e6});
    a->Visit("max_recovery_error", &max_recovery_error,
             "max CoM error after recovery_time [m]", Range{0.0, 100.0});
    a->Visit("recovery_time", &recovery_time, "time to recover after a push ends [s]",
             Range{0.0, 100.0});
    a->Visit("max_foot_slip", &max_foot_slip, "max stance foot slip [m]", Range{0.0, 100.0});
    a->Visit("target_speed", &target_speed,
             "expected mean forward speed [m/s] (none: mean commanded vx)", Range{-3.0, 3.0});
    a->Visit("speed_tolerance", &speed_tolerance, "allowed |mean speed - target| [m/s]",
             Range{0.0, 10.0});
    a->Visit("speed_window", &speed_window, "[t0, t1] of the speed average [s]",
             Range{0.0, 1e6});
    a->Visit("max_lateral_drift", &max_lateral_drift, "max lateral drift [m]",
             Range{0.0, 100.0});
    a->Visit("max_heading_error", &max_heading_error, "max heading error [rad]",
             Range{0.0, 10.0});
    a->Visit("yaw_rate_rmse", &yaw_rate_rmse, "max yaw-rate RMSE per hold [rad/s]",
             Range{0.0, 10.0});
    a->Visit("yaw_rate_settle_s", &yaw_rate_settle_s,
             "time excluded at the start of each yaw-rate hold [s]", Range{0.0, 100.0});
    a->Visit("torque_fraction", &torque_fraction,
             "max commanded |tau| / peak torque, before saturation", Range{0.0, 10.0});
    a->Visit("saturation_fraction", &saturation_fraction,
             "max fraction of ticks with a saturated command", Range{0.0, 1.0});
    a->Visit("reach_x", &reach_x, "trunk must reach this W x [m] (crossing)", Range{-1e3, 1e3});
    a->Visit("cross", &cross,
             "trunk must pass the end of the terrain field plus cross_margin within duration_s "
             "(slope, slats, random_slats, wet_grass)");
    a->Visit("cross_margin", &cross_margin, "distance past the end of the terrain field [m]",
             Range{0.0, 100.0});
    a->Visit("min_duration", &min_duration, "must stay balanced at least this long [s]",
             Range{0.0, 1e6});
    a->Visit("payload_rests_on", &payload_rests_on,
             "every dropped payload ends on a scene object of this type: table | conveyor");
    a->Visit("payload_rest_speed", &payload_rest_speed,
             "largest payload speed relative to that object at the end [m/s]", Range{0, 10});
  }
};

/// A trial set (trials): the scenario runs once per value of one key, each trial the scenario
/// with `--set key=value` and everything else the same (SPEC section 10 "several seeds";
/// scenario/trials.h). The set passes when at least min_pass_fraction of its trials pass.
/// No key and no values: one run.
struct TrialsConfig {
  std::string key;                  // a key --set accepts (terrain.random_seed, sim.seed, ...)
  std::vector<std::string> values;  // one trial per value, YAML scalars as written
  double min_pass_fraction = 1.0;   // share of the trials that must pass, in [0, 1]

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("key", &key,
             "key each trial sets, as --set takes it (e.g. terrain.random_seed); never a key "
             "of the controller's tuning (mpc, gains, gaits, controller, estimator, fixture); "
             "empty: one run");
    a->Visit("values", &values, "the key's value of each trial (scalars; one trial each)");
    a->Visit("min_pass_fraction", &min_pass_fraction,
             "share of the trials that must pass for the scenario to pass", Range{0.0, 1.0});
  }
};

/// A whole scenario (the `scenario` keys of a scenario YAML).
struct ScenarioConfig {
  std::string name;                  // short id, e.g. "walk"
  std::string description;           // one line for reports
  RobotForm robot = RobotForm::kHumanoid;
  std::string model_file;            // MJCF path; empty: models/hector_<robot>.xml
  sim::TerrainConfig terrain;
  InitialStateConfig initial;
  double duration_s = 10.0;          // s, simulated time
  ControlConfig control;
  std::vector<sim::Disturbance> disturbances;  // the plant's pushes (sim/disturbance_config.h)
  std::vector<PayloadConfig> payloads;
  int seed = 0;                      // sensor-noise seed; 0 keeps sim.seed
  int log_decimation = 10;           // log one row every N control ticks
  // s, [t0, t1] of the force and moment figure (plots.h); none: a window chosen from the log
  std::optional<std::array<double, 2>> plot_window;
  PassCriteria pass;
  TrialsConfig trials;               // none: one run

  template <typename Archive>
  void Visit(Archive* a) {
    a->VisitRequired("name", &name, "short scenario id, e.g. walk");
    a->Visit("description", &description, "one-line description for reports");
    a->Visit("robot", &robot, "robot form");
    a->Visit("model_file", &model_file, "MJCF file (empty: models/hector_<robot>.xml)");
    a->Visit("terrain", &terrain, "ground and obstacles");
    a->Visit("initial", &initial, "initial robot state");
    a->VisitRequired("duration_s", &duration_s, "simulated time [s]", Range{0.001, 1e5});
    a->Visit("control", &control, "state source and command script");
    a->Visit("disturbances", &disturbances, "external wrenches (pushes)");
    a->Visit("payloads", &payloads, "payload schedule (held masses)");
    a->Visit("seed", &seed,
             "seed of the plant's sensor noise (IMU, encoders, VIO); 0 keeps sim.seed. The "
             "random slat layout has its own terrain.random_seed",
             Range{0, 1e9});
    a->Visit("log_decimation", &log_decimation, "CSV row every N control ticks",
             Range{1, 1e6});
    a->Visit("plot_window", &plot_window,
             "[t0, t1] of the force and moment figure forces.png [s], t0 < t1 (none: 3 s "
             "from the log, at the first push or payload pick, else mid-run)",
             Range{0.0, 1e6});
    a->Visit("pass", &pass, "pass criteria (none = not checked)");
    a->Visit("trials", &trials,
             "run the scenario once per value of one key (out/<name>/trial_<value>/)");
  }
};

}  // namespace hector::scenario
