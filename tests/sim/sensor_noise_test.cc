#include "hector/sim/sensor_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hector::sim {
namespace {

TEST(SensorNoiseTest, StreamSeedsDiffer) {
  EXPECT_NE(StreamSeed(1, 0), StreamSeed(1, 1));
  EXPECT_NE(StreamSeed(1, 0), StreamSeed(2, 0));
  EXPECT_EQ(StreamSeed(5, 2), StreamSeed(5, 2));
}

TEST(SensorNoiseTest, ImuWhiteNoiseHasTheConfiguredStd) {
  ImuNoiseConfig c;
  c.gyro_bias_init = 0.0;
  c.gyro_bias_walk = 0.0;
  c.accel_bias_init = 0.0;
  c.accel_bias_walk = 0.0;
  ImuNoise noise;
  noise.Reset(c, 42);
  const int n = 20000;
  double sum_g = 0.0, sum_g2 = 0.0, sum_a2 = 0.0;
  for (int k = 0; k < n; ++k) {
    robot::ImuReading r;
    noise.Apply(1e-3, &r);
    sum_g += r.gyro_B.x();
    sum_g2 += r.gyro_B.x() * r.gyro_B.x();
    sum_a2 += r.accel_B.z() * r.accel_B.z();
  }
  EXPECT_NEAR(sum_g / n, 0.0, 3 * 0.005 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum_g2 / n), 0.005, 0.0002);
  EXPECT_NEAR(std::sqrt(sum_a2 / n), 0.05, 0.002);
}

TEST(SensorNoiseTest, ImuBiasStartsRandomAndWalks) {
  ImuNoiseConfig c;
  ImuNoise a;
  a.Reset(c, 1);
  ImuNoise b;
  b.Reset(c, 2);
  EXPECT_NE(a.gyro_bias_B(), b.gyro_bias_B());
  const Vec3 bias0 = a.gyro_bias_B();
  robot::ImuReading r;
  for (int k = 0; k < 1000; ++k) a.Apply(1e-3, &r);
  EXPECT_NE(a.gyro_bias_B(), bias0);
  // walk std after 1 s is gyro_bias_walk: a change much larger would be a units bug
  EXPECT_LT((a.gyro_bias_B() - bias0).norm(), 10 * c.gyro_bias_walk);
}

TEST(SensorNoiseTest, DisabledImuNoiseLeavesTheReadingAlone) {
  ImuNoiseConfig c;
  c.enabled = false;
  ImuNoise noise;
  noise.Reset(c, 1);
  robot::ImuReading r;
  r.gyro_B = Vec3(1, 2, 3);
  noise.Apply(1e-3, &r);
  EXPECT_EQ(r.gyro_B, Vec3(1, 2, 3));
  robot::OrientationReading o;
  noise.MeasureOrientation(Vec4(0, 1, 0, 0), &o);
  EXPECT_FALSE(o.valid);  // no orientation sensor unless asked for
}

TEST(SensorNoiseTest, OrientationNoiseHasTheConfiguredAngle) {
  std::mt19937_64 rng(3);
  const double sigma = 0.5 * std::numbers::pi / 180.0;
  double sum2 = 0.0;
  const int n = 5000;
  const Quat q0(Eigen::AngleAxisd(0.8, Vec3(1, 2, 3).normalized()));
  for (int k = 0; k < n; ++k) {
    const Vec4 v = PerturbQuat(Vec4(q0.w(), q0.x(), q0.y(), q0.z()), sigma, &rng);
    const double angle = Quat(v[0], v[1], v[2], v[3]).angularDistance(q0);
    sum2 += angle * angle;
  }
  // 3 axes of std sigma: E[angle^2] = 3 sigma^2
  EXPECT_NEAR(std::sqrt(sum2 / n), std::sqrt(3.0) * sigma, 0.05 * sigma);
}

TEST(SensorNoiseTest, EncoderQuantizesAndDifferentiates) {
  EncoderConfig c;
  EncoderModel enc;
  JointVector q0 = JointVector::Zero();
  enc.Reset(c, q0, 1);
  const double res = enc.Resolution(0);
  EXPECT_NEAR(res, 2 * std::numbers::pi / (16384 * 9.1), 1e-15);
  EXPECT_NEAR(enc.Resolution(robot::LegJointIndex(kRight, 3)),
              2 * std::numbers::pi / (16384 * 14.105), 1e-15);
  JointVector q_true = JointVector::Constant(0.1234567);
  JointVector q, qd;
  enc.Measure(q_true, JointVector::Zero(), 1e-3, &q, &qd);
  for (int j = 0; j < kMaxJoints; ++j) {
    EXPECT_LE(std::abs(q[j] - q_true[j]), 0.5 * enc.Resolution(j) + 1e-15);
  }
  // finite difference of quantized positions, over one period
  const JointVector q_prev = q;
  enc.Measure(q_true + JointVector::Constant(0.001), JointVector::Zero(), 1e-3, &q, &qd);
  for (int j = 0; j < kMaxJoints; ++j) {
    EXPECT_DOUBLE_EQ(qd[j], (q[j] - q_prev[j]) / 1e-3);
    EXPECT_NEAR(qd[j], 1.0, enc.Resolution(j) / 1e-3 + 1e-9);
  }
}

