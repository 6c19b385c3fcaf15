#include "hector/sim/disturbance.h"

#include <gtest/gtest.h>

#include "hector/common/error.h"
#include "hector/sim/mujoco_util.h"

namespace hector::sim {
namespace {

constexpr char kXml[] = R"(<mujoco><worldbody>
  <body name="a" pos="0 0 1"><freejoint/><geom type="sphere" size="0.1" pos="0.1 0 0"/></body>
  <body name="b" pos="1 0 1"><freejoint/><geom type="sphere" size="0.1"/></body>
</worldbody></mujoco>)";

TEST(DisturbanceTest, AppliesTheWrenchOnlyWhileActive) {
  ModelPtr m = LoadModelString(kXml, "disturbance_test");
  DataPtr d(mj_makeData(m.get()));
  Disturbance push;
  push.t = 1.0;
  push.duration = 0.5;
  push.body = "a";
  push.force_W = Vec3(10, 0, 0);
  push.torque_W = Vec3(0, 0, 1);
  Disturbance push2 = push;
  push2.t = 1.2;
  push2.force_W = Vec3(0, 5, 0);
  DisturbanceSet set;
  set.Setup(m.get(), {push, push2});
  const int a = mj_name2id(m.get(), mjOBJ_BODY, "a");
  const int b = mj_name2id(m.get(), mjOBJ_BODY, "b");
  set.Apply(m.get(), d.get(), 0.99);
  EXPECT_EQ(d->xfrc_applied[6 * a], 0.0);
  set.Apply(m.get(), d.get(), 1.0);
  EXPECT_EQ(d->xfrc_applied[6 * a], 10.0);
  EXPECT_EQ(d->xfrc_applied[6 * a + 5], 1.0);
  set.Apply(m.get(), d.get(), 1.3);
  EXPECT_EQ(d->xfrc_applied[6 * a + 1], 5.0);
  EXPECT_EQ(d->xfrc_applied[6 * a + 5], 2.0);
  EXPECT_EQ(set.ForceAt(a, 1.3), Vec3(10, 5, 0));
  set.Apply(m.get(), d.get(), 1.5);
  EXPECT_EQ(d->xfrc_applied[6 * a], 0.0);
  EXPECT_EQ(d->xfrc_applied[6 * a + 1], 5.0);
  set.Apply(m.get(), d.get(), 2.0);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(d->xfrc_applied[6 * a + k], 0.0);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(d->xfrc_applied[6 * b + k], 0.0);
}

TEST(DisturbanceTest, ForceAtTheComAcceleratesWithoutRotation) {
  // body "a" has its CoM off the body origin: xfrc_applied acts at the CoM, so no spin
  ModelPtr m = LoadModelString(kXml, "disturbance_test");
  m->opt.gravity[2] = 0.0;
  DataPtr d(mj_makeData(m.get()));
  Disturbance push;
  push.body = "a";
  push.duration = 10.0;
  push.force_W = Vec3(0, 3, 0);
  DisturbanceSet set;
  set.Setup(m.get(), {push});
  for (int k = 0; k < 100; ++k) {
    set.Apply(m.get(), d.get(), d->time);
    mj_step(m.get(), d.get());
  }
  EXPECT_GT(d->qvel[1], 0.0);
  EXPECT_NEAR(d->qvel[3], 0.0, 1e-9);
  EXPECT_NEAR(d->qvel[4], 0.0, 1e-9);
  EXPECT_NEAR(d->qvel[5], 0.0, 1e-9);
}

TEST(DisturbanceTest, UnknownBodyIsAConfigError) {
  ModelPtr m = LoadModelString(kXml, "disturbance_test");
  Disturbance push;
  push.body = "c";
  DisturbanceSet set;
  EXPECT_THROW(set.Setup(m.get(), {push}), ConfigError);
}

}  // namespace
}  // namespace hector::sim
