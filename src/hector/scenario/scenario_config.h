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
#include <string>
#include <vector>

#include "hector/common/types.h"
#include "hector/common/visit.h"

namespace hector::scenario {

/// One rectangular slat (a box lying on the ground or on another slat).
struct SlatConfig {
  double x = 1.0;            // m, centre of the slat along W x
  double y = 0.0;            // m, centre along W y
  double z = 0.0;            // m, height of the slat's bottom face (stack slats with it)
  double yaw = 0.0;          // rad, rotation about W z
  double height = 0.02;      // m, thickness
  double depth = 0.1;        // m, size along the slat's x (walking direction)
  double width = 1.0;        // m, size along the slat's y
  bool loose = false;        // free body (can slide and tip) instead of fixed to the world
  double mass = 0.5;         // kg, only for loose slats

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("x", &x, "centre along W x [m]");
    a->Visit("y", &y, "centre along W y [m]");
    a->Visit("z", &z, "height of the bottom face [m] (stacking)", Range{0.0, 2.0});
    a->Visit("yaw", &yaw, "rotation about W z [rad]", Range{-3.2, 3.2});
    a->Visit("height", &height, "thickness [m]", Range{0.001, 0.5});
    a->Visit("depth", &depth, "size along the walking direction [m]", Range{0.005, 5.0});
    a->Visit("width", &width, "size across the walking direction [m]", Range{0.005, 10.0});
    a->Visit("loose", &loose, "free body instead of fixed to the world");
    a->Visit("mass", &mass, "mass of a loose slat [kg]", Range{0.001, 100.0});
  }
};

/// Inclined plane: flat run-up, incline up, top plateau, incline down (if descend).
struct SlopeConfig {
  double angle_deg = 18.0;       // deg, incline angle (SPEC section 10: 18 deg)
  double start_x = 1.0;          // m, where the incline starts along W x
  double length = 2.0;           // m, horizontal length of each incline
  double plateau_length = 1.0;   // m, flat top between the up and the down incline
  bool descend = true;           // add the downward incline after the plateau
  double width = 3.0;            // m, across the walking direction

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("angle_deg", &angle_deg, "incline angle [deg]", Range{-45.0, 45.0});
    a->Visit("start_x", &start_x, "start of the incline along W x [m]", Range{0.0, 100.0});
    a->Visit("length", &length, "horizontal length of each incline [m]", Range{0.1, 100.0});
    a->Visit("plateau_length", &plateau_length, "flat top length [m]", Range{0.0, 100.0});
    a->Visit("descend", &descend, "add the downward incline after the plateau");
    a->Visit("width", &width, "width across the walking direction [m]", Range{0.1, 100.0});
  }
};

/// Randomly placed slats (kind random_slats), drawn from terrain.seed.
struct RandomSlatsConfig {
  int count = 12;                                  // number of slats
  std::array<double, 2> x_range = {0.8, 4.0};      // m, slat centres along W x
  std::array<double, 2> y_range = {-0.3, 0.3};     // m, slat centres along W y
  std::array<double, 2> height_range = {0.01, 0.04};  // m, thickness
  std::array<double, 2> yaw_range = {-0.6, 0.6};   // rad
  double depth = 0.05;                             // m
  double width = 0.6;                              // m
  bool loose = true;                               // free bodies (SPEC: loose slats)
  double mass = 0.3;                               // kg per slat

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("count", &count, "number of slats", Range{0, 500});
    a->Visit("x_range", &x_range, "[min, max] of slat centres along W x [m]");
    a->Visit("y_range", &y_range, "[min, max] of slat centres along W y [m]");
    a->Visit("height_range", &height_range, "[min, max] thickness [m]", Range{0.001, 0.5});
    a->Visit("yaw_range", &yaw_range, "[min, max] yaw about W z [rad]", Range{-3.2, 3.2});
    a->Visit("depth", &depth, "size along the slat's x [m]", Range{0.005, 5.0});
    a->Visit("width", &width, "size along the slat's y [m]", Range{0.005, 10.0});
    a->Visit("loose", &loose, "free bodies instead of fixed to the world");
    a->Visit("mass", &mass, "mass of each loose slat [kg]", Range{0.001, 100.0});
  }
};

