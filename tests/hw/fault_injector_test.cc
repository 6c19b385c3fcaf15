#include "hector/hw/fault_injector.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "common/alloc_counter.h"
#include "hector/common/error.h"
#include "hector/io/config_io.h"

namespace hector::hw {
namespace {

using Datagram = std::array<std::uint8_t, FaultInjector::kMaxDatagram>;

// offers datagrams 0..n-1 (first byte = index, 1 per period) and collects what comes out,
// popping at each offer time and at the end
std::vector<int> PassThrough(FaultInjector* injector, int n, double period = 0.001,
                     std::vector<std::array<std::uint8_t, 8>>* bodies = nullptr) {
  std::vector<int> out;
  Datagram buffer{};
  const auto pop_all = [&](double now) {
    std::size_t size = injector->Pop(now, buffer);
    while (size > 0) {
      out.push_back(buffer[0]);
      if (bodies != nullptr) {
        std::array<std::uint8_t, 8> body{};
        for (std::size_t i = 0; i < 8 && i < size; ++i) body[i] = buffer[i];
        bodies->push_back(body);
      }
      size = injector->Pop(now, buffer);
    }
  };
  for (int k = 0; k < n; ++k) {
    std::array<std::uint8_t, 8> d{};
    d.fill(static_cast<std::uint8_t>(k));
    injector->Push(d, k * period);
    pop_all(k * period);
  }
  pop_all(1e9);
  return out;
}

TEST(FaultInjectorTest, NoFaultsPassesEverythingAtOnce) {
  FaultInjector injector(LinkFaultConfig{});
  const std::vector<int> out = PassThrough(&injector, 100);
  ASSERT_EQ(out.size(), 100u);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(out[k], k);
  EXPECT_EQ(injector.counts().offered, 100u);
  EXPECT_EQ(injector.counts().released, 100u);
  EXPECT_EQ(injector.counts().delayed, 0u);
}

TEST(FaultInjectorTest, RandomLossRateAndSeedDeterminism) {
  LinkFaultConfig config;
  config.loss_probability = 0.2;
  config.seed = 7;
  FaultInjector a(config);
  FaultInjector b(config);
  const std::vector<int> out_a = PassThrough(&a, 5000);
  const std::vector<int> out_b = PassThrough(&b, 5000);
  EXPECT_EQ(out_a, out_b);
  EXPECT_EQ(a.counts().dropped_random + out_a.size(), 5000u);
  // 1000 expected, binomial std 28
  EXPECT_NEAR(static_cast<double>(a.counts().dropped_random), 1000.0, 150.0);
  config.seed = 8;
  FaultInjector c(config);
  EXPECT_NE(PassThrough(&c, 5000), out_a);
}

TEST(FaultInjectorTest, BurstLossDropsConsecutiveDatagrams) {
  LinkFaultConfig config;
  config.burst_probability = 0.01;
  config.burst_length = 20;
  FaultInjector injector(config);
  const std::vector<int> out = PassThrough(&injector, 255);
  const FaultCounts& c = injector.counts();
  ASSERT_GT(c.bursts, 0u);
  EXPECT_EQ(c.dropped_burst + out.size(), 255u);
  // every gap in the output is a whole number of bursts' worth (at least burst_length long,
  // unless cut by the end of the run)
  for (std::size_t i = 1; i < out.size(); ++i) {
    const int gap = out[i] - out[i - 1] - 1;
    if (gap > 0) {
      EXPECT_GE(gap, config.burst_length);
    }
  }
  FaultInjector triggered(LinkFaultConfig{});
  triggered.DropNext(5);
  const std::vector<int> t = PassThrough(&triggered, 10);
  EXPECT_EQ(t, (std::vector<int>{5, 6, 7, 8, 9}));
  EXPECT_EQ(triggered.counts().dropped_burst, 5u);
}

TEST(FaultInjectorTest, DelayAndJitterHoldDatagramsUntilDue) {
  LinkFaultConfig config;
  config.delay = 0.005;
  FaultInjector injector(config);
  Datagram buffer{};
  std::array<std::uint8_t, 4> d{1, 2, 3, 4};
  injector.Push(d, 1.0);
  EXPECT_EQ(injector.Pop(1.0, buffer), 0u);
  EXPECT_EQ(injector.Pop(1.0049, buffer), 0u);
  EXPECT_EQ(injector.held(), 1);
  EXPECT_EQ(injector.Pop(1.005, buffer), 4u);
  EXPECT_EQ(buffer[3], 4);
  EXPECT_EQ(injector.counts().delayed, 1u);

  config.delay = 0.002;
  config.jitter = 0.003;
  FaultInjector jittery(config);
  for (int k = 0; k < 200; ++k) jittery.Push(d, 0.0);
  EXPECT_EQ(jittery.Pop(0.0019, buffer), 0u);
  int released = 0;
  while (jittery.Pop(0.005, buffer) > 0) ++released;
  EXPECT_EQ(released, 200);  // every one within delay + jitter
}

TEST(FaultInjectorTest, ReorderLetsTheNextOvertake) {
  FaultInjector injector(LinkFaultConfig{});  // reorder_delay 1.5 periods by default
  injector.ReorderNext(1);
  const std::vector<int> out = PassThrough(&injector, 5);
  EXPECT_EQ(out, (std::vector<int>{1, 0, 2, 3, 4}));
  EXPECT_EQ(injector.counts().reordered, 1u);

  LinkFaultConfig config;
  config.reorder_probability = 0.1;
  FaultInjector random(config);
  const std::vector<int> r = PassThrough(&random, 1000);
  EXPECT_EQ(r.size(), 1000u);
  int inversions = 0;
  for (std::size_t i = 1; i < r.size(); ++i) inversions += r[i] < r[i - 1];
  EXPECT_GT(inversions, 0);
  EXPECT_GE(static_cast<int>(random.counts().reordered), inversions);
}

TEST(FaultInjectorTest, DuplicationSendsTwice) {
  FaultInjector injector(LinkFaultConfig{});
  injector.DuplicateNext(2);
  const std::vector<int> out = PassThrough(&injector, 4);
  EXPECT_EQ(out, (std::vector<int>{0, 0, 1, 1, 2, 3}));
  EXPECT_EQ(injector.counts().duplicated, 2u);
  EXPECT_EQ(injector.counts().released, 6u);
}

TEST(FaultInjectorTest, CorruptionChangesBytes) {
  LinkFaultConfig config;
  config.corrupt_bytes = 3;
  FaultInjector injector(config);
  injector.CorruptNext(1);
  std::vector<std::array<std::uint8_t, 8>> bodies;
  const std::vector<int> out = PassThrough(&injector, 3, 0.001, &bodies);
  ASSERT_EQ(bodies.size(), 3u);
  int changed = 0;
  for (std::size_t i = 0; i < 8; ++i) changed += bodies[0][i] != 0;
  EXPECT_GE(changed, 1);  // 3 xors; two may hit the same byte
  EXPECT_LE(changed, 3);
  for (int k = 1; k < 3; ++k) {
    for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(bodies[k][i], k);
  }
  EXPECT_EQ(injector.counts().corrupted, 1u);
}

TEST(FaultInjectorTest, OutagesScheduledAndTriggered) {
  LinkFaultConfig config;
  config.outages.push_back({0.010, 0.005});  // datagrams 10..14
  FaultInjector injector(config);
  std::vector<int> out = PassThrough(&injector, 30);
  EXPECT_EQ(out.size(), 25u);
  for (int k : out) EXPECT_TRUE(k < 10 || k >= 15) << k;
  EXPECT_EQ(injector.counts().dropped_outage, 5u);
  EXPECT_EQ(injector.counts().outages, 1u);

  FaultInjector triggered(LinkFaultConfig{});
  triggered.StartOutage(0.003, 0.002);
  EXPECT_TRUE(triggered.InOutage(0.004));
  EXPECT_FALSE(triggered.InOutage(0.005));
  out = PassThrough(&triggered, 8);
  EXPECT_EQ(out, (std::vector<int>{0, 1, 2, 5, 6, 7}));
  EXPECT_EQ(triggered.counts().dropped_outage, 2u);
}

TEST(FaultInjectorTest, OverflowBeyondMaxHeldIsDroppedAndCounted) {
  LinkFaultConfig config;
  config.delay = 1.0;
  config.max_held = 4;
  FaultInjector injector(config);
  std::array<std::uint8_t, 2> d{};
  for (int k = 0; k < 6; ++k) injector.Push(d, 0.0);
  EXPECT_EQ(injector.held(), 4);
  EXPECT_EQ(injector.counts().dropped_overflow, 2u);
}

TEST(FaultInjectorTest, PushAndPopDoNotAllocate) {
  LinkFaultConfig config;
  config.loss_probability = 0.1;
  config.duplicate_probability = 0.1;
  config.corrupt_probability = 0.1;
  config.jitter = 0.002;
  FaultInjector injector(config);
  Datagram buffer{};
  std::array<std::uint8_t, 600> d{};
  test::AllocCounter counter;
  for (int k = 0; k < 1000; ++k) {
    injector.Push(d, k * 0.001);
    while (injector.Pop(k * 0.001, buffer) > 0) {
    }
  }
  EXPECT_EQ(counter.count(), 0);
}

TEST(FaultConfigTest, YamlKeysLoadAndUnknownKeysFail) {
  FaultConfig config;
  io::LoadYamlString(R"(
state_link:
  loss_probability: 0.01
  burst_probability: 0.001
  burst_length: 30
  delay: 0.002
  jitter: 0.001
  outages:
    - {t: 5.0, duration: 0.02}
command_link:
  duplicate_probability: 0.05
  corrupt_probability: 0.02
  corrupt_bytes: 2
sensors:
  imu_spike_gyro: 10.0
)",
                     &config, "faults.yaml");
  EXPECT_EQ(config.state_link.loss_probability, 0.01);
  EXPECT_EQ(config.state_link.burst_length, 30);
  ASSERT_EQ(config.state_link.outages.size(), 1u);
  EXPECT_EQ(config.state_link.outages[0].duration, 0.02);
  EXPECT_EQ(config.command_link.corrupt_bytes, 2);
  EXPECT_EQ(config.sensors.imu_spike_gyro, 10.0);
  EXPECT_EQ(config.sensors.velocity_glitch, 50.0);  // default kept

