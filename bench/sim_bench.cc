// Simulation speed (SPEC section 11): raw MuJoCo physics steps per second of the humanoid at
// the "stand" keyframe with a joint PD hold, and MujocoPlant::Advance() ticks per second
// (2 substeps + sensors + ground truth per tick at the default 0.5 ms timestep).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "hector/sim/mujoco_plant.h"

namespace hector::sim {
namespace {

constexpr int kBatch = 1000;

std::string ModelFor(const benchmark::State& state) {
  return ModelPath(state.range(0) == 0 ? "hector_humanoid.xml" : "hector_biped.xml");
}

void ResetToStand(const mjModel* m, mjData* d) {
  const int key = mj_name2id(m, mjOBJ_KEY, "stand");
  if (key >= 0) {
    mj_resetDataKeyframe(m, d, key);
  } else {
    mj_resetData(m, d);
  }
  mj_forward(m, d);
}

void BM_MjStepStandHold(benchmark::State& state) {
  const std::string path = ModelFor(state);
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("model missing");
    return;
  }
  ModelPtr m = LoadModelFile(path);
  DataPtr d(mj_makeData(m.get()));
  ResetToStand(m.get(), d.get());
  // PD hold at the initial joint angles, joint-level actuators with gear 1
  std::vector<double> q0(m->nu), kp(m->nu, 200.0), kd(m->nu, 5.0);
  for (int a = 0; a < m->nu; ++a) q0[a] = d->qpos[m->jnt_qposadr[m->actuator_trnid[2 * a]]];
  auto step = [&] {
    for (int a = 0; a < m->nu; ++a) {
      const int j = m->actuator_trnid[2 * a];
      d->ctrl[a] = kp[a] * (q0[a] - d->qpos[m->jnt_qposadr[j]]) - kd[a] * d->qvel[m->jnt_dofadr[j]];
    }
    mj_step(m.get(), d.get());
  };
  for (int k = 0; k < kBatch; ++k) step();  // warm up
  while (state.KeepRunningBatch(kBatch)) {
    for (int k = 0; k < kBatch; ++k) step();
    if (d->time > 5.0) {
      state.PauseTiming();
      ResetToStand(m.get(), d.get());
      state.ResumeTiming();
    }
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * m->opt.timestep, benchmark::Counter::kIsRate);
  state.counters["ncon"] = d->ncon;
}
BENCHMARK(BM_MjStepStandHold)->Arg(0)->Arg(1)->ArgName("biped")->Unit(benchmark::kMicrosecond);

void BM_PlantAdvanceStandHold(benchmark::State& state) {
  const std::string path = ModelFor(state);
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("model missing");
    return;
  }
  MujocoPlant plant(path, SimConfig{});
  robot::JointCommand hold;
  hold.q_des = plant.true_q();
  for (int j = 0; j < plant.num_joints(); ++j) {
    hold.kp[j] = 200.0;
    hold.kd[j] = 5.0;
  }
  const JointVector q0 = plant.true_q();
  const Vec3 p0 = plant.ground_truth().p_WB;
  const Vec4 quat0 = plant.ground_truth().quat_WB;
  robot::Sensors sensors;
  auto tick = [&] {
    plant.WriteCommand(hold);
    plant.Advance();
    plant.ReadSensors(&sensors);
  };
  for (int k = 0; k < kBatch; ++k) tick();
  while (state.KeepRunningBatch(kBatch)) {
    for (int k = 0; k < kBatch; ++k) tick();
    if (plant.time() > 5.0) {
      state.PauseTiming();
      plant.Reset(q0, p0, quat0);
      state.ResumeTiming();
    }
  }
  state.counters["ticks_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * plant.control_period(),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlantAdvanceStandHold)->Arg(0)->Arg(1)->ArgName("biped")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hector::sim

BENCHMARK_MAIN();