/// Seesaw: the support under one foot tilts sinusoidally about an axis along W x.
struct SeesawConfig {
  std::string foot = "left";     // which foot stands on the tilting board
  double amplitude_deg = 5.0;    // deg, peak tilt (SPEC section 10: +-5 deg)
  double frequency_hz = 0.5;     // Hz (SPEC section 10: 0.5 Hz)
  double size = 0.3;             // m, side of the square board

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("foot", &foot, "foot on the tilting board", Choices{{"left", "right"}});
    a->Visit("amplitude_deg", &amplitude_deg, "peak tilt [deg]", Range{0.0, 30.0});
    a->Visit("frequency_hz", &frequency_hz, "tilt frequency [Hz]", Range{0.0, 10.0});
    a->Visit("size", &size, "side of the square board [m]", Range{0.05, 2.0});
  }
};

/// Ground and obstacles. Only the parameters of the selected kind are used; slats listed in
/// `slats` are added for every kind (e.g. wet grass = flat, mu 0.4, plus random slats).
struct TerrainConfig {
  std::string kind = "flat";
  double mu = 1.0;     // friction coefficient of the ground and obstacles (sliding)
  int seed = -1;       // random_slats layout seed; -1 uses the scenario seed
  SlopeConfig slope;
  std::vector<SlatConfig> slats;  // fixed list of slats (kind slats, or extras)
  RandomSlatsConfig random_slats;
  SeesawConfig seesaw;

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("kind", &kind, "terrain type",
             Choices{{"flat", "slope", "slats", "random_slats", "seesaw"}});
    a->Visit("mu", &mu, "sliding friction coefficient of ground and obstacles",
             Range{0.01, 5.0});
    a->Visit("seed", &seed, "random_slats layout seed (-1: the scenario seed)", Range{-1, 1e9});
    a->Visit("slope", &slope, "kind slope: inclined plane");
    a->Visit("slats", &slats, "listed slats (kind slats; extra obstacles for any kind)");
    a->Visit("random_slats", &random_slats, "kind random_slats: random layout");
    a->Visit("seesaw", &seesaw, "kind seesaw: tilting board under one foot");
  }
};

/// Initial robot state (the plant is reset to a keyframe, then moved and turned).
struct InitialStateConfig {
  std::string keyframe = "stand";   // MJCF keyframe the joints and base start from
  Vec3 position = Vec3::Zero();     // m, added to the keyframe's trunk position p_WB (W)
  double yaw = 0.0;                 // rad, trunk heading about W z

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("keyframe", &keyframe, "MJCF keyframe to start from",
             Choices{{"stand", "crouch"}});
    a->Visit("position", &position, "offset added to the keyframe's trunk position, W [m]");
    a->Visit("yaw", &yaw, "initial trunk heading about W z [rad]", Range{-3.2, 3.2});
  }
};

/// One entry of the command script: held from t until the next entry (steps), or reached
/// linearly over ramp_s from the previous entry's values.
struct CommandEntry {
  double t = 0.0;          // s
  double vx = 0.0;         // m/s, forward velocity in the yaw frame Y
  double vy = 0.0;         // m/s, lateral velocity in Y
  double yaw_rate = 0.0;   // rad/s
  double height = 0.0;     // m, trunk height command; 0 keeps the nominal height
  std::string gait;        // gait name from config/gaits.yaml; empty keeps the current gait
  double ramp_s = 0.0;     // s, linear blend from the previous entry (0: step)

  template <typename Archive>
  void Visit(Archive* a) {
    a->VisitRequired("t", &t, "start time [s]", Range{0.0, 1e6});
    a->Visit("vx", &vx, "forward velocity in the yaw frame [m/s]", Range{-3.0, 3.0});
    a->Visit("vy", &vy, "lateral velocity in the yaw frame [m/s]", Range{-3.0, 3.0});
    a->Visit("yaw_rate", &yaw_rate, "yaw rate [rad/s]", Range{-6.0, 6.0});
    a->Visit("height", &height, "trunk height [m] (0: nominal)", Range{0.0, 2.0});
    a->Visit("gait", &gait, "gait name from config/gaits.yaml (empty: keep)");
    a->Visit("ramp_s", &ramp_s, "blend time from the previous entry [s] (0: step)",
             Range{0.0, 1e3});
  }
};

/// External wrench on a body for a time window (SPEC section 10 push tests).
struct DisturbanceConfig {
  double t = 0.0;                  // s, start
  double duration = 0.1;           // s
  std::string body = "trunk";      // MJCF body name
  Vec3 force = Vec3::Zero();       // N, in W, applied at the body's CoM
  Vec3 torque = Vec3::Zero();      // N m, in W

