#include "hector/hw/soak.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "hector/common/rotation.h"
#include "hector/control/fsm/fsm.h"
#include "hector/hw/udp_robot.h"
#include "hector/scenario/closed_loop.h"

namespace hector::hw {
namespace {

constexpr const char* kSoakFaultNames[kNumSoakFaults] = {
    "loss",      "burst",       "delay",         "reorder",          "duplicate",
    "corrupt",   "short_outage", "long_outage",  "imu_spike",        "stuck_encoder",
    "velocity_glitch", "torque_loss", "nan_command", "limit_command"};

// a pending check: damping must be active at tick `deadline`
struct OutageCheck {
  std::int64_t deadline = -1;
  bool robot_side = false;  // the robot's watchdog (command link) or the controller (state)
};

}  // namespace

const char* SoakFaultName(SoakFault fault) {
  return kSoakFaultNames[static_cast<int>(fault)];
}

bool SoakPassed(const SoakCounts& c) {
  return c.controller_bad_commands == 0 && c.unsafe_reaching_plant == 0 &&
         c.long_outages_undamped == 0;
}

SoakCounts RunSoak(const scenario::RunConfig& config, const SoakOptions& options,
                   std::FILE* progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  // the scenario's robot, terrain and configs; the soak commands the robot itself, and
  // timed disturbances would repeat after every reset (the plant's clock restarts)
  scenario::RunConfig cfg = config;
  cfg.scenario.disturbances.clear();
  cfg.scenario.payloads.clear();
  scenario::ClosedLoopOptions loop_options;
  loop_options.record = false;
  scenario::PlantSide plant_side(cfg, loop_options);
  sim::MujocoPlant& plant = plant_side.plant();
  const model::RobotModel& model = plant.robot_model();
  const double dt = plant.control_period();
  const int n = plant.num_joints();

  // the link: two loopback sockets, faults on both directions and on the sensors
  LinkFaultConfig state_config, command_config;
  state_config.seed = options.seed * 2 + 1;
  command_config.seed = options.seed * 2 + 2;
  FaultInjector state_faults(state_config), command_faults(command_config);
  SensorFaultInjector sensor_faults;
  UdpSocket robot_socket("127.0.0.1", 0);
  UdpRobotOptions robot_options;
  robot_options.lockstep = true;
  robot_options.control_period = dt;
  robot_options.state_timeout_s = 0.002;  // loopback in one thread: there now, or lost
  robot_options.lost_after_s = std::numeric_limits<double>::infinity();
  robot_options.bind_host = "127.0.0.1";
  UdpRobot robot(UdpAddress{"127.0.0.1", robot_socket.local_port()}, robot_options,
                 &command_faults, nullptr);
  robot_socket.SetPeer("127.0.0.1", robot.socket().local_port());
  RobotServerOptions server_options = options.server;
  server_options.lockstep = true;
  server_options.command_timeout_s = 0.002;
  server_options.controller_lost_s = std::numeric_limits<double>::infinity();
  RobotServer server(&plant_side, &robot_socket, server_options, &state_faults, &sensor_faults);
  scenario::ControlSide control(cfg, model, dt, scenario::PoseOf(plant), nullptr, loop_options);
  const std::array<JointSafetyLimits, kMaxJoints> limits = SafetyLimitsOf(model);
  const double max_age_s = cfg.controller.max_state_age_s;
  const auto watchdog_ticks =
      static_cast<std::int64_t>(std::llround(server_options.safety.watchdog_s / dt));
  const auto age_ticks = static_cast<std::int64_t>(std::llround(max_age_s / dt));

  std::mt19937 rng(static_cast<std::uint32_t>(options.seed));
  const auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };

  SoakCounts counts;
  std::vector<double> recoveries;
  recoveries.reserve(static_cast<std::size_t>(options.duration_s) + 16);
  counts.events.reserve(static_cast<std::size_t>(options.duration_s) + 16);
  std::vector<OutageCheck> checks;
  checks.reserve(64);
  robot::Sensors sensors;
  robot::JointCommand command;
  control::OperatorCommand op;
  const auto ticks = static_cast<std::int64_t>(std::llround(options.duration_s / dt));
  const auto fault_every = static_cast<std::int64_t>(std::llround(options.fault_interval_s / dt));
  const auto first_fault = static_cast<std::int64_t>(std::llround(options.first_fault_s / dt));
  const std::int64_t settle_ticks = 60;  // after an event, before the reset (checks complete)
  SoakFaultRecord last_fault;
  std::array<SoakFaultRecord, 3> earlier{};  // the faults before last_fault, latest first
  bool recovering = false;
  std::int64_t event_tick = -1, reset_tick = -1;
  int bad_command = -1;  // the bad command to inject this tick (SoakFault), -1: none