TEST(SensorNoiseTest, VioDeliversLateAndDrifts) {
  VioConfig c;
  c.position_noise = 0.0;
  c.velocity_noise = 0.0;
  c.orientation_noise_deg = 0.0;
  c.dropout_probability = 0.0;
  c.drift_per_distance = 0.01;
  VioModel vio;
  vio.Setup(c, 1e-3);
  vio.Reset(9);
  EXPECT_EQ(vio.delay_ticks(), 10);
  EXPECT_EQ(vio.period_ticks(), 5);
  robot::VioReading r;
  int fresh = 0;
  for (int tick = 0; tick <= 2000; ++tick) {
    const Vec3 p(0.001 * tick, 0, 0.5);  // 1 m/s forward
    vio.Update(tick, p, Vec4(1, 0, 0, 0), Vec3(1, 0, 0), &r);
    if (!r.fresh) continue;
    ++fresh;
    EXPECT_NEAR(r.stamp, 1e-3 * (tick - 10), 1e-12);
  }
  EXPECT_EQ(fresh, (2000 - 10) / 5 + 1);
  // after 1.99 m measured, the drift is 1 % of it
  EXPECT_NEAR(vio.drift_W().norm(), 0.01 * 1.99, 1e-6);
  EXPECT_NEAR((r.p_WB - Vec3(1.99, 0, 0.5)).norm(), 0.01 * 1.99, 1e-6);
}

TEST(SensorNoiseTest, VioDropsSamples) {
  VioConfig c;
  c.dropout_probability = 0.3;
  VioModel vio;
  vio.Setup(c, 1e-3);
  vio.Reset(4);
  robot::VioReading r;
  int fresh = 0;
  for (int tick = 0; tick < 100000; ++tick) {
    vio.Update(tick, Vec3::Zero(), Vec4(1, 0, 0, 0), Vec3::Zero(), &r);
    fresh += r.fresh ? 1 : 0;
  }
  EXPECT_NEAR(fresh / 20000.0, 0.7, 0.02);
}

TEST(SensorNoiseTest, VioOutagesLastTheirWindow) {
  VioConfig c;
  c.dropout_probability = 0.0;
  c.dropouts = {{2.0, 1.5}};
  VioModel vio;
  vio.Setup(c, 1e-3);
  vio.Reset(5);
  robot::VioReading r;
  double last_before = -1.0, first_after = -1.0;
  int fresh = 0;
  for (int tick = 0; tick < 5000; ++tick) {
    vio.Update(tick, Vec3::Zero(), Vec4(1, 0, 0, 0), Vec3::Zero(), &r);
    if (!r.fresh) continue;
    ++fresh;
    EXPECT_FALSE(r.stamp >= 2.0 && r.stamp < 3.5) << r.stamp;
    if (r.stamp < 2.0) last_before = r.stamp;
    if (r.stamp >= 3.5 && first_after < 0.0) first_after = r.stamp;
  }
  EXPECT_NEAR(last_before, 1.995, 1e-9);  // samples every 5 ms up to the outage
  EXPECT_NEAR(first_after, 3.5, 1e-9);    // and again from its end
  EXPECT_EQ(fresh, 998 - 300);  // stamps 0 .. 4.985 s every 5 ms, 1.5 s of them missing
}

TEST(SensorNoiseTest, RandomVioOutagesHaveTheirRateAndLength) {
  VioConfig c;
  c.dropout_probability = 0.0;
  c.outage_rate_hz = 0.1;  // one outage per 10 s on average
  c.outage_duration = 2.0;
  VioModel vio;
  vio.Setup(c, 1e-3);
  vio.Reset(6);
  robot::VioReading r;
  int outages = 0;
  double last_stamp = 0.0;
  for (std::int64_t tick = 0; tick < 2000000; ++tick) {  // 2000 s
    vio.Update(tick, Vec3::Zero(), Vec4(1, 0, 0, 0), Vec3::Zero(), &r);
    if (!r.fresh) continue;
    const double gap = r.stamp - last_stamp;
    if (gap > 0.1) {
      ++outages;
      EXPECT_NEAR(gap, 2.0, 0.006);  // the outage, plus at most one sample period
    }
    last_stamp = r.stamp;
  }
  // outages start at rate 0.1 Hz while VIO is up (2000 s, 2 s each: ~167 expected)
  EXPECT_GT(outages, 130);
  EXPECT_LT(outages, 210);
}

}  // namespace
}  // namespace hector::sim