  template <typename Archive>
  void Visit(Archive* a) {
    a->VisitRequired("t", &t, "start time [s]", Range{0.0, 1e6});
    a->Visit("duration", &duration, "length of the push [s]", Range{0.0, 1e6});
    a->Visit("body", &body, "MJCF body the wrench acts on");
    a->Visit("force", &force, "force at the body's CoM, W [N]", Range{-1e4, 1e4});
    a->Visit("torque", &torque, "torque, W [N m]", Range{-1e4, 1e4});
  }
};

/// A payload held in the hands from t_pick to t_drop (SPEC sections 4 and 10).
struct PayloadConfig {
  double t_pick = 0.0;                              // s, the mass is attached
  double t_drop = 1e6;                              // s, the mass is released
  double mass = 1.0;                                // kg, m_o
  Vec3 r_o = Vec3(0.3, 0.0, 0.0);                   // m, payload CoM from trunk CoM, in B

  template <typename Archive>
  void Visit(Archive* a) {
    a->VisitRequired("t_pick", &t_pick, "time the payload is attached [s]", Range{0.0, 1e6});
    a->Visit("t_drop", &t_drop, "time the payload is released [s]", Range{0.0, 1e6});
    a->Visit("mass", &mass, "payload mass m_o [kg]", Range{0.0, 50.0});
    a->Visit("r_o", &r_o, "payload CoM from the trunk CoM, B [m]", Range{-2.0, 2.0});
  }
};

/// Control options of the run.
struct ControlConfig {
  std::string state_source = "estimator";   // what the controller sees
  std::vector<CommandEntry> commands;       // timed command script, sorted by t

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("state_source", &state_source, "state the controller uses",
             Choices{{"ground_truth", "estimator"}});
    a->Visit("commands", &commands, "timed command script (sorted by t)");
  }
};

/// Pass criteria (SPEC section 10). Every threshold is optional: none (null, ~) = not
/// checked. Metrics come from the plant's ground truth.
struct PassCriteria {
  bool must_not_fall = true;                    // a scenario fall fails the run
  std::optional<double> max_com_drift;          // m, horizontal CoM drift from its start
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
  std::optional<double> min_duration;           // s, must run at least this long balanced

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("must_not_fall", &must_not_fall, "a fall (SPEC section 10 definition) fails");
    a->Visit("max_com_drift", &max_com_drift, "max horizontal CoM drift [m]", Range{0.0, 100.0});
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
    a->Visit("min_duration", &min_duration, "must stay balanced at least this long [s]",
             Range{0.0, 1e6});
  }
};

/// A whole scenario (the `scenario` keys of a scenario YAML).
struct ScenarioConfig {
  std::string name;                  // short id, e.g. "walk"
  std::string description;           // one line for reports
  std::string robot = "humanoid";    // robot form
  std::string model_file;            // MJCF path; empty: models/hector_<robot>.xml
  TerrainConfig terrain;
  InitialStateConfig initial;
  double duration_s = 10.0;          // s, simulated time
  ControlConfig control;
  std::vector<DisturbanceConfig> disturbances;
  std::vector<PayloadConfig> payloads;
  int seed = 0;                      // seeds sensor noise and random terrain
  int log_decimation = 10;           // log one row every N control ticks
  PassCriteria pass;

  template <typename Archive>
  void Visit(Archive* a) {
    a->VisitRequired("name", &name, "short scenario id, e.g. walk");
    a->Visit("description", &description, "one-line description for reports");
    a->Visit("robot", &robot, "robot form", Choices{{"humanoid", "biped"}});
    a->Visit("model_file", &model_file, "MJCF file (empty: models/hector_<robot>.xml)");
    a->Visit("terrain", &terrain, "ground and obstacles");
    a->Visit("initial", &initial, "initial robot state");
    a->VisitRequired("duration_s", &duration_s, "simulated time [s]", Range{0.001, 1e5});
    a->Visit("control", &control, "state source and command script");
    a->Visit("disturbances", &disturbances, "external wrenches (pushes)");
    a->Visit("payloads", &payloads, "payload schedule (held masses)");
    a->Visit("seed", &seed, "seed of sensor noise and random terrain", Range{0, 1e9});
    a->Visit("log_decimation", &log_decimation, "CSV row every N control ticks",
             Range{1, 1e6});
    a->Visit("pass", &pass, "pass criteria (none = not checked)");
  }
};

}  // namespace hector::scenario