  FaultConfig bad;
  try {
    io::LoadYamlString("state_link:\n  loss_probabilty: 0.1\n", &bad, "faults.yaml");
    ADD_FAILURE() << "unknown key accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "faults.yaml");
    EXPECT_NE(e.key().find("loss_probabilty"), std::string::npos);
  }
  EXPECT_THROW(io::LoadYamlString("state_link:\n  loss_probability: 1.5\n", &bad, "f.yaml"),
               ConfigError);
}

StateMessage SampleState() {
  StateMessage s;
  s.num_joints = 16;
  s.imu.gyro_B = Vec3(0.1, -0.2, 0.3);
  s.imu.accel_B = Vec3(0.0, 0.0, 9.81);
  for (int j = 0; j < kMaxJoints; ++j) {
    s.joints.q[j] = 0.1 * j;
    s.joints.qd[j] = -0.05 * j;
  }
  return s;
}

TEST(SensorFaultInjectorTest, ImuSpikeOnlyInsideItsWindow) {
  SensorFaultInjector faults;
  faults.StartImuSpike(1.0, 0.002);
  StateMessage s = SampleState();
  faults.Apply(0.999, &s);
  EXPECT_EQ(s.imu.gyro_B, SampleState().imu.gyro_B);
  faults.Apply(1.0, &s);
  EXPECT_TRUE(s.imu.gyro_B.isApprox(SampleState().imu.gyro_B + Vec3::Constant(20.0)));
  EXPECT_TRUE(s.imu.accel_B.isApprox(SampleState().imu.accel_B + Vec3::Constant(100.0)));
  s = SampleState();
  faults.Apply(1.002, &s);
  EXPECT_EQ(s.imu.gyro_B, SampleState().imu.gyro_B);
  EXPECT_EQ(faults.started(SensorFaultKind::kImuSpike), 1u);
  EXPECT_EQ(faults.applied(SensorFaultKind::kImuSpike), 1u);
}

TEST(SensorFaultInjectorTest, StuckEncoderHoldsTheFirstReading) {
  SensorFaultInjector faults;
  faults.StartStuckEncoder(3, 0.010, 0.005);
  StateMessage s = SampleState();
  faults.Apply(0.010, &s);
  const double held = SampleState().joints.q[3];
  EXPECT_EQ(s.joints.q[3], held);
  EXPECT_EQ(s.joints.qd[3], 0.0);
  for (int k = 1; k < 5; ++k) {
    StateMessage moving = SampleState();
    moving.joints.q[3] += 0.01 * k;
    moving.joints.q[4] += 0.01 * k;
    faults.Apply(0.010 + 0.001 * k, &moving);
    EXPECT_EQ(moving.joints.q[3], held);
    EXPECT_EQ(moving.joints.q[4], SampleState().joints.q[4] + 0.01 * k);  // others untouched
  }
  StateMessage after = SampleState();
  after.joints.q[3] = 0.7;
  faults.Apply(0.015, &after);
  EXPECT_EQ(after.joints.q[3], 0.7);
  EXPECT_EQ(faults.applied(SensorFaultKind::kStuckEncoder), 5u);
  EXPECT_TRUE(faults.Active(SensorFaultKind::kStuckEncoder, 0.012));
  EXPECT_FALSE(faults.Active(SensorFaultKind::kStuckEncoder, 0.015));
}

TEST(SensorFaultInjectorTest, VelocityGlitchAddsToOneJoint) {
  SensorFaultInjector faults;
  faults.StartVelocityGlitch(7, 0.0, 0.001, 30.0);
  StateMessage s = SampleState();
  faults.Apply(0.0, &s);
  for (int j = 0; j < kMaxJoints; ++j) {
    EXPECT_EQ(s.joints.qd[j], SampleState().joints.qd[j] + (j == 7 ? 30.0 : 0.0));
  }
  EXPECT_EQ(faults.applied(SensorFaultKind::kVelocityGlitch), 1u);
}

TEST(SensorFaultInjectorTest, TorqueLossZeroesOneJoint) {
  SensorFaultInjector faults;
  faults.StartTorqueLoss(2, 0.5, 0.1);
  CommandMessage c;
  c.command.tau_ff.setConstant(5.0);
  c.command.kp.setConstant(10.0);
  c.command.kd.setConstant(1.0);
  faults.Apply(0.55, &c);
  EXPECT_EQ(c.command.tau_ff[2], 0.0);
  EXPECT_EQ(c.command.kp[2], 0.0);
  EXPECT_EQ(c.command.kd[2], 0.0);
  EXPECT_EQ(c.command.tau_ff[1], 5.0);
  JointVector tau = JointVector::Constant(3.0);
  faults.ApplyToTorque(0.55, &tau);
  EXPECT_EQ(tau[2], 0.0);
  EXPECT_EQ(tau[3], 3.0);
  tau.setConstant(3.0);
  faults.ApplyToTorque(0.6, &tau);
  EXPECT_EQ(tau[2], 3.0);
  EXPECT_EQ(faults.applied(SensorFaultKind::kTorqueLoss), 2u);
}

}  // namespace
}  // namespace hector::hw
