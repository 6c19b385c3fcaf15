// The root of one run's configuration: the scenario keys at the top level, plus one section per
// module (`sim`, `fixture`, ...). Defaults come from config/*.yaml, then the scenario file,
// then `--set key=value` overrides (e.g. `--set sim.seed=3`, `--set duration_s=5`).
#pragma once

#include "hector/common/visit.h"
#include "hector/control/stand_pd_controller.h"
#include "hector/control/gains_config.h"
#include "hector/control/hector_controller.h"
#include "hector/estimation/state_estimator.h"
#include "hector/gait/gait_scheduler.h"
#include "hector/mpc/mpc_config.h"
#include "hector/scenario/scenario_config.h"
#include "hector/sim/sim_config.h"

namespace hector::scenario {

struct RunConfig {
  ScenarioConfig scenario;
  sim::SimConfig sim;
  control::StandPdConfig fixture;
  bool use_fixture = false;  // true: the PD stand controller instead of the MPC controller
  control::ControllerConfig controller;
  estimation::EstimatorConfig estimator;
  mpc::MpcConfig mpc;
  control::GainsConfig gains;
  gait::GaitLibrary gaits;

  template <typename Archive>
  void Visit(Archive* a) {
    scenario.Visit(a);  // scenario keys live at the top level of a scenario file
    a->Visit("use_fixture", &use_fixture,
             "drive the robot with the PD stand controller instead of the MPC controller");
    a->Visit("sim", &sim, "simulation: physics step, latency, sensor noise (config/sim.yaml)");
    a->Visit("controller", &controller, "state machine and MPC rate (config/controller.yaml)");
    a->Visit("estimator", &estimator, "state estimator (config/estimator.yaml)");
    a->Visit("mpc", &mpc, "force-and-moment MPC (config/mpc.yaml)");
    a->Visit("gains", &gains, "swing, stance, arm and limit gains (config/gains.yaml)");
    a->Visit("gaits", &gaits, "gait library (config/gaits.yaml)");
    a->Visit("fixture", &fixture, "PD stand controller gains (config/fixture.yaml)");
  }
};

}  // namespace hector::scenario