  for (std::int64_t tick = 0; tick < ticks; ++tick) {
    const double t = server.robot_time();

    // one fault per interval, while not recovering
    if (!recovering && tick >= first_fault && (tick - first_fault) % fault_every == 0) {
      const auto fault = static_cast<SoakFault>(pick(0, kNumSoakFaults - 1));
      ++counts.faults[static_cast<int>(fault)];
      // link faults hit the states, the commands or (outages) both
      const int direction = pick(0, 2);  // 0 states, 1 commands, 2 both
      FaultInjector& one = direction == 1 ? command_faults : state_faults;
      const int joint = pick(0, n - 1);
      for (int k = static_cast<int>(earlier.size()) - 1; k > 0; --k) earlier[k] = earlier[k - 1];
      earlier[0] = last_fault;
      last_fault = SoakFaultRecord{};
      last_fault.kind = static_cast<int>(fault);
      last_fault.t_s = t;
      last_fault.direction = direction;
      // the fault's size, drawn here so the record keeps it
      const auto count = [&](int lo, int hi) { return last_fault.count = pick(lo, hi); };
      const auto ticks_of = [&](int lo, int hi) { return last_fault.duration_s = dt * pick(lo, hi); };
      switch (fault) {
        case SoakFault::kLoss: one.DropNext(count(1, 1)); break;
        case SoakFault::kBurst: one.DropNext(count(2, 4)); break;
        case SoakFault::kDelay: {
          const int k = count(1, 5);
          one.DelayNext(k, ticks_of(1, 3));
          break;
        }
        case SoakFault::kReorder: one.ReorderNext(count(1, 1)); break;
        case SoakFault::kDuplicate: one.DuplicateNext(count(1, 5)); break;
        case SoakFault::kCorrupt: one.CorruptNext(count(1, 3)); break;
        case SoakFault::kShortOutage:
        case SoakFault::kLongOutage: {
          const double d = fault == SoakFault::kShortOutage ? ticks_of(2, 4) : ticks_of(15, 40);
          if (direction != 1) state_faults.StartOutage(t, d);
          // the command link's clock is the controller's estimate of the robot time (the
          // last state's + one period): half a tick early, so rounding cannot let the first
          // command of the outage through
          if (direction != 0) command_faults.StartOutage(t - 0.5 * dt, d);
          if (fault == SoakFault::kLongOutage) {
            ++counts.long_outages;
            // commands lost: the robot's watchdog; states lost: the controller's state age
            if (direction != 0) checks.push_back({tick + watchdog_ticks + 2, true});
            if (direction != 1) checks.push_back({tick + age_ticks + 2, false});
          }
          break;
        }
        case SoakFault::kImuSpike: sensor_faults.StartImuSpike(t, ticks_of(2, 4)); break;
        case SoakFault::kStuckEncoder:
          last_fault.joint = joint;
          sensor_faults.StartStuckEncoder(joint, t, ticks_of(5, 20));
          break;
        case SoakFault::kVelocityGlitch:
          last_fault.joint = joint;
          sensor_faults.StartVelocityGlitch(joint, t, ticks_of(2, 4));
          break;
        case SoakFault::kTorqueLoss:
          last_fault.joint = joint;
          sensor_faults.StartTorqueLoss(joint, t, ticks_of(5, 20));
          break;
        case SoakFault::kNanCommand:
        case SoakFault::kLimitCommand: bad_command = static_cast<int>(fault); break;
      }
    }

    // robot: this tick's state; controller: its tick on what arrived
    server.SendState();
    robot.Advance();
    robot.ReadSensors(&sensors);
    const bool walking = static_cast<std::int64_t>(t / options.phase_s) % 2 == 1;
    op.vx = walking ? options.walk_speed : 0.0;
    op.yaw_rate = walking ? options.walk_yaw_rate : 0.0;
    op.gait = walking ? gait::GaitId::kWalk : gait::GaitId::kStanding;
    control.SetOperatorCommand(op);
    scenario::TickInfo info;
    if (!control.Compute(sensors, &command, &info)) {
      // the state source gave up: a damping event like any other
      command = robot::JointCommand{};
      for (int j = 0; j < n; ++j) command.kd(j) = cfg.controller.damping_kd;
    }
    // the controller's own output, before anything robot-side
    if (CheckCommand(command, n, limits, server_options.safety) != CommandCheck::kOk) {
      ++counts.controller_bad_commands;
    }
    // bad commands on purpose, between the controller and the link
    if (bad_command >= 0) {
      const int j = pick(0, n - 1);
      last_fault.joint = j;
      if (bad_command == static_cast<int>(SoakFault::kNanCommand)) {
        command.tau_ff(j) = std::numeric_limits<double>::quiet_NaN();
      } else {
        command.tau_ff(j) = 3.0 * limits[j].tau_max;
      }
      ++counts.injected_bad_commands;
      bad_command = -1;
    }
    robot.WriteCommand(command);
    op.damp = false;
    op.reset = false;
    if (!server.ReceiveAndAdvance()) break;
    ++counts.ticks;

    // the outage checks due now
    for (OutageCheck& c : checks) {
      if (c.deadline != tick) continue;
      const bool damped = c.robot_side
                              ? server.safety().applied_mode() == CommandMode::kDamping
                              : control.controller()->state() == control::FsmState::kDamping;
      if (!damped) {
        ++counts.long_outages_undamped;
        if (progress != nullptr) {
          std::fprintf(progress,
                       "soak t %.3f s: outage not damped (%s side): controller %s, stale %lld "
                       "ticks, robot mode %d, %lld ticks since a command\n",
                       t, c.robot_side ? "robot" : "controller",
                       std::string(control::FsmStateName(control.controller()->state())).c_str(),
                       static_cast<long long>(control.controller()->stale_ticks()),
                       static_cast<int>(server.safety().applied_mode()),
                       static_cast<long long>(server.safety().ticks_since_command()));
        }
      }
      c.deadline = -1;
    }
    std::erase_if(checks, [](const OutageCheck& c) { return c.deadline < 0; });

    // events: a fall (ground truth) or damping on either side
    const robot::GroundTruth& truth = plant.ground_truth();
    const bool fell =
        truth.body_touches_ground || truth.p_WB.z() < 0.5 * model.nominal_trunk_height;
    const bool damped = control.controller()->state() == control::FsmState::kDamping ||
                        server.safety().status().watchdog_tripped;
    if (!recovering && (fell || damped)) {
      recovering = true;
      event_tick = tick;
      reset_tick = tick + settle_ticks;
      if (fell) {
        ++counts.falls;
      } else {
        ++counts.dampings;
      }
      if (last_fault.kind >= 0) ++counts.events_after[last_fault.kind];
      SoakEvent event;
      event.t_s = t;
      event.fell = fell;
      event.robot_watchdog = server.safety().status().watchdog_tripped;
      event.controller_cause = static_cast<int>(control.controller()->damping_cause());
      event.walking = walking;
      event.last_fault = last_fault;
      event.earlier_faults = earlier;
      event.trunk_height_m = truth.p_WB.z();
      const Vec3 rpy = EulerZyxFromRotation(RotationFromQuat(
          truth.quat_WB(0), truth.quat_WB(1), truth.quat_WB(2), truth.quat_WB(3)));
      event.roll = rpy.x();
      event.pitch = rpy.y();
      counts.events.push_back(event);
      if (progress != nullptr) {
        std::fprintf(progress,
                     "soak t %.3f s: %s (controller %s, robot watchdog %d), %s, last fault %s "
                     "at %.3f s\n",
                     t, fell ? "fall" : "damping",
                     std::string(control::DampingCauseName(control.controller()->damping_cause()))
                         .c_str(),
                     event.robot_watchdog ? 1 : 0, walking ? "walking" : "standing",
                     last_fault.kind >= 0 ? SoakFaultName(static_cast<SoakFault>(last_fault.kind))
                                          : "none",
                     last_fault.t_s);
      }
    }
    if (recovering && tick == reset_tick) {
      // the robot back at its start pose, the estimator restarted there, damping first
      server.ResetPlant("stand");
      scenario::InitialPose pose = scenario::PoseOf(plant);
      pose.time = server.robot_time();
      control.ResetStateSource(pose);
      ++counts.resets;
      op.damp = true;
    }
    if (recovering && tick > reset_tick) {
      // the way back, asked for until both sides have left damping
      if (control.controller()->state() == control::FsmState::kDamping) op.reset = true;
      if (robot.state().status.watchdog_tripped) robot.RequestReset();
      const control::FsmState s = control.controller()->state();
      const bool up = s == control::FsmState::kBalance || s == control::FsmState::kWalk;
      if (up && !robot.state().status.damping_active) {
        recovering = false;
        ++counts.recoveries;
        recoveries.push_back(static_cast<double>(tick - event_tick) * dt);
      }
    }
    if (progress != nullptr && tick > 0 && tick % static_cast<std::int64_t>(10.0 / dt) == 0) {
      std::fprintf(progress,
                   "soak t %7.1f s: faults %lld, falls %lld, dampings %lld, bad sent %lld, "
                   "unsafe at plant %lld, undamped outages %lld\n",
                   t, static_cast<long long>(tick / std::max<std::int64_t>(1, fault_every)),
                   static_cast<long long>(counts.falls), static_cast<long long>(counts.dampings),
                   static_cast<long long>(counts.controller_bad_commands),
                   static_cast<long long>(server.unsafe_applied()),
                   static_cast<long long>(counts.long_outages_undamped));
      std::fflush(progress);
    }
  }

  counts.simulated_s = static_cast<double>(counts.ticks) * dt;
  counts.unsafe_reaching_plant = static_cast<std::int64_t>(server.unsafe_applied());
  const RobotStatus& status = server.safety().status();
  counts.robot_rejected = status.rejected_commands;
  counts.robot_clamped = status.clamped_commands;
  counts.watchdog_trips = status.watchdog_trips;
  counts.state_link = robot.stats();
  counts.command_link = server.command_stats();
  counts.state_faults = state_faults.counts();
  counts.command_faults = command_faults.counts();
  std::sort(recoveries.begin(), recoveries.end());
  if (!recoveries.empty()) {
    counts.recovery_median_s = recoveries[recoveries.size() / 2];
    counts.recovery_max_s = recoveries.back();
  }
  counts.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return counts;
}

}  // namespace hector::hw
