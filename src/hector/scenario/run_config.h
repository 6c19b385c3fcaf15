// The root of one run's configuration: the scenario keys at the top level, plus one section per
// module (`sim`, `fixture`, ...). Defaults come from config/*.yaml, then the scenario file,
// then `--set key=value` overrides (e.g. `--set sim.seed=3`, `--set duration_s=5`).
#pragma once

#include "hector/common/visit.h"
#include "hector/control/fixtures/stand_pd.h"
#include "hector/scenario/scenario_config.h"
#include "hector/sim/sim_config.h"

namespace hector::scenario {

struct RunConfig {
  ScenarioConfig scenario;
  sim::SimConfig sim;
  control::StandPdConfig fixture;

  template <typename Archive>
  void Visit(Archive* a) {
    scenario.Visit(a);  // scenario keys live at the top level of a scenario file
    a->Visit("sim", &sim, "simulation: physics step, latency, sensor noise (config/sim.yaml)");
    a->Visit("fixture", &fixture, "PD stand fixture gains (config/fixture.yaml)");
  }
};

}  // namespace hector::scenario
