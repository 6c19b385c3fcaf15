// Payloads as MuJoCo bodies (src/hector/sim/payload.h): the robot, held up by a joint PD,
// feels a picked payload's weight through its feet (the ground force rises by m_o g), the
// payload moves with the hands while held, falls when dropped, follows a mass profile, and a
// resting payload out of reach is not picked.
#include "hector/sim/payload.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "common/alloc_counter.h"
#include "hector/sim/mujoco_plant.h"
#include "hector/sim/terrain.h"

namespace hector::sim {
namespace {

constexpr double kG = 9.81;

SimConfig NoiselessConfig() {
  SimConfig c;
  c.imu.enabled = false;
  c.encoder.enabled = false;
  c.vio.enabled = false;
  return c;
}

std::unique_ptr<MujocoPlant> PlantWith(const std::string& robot_file,
                                       const std::vector<PayloadSpec>& payloads) {
  auto plant = std::make_unique<MujocoPlant>(
      BuildScene(TerrainConfig{}, robot_file, "", payloads), NoiselessConfig());
  plant->Reset("stand");
  return plant;
}

// joint PD hold of the stand pose (stiff enough to carry a few kg)
robot::JointCommand Hold(const MujocoPlant& plant) {
  robot::JointCommand c;
  c.q_des = plant.true_q();
  for (int j = 0; j < plant.num_joints(); ++j) {
    c.kp[j] = 300.0;
    c.kd[j] = 6.0;
  }
  return c;
}

// mean vertical ground force [N] on both feet over `ticks` ticks of the hold
double MeanGroundForce(MujocoPlant* plant, const robot::JointCommand& hold, int ticks) {
  double sum = 0.0;
  for (int k = 0; k < ticks; ++k) {
    plant->WriteCommand(hold);
    EXPECT_TRUE(plant->Advance());
    const robot::GroundTruth& t = plant->ground_truth();
    sum += t.contact_force_W[kLeft].z() + t.contact_force_W[kRight].z();
  }
  return sum / ticks;
}

void Step(MujocoPlant* plant, const robot::JointCommand& hold, int ticks) {
  for (int k = 0; k < ticks; ++k) {
    plant->WriteCommand(hold);
    ASSERT_TRUE(plant->Advance());
  }
}

Vec3 BodyPos(const MujocoPlant& plant, int b) {
  const mjtNum* p = plant.data()->xpos + 3 * b;
  return Vec3(p[0], p[1], p[2]);
}

TEST(PayloadTest, MassProfileInterpolatesAndHoldsItsEnds) {
  PayloadSpec p;
  p.mass = 1.0;
  EXPECT_EQ(PayloadMassAt(p, 3.0), 1.0);
  p.mass_profile = {{1.0, 0.5}, {3.0, 4.5}};
  EXPECT_DOUBLE_EQ(PayloadMassAt(p, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(PayloadMassAt(p, 2.0), 2.5);
  EXPECT_DOUBLE_EQ(PayloadMassAt(p, 9.0), 4.5);
}

TEST(PayloadTest, HandedOverPayloadLoadsTheFeetAndFallsWhenDropped) {
  PayloadSpec box;
  box.mass = 4.0;
  box.size = Vec3(0.12, 0.12, 0.12);
  box.t_pick = 0.5;
  box.t_drop = 1.5;
  auto plant = PlantWith("hector_humanoid.xml", {box});
  const robot::JointCommand hold = Hold(*plant);
  const double robot_weight = plant->robot_mass() * kG;
  Step(plant.get(), hold, 300);
  EXPECT_EQ(plant->payloads().held(), -1);
  // parked below the floor, touching nothing: the feet carry the robot alone
  EXPECT_NEAR(MeanGroundForce(plant.get(), hold, 200), robot_weight, 0.03 * robot_weight);
  Step(plant.get(), hold, 10);
  ASSERT_EQ(plant->payloads().held(), 0);
  EXPECT_TRUE(plant->payloads().picked(0));
  EXPECT_DOUBLE_EQ(plant->ground_truth().payload_mass, 4.0);
  // between the hands
  const int left = mj_name2id(plant->model(), mjOBJ_BODY, "left_forearm");
  const int body = plant->payloads().body(0);
  const int left_hand = mj_name2id(plant->model(), mjOBJ_SITE, "left_hand");
  const int right_hand = mj_name2id(plant->model(), mjOBJ_SITE, "right_hand");
  const mjtNum* sl = plant->data()->site_xpos + 3 * left_hand;
  const mjtNum* sr = plant->data()->site_xpos + 3 * right_hand;
  const Vec3 hands = 0.5 * (Vec3(sl[0], sl[1], sl[2]) + Vec3(sr[0], sr[1], sr[2]));
  EXPECT_LT((BodyPos(*plant, body) - hands).norm(), 0.02);
  // handed over: it appears at the hands' centre, a zero grasp offset
  EXPECT_LT(plant->payloads().outcome(0).grasp_offset_B.norm(), 1e-9);
  // held: the feet carry robot and payload, and the payload stays with the left hand
  Step(plant.get(), hold, 300);
  const Vec3 rel0 = BodyPos(*plant, body) - BodyPos(*plant, left);
  const double held_force = MeanGroundForce(plant.get(), hold, 400);
  const double total = robot_weight + box.mass * kG;
  EXPECT_NEAR(held_force, total, 0.03 * total);
  EXPECT_LT((BodyPos(*plant, body) - BodyPos(*plant, left) - rel0).norm(), 0.005);
  EXPECT_NEAR(plant->ground_truth().p_WO.z(), BodyPos(*plant, body).z(), 1e-12);
  // dropped at 1.5 s: it falls to the floor, the feet carry the robot alone again
  ASSERT_LT(plant->time(), box.t_drop);
  Step(plant.get(), hold, 300);
  EXPECT_EQ(plant->payloads().held(), -1);
  EXPECT_EQ(plant->ground_truth().payload_mass, 0.0);
  Step(plant.get(), hold, 700);
  EXPECT_NEAR(BodyPos(*plant, body).z(), 0.5 * box.size.z(), 0.01);
  EXPECT_NEAR(MeanGroundForce(plant.get(), hold, 200), robot_weight, 0.03 * robot_weight);
}

Mat3 BodyRotation(const MujocoPlant& plant, int b) {
  return Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(plant.data()->xmat +
                                                                        9 * b);
}

// rotation angle [rad] of body b since R0 while a torque tau_W acts on it for `ticks` ticks
double TurnUnderTorque(MujocoPlant* plant, const robot::JointCommand& hold, int b,
                       const Vec3& tau_W, int ticks) {
  const Mat3 R0 = BodyRotation(*plant, b);
  mjtNum* xfrc = plant->mutable_data()->xfrc_applied + 6 * b;
  for (int k = 0; k < 3; ++k) xfrc[3 + k] = tau_W[k];
  Step(plant, hold, ticks);
  for (int k = 0; k < 3; ++k) xfrc[3 + k] = 0.0;
  return Eigen::AngleAxisd(R0.transpose() * BodyRotation(*plant, b)).angle();
}

TEST(PayloadTest, TwoHandsHoldAtTwoPointsTheBoxTurnsOnlyAboutTheirLine) {
  // a point grasp at each hand: the box turns about the line through the two hands and about
  // no other axis (welded to both 3-DoF forearms it would leave the arms no freedom at all)
  PayloadSpec box;
  box.mass = 1.0;
  box.size = Vec3(0.12, 0.12, 0.12);
  box.t_pick = 0.3;
  auto plant = PlantWith("hector_humanoid.xml", {box});
  const robot::JointCommand hold = Hold(*plant);
  Step(plant.get(), hold, 400);
  ASSERT_EQ(plant->payloads().held(), 0);
  const int body = plant->payloads().body(0);
  const int left_hand = mj_name2id(plant->model(), mjOBJ_SITE, "left_hand");
  const int right_hand = mj_name2id(plant->model(), mjOBJ_SITE, "right_hand");
  const auto site = [&](int s) {
    const mjtNum* p = plant->data()->site_xpos + 3 * s;
    return Vec3(p[0], p[1], p[2]);
  };
  const Vec3 line = (site(left_hand) - site(right_hand)).normalized();
  const Vec3 across = line.cross(Vec3::UnitZ()).normalized();
  // 0.2 N m about the vertical or across the line: the two points hold it
  EXPECT_LT(TurnUnderTorque(plant.get(), hold, body, 0.2 * Vec3::UnitZ(), 300), 0.02);
  EXPECT_LT(TurnUnderTorque(plant.get(), hold, body, 0.2 * across, 300), 0.02);
  // 0.02 N m about the hands' line turns it (1 kg, 0.12 m cube: ~0.37 rad in 0.3 s)
  EXPECT_GT(TurnUnderTorque(plant.get(), hold, body, 0.02 * line, 300), 0.1);
  // still held at the hands' centre
  EXPECT_LT((BodyPos(*plant, body) - 0.5 * (site(left_hand) + site(right_hand))).norm(), 0.02);
}

TEST(PayloadTest, VaryingMassIsFeltAndUpdateDoesNotAllocate) {
  PayloadSpec can;
  can.shape = PayloadShape::kBall;
  can.size = Vec3(0.14, 0.14, 0.14);
  can.mass = 0.5;
  can.t_pick = 0.2;
  can.mass_profile = {{0.5, 0.5}, {1.5, 4.0}};
  auto plant = PlantWith("hector_humanoid.xml", {can});
  const robot::JointCommand hold = Hold(*plant);
  Step(plant.get(), hold, 300);
  EXPECT_NEAR(plant->ground_truth().payload_mass, 0.5, 1e-12);
  {
    test::AllocCounter counter;
    Step(plant.get(), hold, 700);  // through the filling
    EXPECT_EQ(counter.count(), 0);
  }
  EXPECT_NEAR(plant->ground_truth().payload_mass, PayloadMassAt(can, plant->time()), 0.01);
  Step(plant.get(), hold, 600);
  EXPECT_NEAR(plant->ground_truth().payload_mass, 4.0, 1e-12);
  const double total = (plant->robot_mass() + 4.0) * kG;
  EXPECT_NEAR(MeanGroundForce(plant.get(), hold, 300), total, 0.03 * total);
}

TEST(PayloadTest, RestingPayloadOutOfReachIsNotPicked) {
  PayloadSpec box;
  box.mass = 2.0;
  box.size = Vec3(0.1, 0.1, 0.1);
  box.p0_W = Vec3(1.0, 0.0, 0.05);  // on the floor, a metre ahead
  box.t_pick = 0.3;
  auto plant = PlantWith("hector_humanoid.xml", {box});
  const robot::JointCommand hold = Hold(*plant);
  Step(plant.get(), hold, 500);
  EXPECT_EQ(plant->payloads().held(), -1);
  EXPECT_FALSE(plant->payloads().picked(0));
  EXPECT_EQ(plant->payloads().failed_picks(), 1);
  // it rests where it was
  EXPECT_LT((BodyPos(*plant, plant->payloads().body(0)) - *box.p0_W).norm(), 0.005);
  const double weight = plant->robot_mass() * kG;
  EXPECT_NEAR(MeanGroundForce(plant.get(), hold, 200), weight, 0.03 * weight);
}

TEST(PayloadTest, TheBipedCarriesOnItsTrunk) {
  PayloadSpec box;
  box.mass = 2.0;
  box.size = Vec3(0.1, 0.1, 0.1);
  box.t_pick = 0.2;
  auto plant = PlantWith("hector_biped.xml", {box});
  const robot::JointCommand hold = Hold(*plant);
  Step(plant.get(), hold, 500);
  ASSERT_EQ(plant->payloads().held(), 0);
  const double total = (plant->robot_mass() + 2.0) * kG;
  EXPECT_NEAR(MeanGroundForce(plant.get(), hold, 300), total, 0.03 * total);
}

TEST(PayloadTest, ResetParksThePayloadAgain) {
  PayloadSpec box;
  box.mass = 3.0;
  box.t_pick = 0.4;
  auto plant = PlantWith("hector_humanoid.xml", {box});
  const robot::JointCommand hold = Hold(*plant);
  Step(plant.get(), hold, 500);
  ASSERT_EQ(plant->payloads().held(), 0);
  plant->Reset("stand");
  EXPECT_EQ(plant->payloads().held(), -1);
  EXPECT_FALSE(plant->payloads().picked(0));
  Step(plant.get(), hold, 250);
  const double weight = plant->robot_mass() * kG;
  EXPECT_NEAR(MeanGroundForce(plant.get(), hold, 100), weight, 0.03 * weight);
  EXPECT_EQ(plant->payloads().held(), -1);
  Step(plant.get(), hold, 100);
  EXPECT_EQ(plant->payloads().held(), 0);
}

TEST(PayloadTest, AThrownPayloadLeavesWithTheHandsVelocityAndItsLandingIsRecorded) {
  // a 1 kg ball handed over at 0.3 s; the arms swing forward at 5 rad/s from 0.5 s and the
  // grip opens at 0.62 s, mid-swing
  PayloadSpec ball;
  ball.shape = PayloadShape::kBall;
  ball.mass = 1.0;
  ball.size = Vec3(0.1, 0.1, 0.1);
  ball.t_pick = 0.3;
  ball.t_drop = 0.62;
  auto plant = PlantWith("hector_humanoid.xml", {ball});
  robot::JointCommand hold = Hold(*plant);
  const model::RobotModel& robot = plant->robot_model();
  Step(plant.get(), hold, 500);
  ASSERT_EQ(plant->payloads().held(), 0);
  EXPECT_FALSE(plant->payloads().outcome(0).released);
  const double rate = -5.0;  // rad/s, shoulder pitch (negative: forward)
  const double t0 = plant->time();
  while (!plant->payloads().outcome(0).released) {
    for (int arm = 0; arm < kNumArms; ++arm) {
      const int j = kLegJointsTotal + arm * kArmJoints + 1;  // shoulder pitch
      hold.q_des[j] = robot.q_nominal[j] + rate * (plant->time() - t0);
      hold.qd_des[j] = rate;
    }
    Step(plant.get(), hold, 1);
    ASSERT_LT(plant->time(), 1.0);
  }
  const PayloadOutcome o = plant->payloads().outcome(0);
  EXPECT_NEAR(o.t_release, ball.t_drop, 0.002);
  // the grip carried the ball along: its velocity is the hands' (the grip is soft: within 10 %)
  EXPECT_GT(o.v_hands_release_W.norm(), 1.0);
  EXPECT_LT((o.v_release_W - o.v_hands_release_W).norm(), 0.1 * o.v_hands_release_W.norm());
  EXPECT_GT(o.v_release_W.x(), 0.5);  // forward
  // released: free flight keeps that velocity, gravity only (the grip is off)
  const int vadr = plant->model()->jnt_dofadr[mj_name2id(plant->model(), mjOBJ_JOINT, "payload_0")];
  hold.qd_des.setZero();
  Step(plant.get(), hold, 30);
  const double dt = plant->time() - o.t_release;
  const mjtNum* v = plant->data()->qvel + vadr;
  EXPECT_FALSE(plant->payloads().outcome(0).landed);
  EXPECT_LT((Vec3(v[0], v[1], v[2]) - (o.v_release_W - Vec3(0.0, 0.0, kG * dt))).norm(), 0.02);
  // it lands on the floor ahead of the release point
  for (int k = 0; k < 1500 && !plant->payloads().outcome(0).landed; ++k) Step(plant.get(), hold, 1);
  const PayloadOutcome landed = plant->payloads().outcome(0);
  ASSERT_TRUE(landed.landed);
  EXPECT_EQ(landed.land_geom, mj_name2id(plant->model(), mjOBJ_GEOM, "floor"));
  EXPECT_NEAR(landed.p_land_W.z(), 0.0, 0.01);
  EXPECT_GT(landed.p_land_W.x(), o.p_release_W.x() + 0.1);
  EXPECT_GT(landed.t_land, o.t_release);
}

TEST(PayloadTest, TheConveyorCarriesWhatRestsOnItAndTheTableHoldsIt) {
  // a box on a table and one on a conveyor running at 0.2 m/s along W x; the robot, held by
  // a joint PD, stands between them (its geoms never touch the objects)
  TerrainConfig terrain;
  SceneObject table;
  table.type = SceneObjectType::kTable;
  table.position = Vec3(0.6, 0.0, 0.4);
  table.size = Vec3(0.4, 0.4, 0.4);
  SceneObject conveyor;
  conveyor.type = SceneObjectType::kConveyor;
  conveyor.position = Vec3(0.0, 0.6, 0.3);
  conveyor.size = Vec3(2.0, 0.4, 0.3);
  conveyor.speed = 0.2;
  terrain.objects = {table, conveyor};
  PayloadSpec on_table, on_belt;
  on_table.p0_W = Vec3(0.6, 0.0, 0.4 + 0.075);
  on_table.t_pick = 100.0;
  on_table.size = Vec3(0.15, 0.15, 0.15);
  on_belt = on_table;
  on_belt.p0_W = Vec3(0.0, 0.6, 0.3 + 0.075);
  auto plant = std::make_unique<MujocoPlant>(
      BuildScene(terrain, "hector_humanoid.xml", "", {on_table, on_belt}), NoiselessConfig());
  plant->Reset("stand");
  const robot::JointCommand hold = Hold(*plant);
  Step(plant.get(), hold, 1000);
  const int b_table = plant->payloads().body(0);
  const int b_belt = plant->payloads().body(1);
  const Vec3 p_table = BodyPos(*plant, b_table);
  const Vec3 p_belt = BodyPos(*plant, b_belt);
  Step(plant.get(), hold, 1000);
  // the table: it rests on the top, still
  EXPECT_NEAR(BodyPos(*plant, b_table).z(), 0.475, 0.005);
  EXPECT_LT((BodyPos(*plant, b_table) - p_table).norm(), 0.002);
  EXPECT_EQ(plant->payloads().TouchedGeom(plant->model(), plant->data(), 0),
            mj_name2id(plant->model(), mjOBJ_GEOM, SceneObjectName(table, 0).c_str()));
  // the conveyor: 1 s at 0.2 m/s carries it 0.2 m along x, on the belt's top
  EXPECT_NEAR(BodyPos(*plant, b_belt).x() - p_belt.x(), 0.2, 0.01);
  EXPECT_NEAR(BodyPos(*plant, b_belt).z(), 0.375, 0.005);
  EXPECT_NEAR(BodyPos(*plant, b_belt).y(), 0.6, 0.005);
  EXPECT_EQ(plant->payloads().TouchedGeom(plant->model(), plant->data(), 1),
            mj_name2id(plant->model(), mjOBJ_GEOM, SceneObjectName(conveyor, 1).c_str()));
  // the robot stood through it (its trunk where it was: no contact with the objects)
  EXPECT_GT(plant->ground_truth().p_WB.z(), 0.5);
}

// the hands' centre [m, W] (the midpoint of the hand sites)
Vec3 HandsCentre(const MujocoPlant& plant) {
  const mjModel* m = plant.model();
  const mjtNum* l = plant.data()->site_xpos + 3 * mj_name2id(m, mjOBJ_SITE, "left_hand");
  const mjtNum* r = plant.data()->site_xpos + 3 * mj_name2id(m, mjOBJ_SITE, "right_hand");
  return 0.5 * (Vec3(l[0], l[1], l[2]) + Vec3(r[0], r[1], r[2]));
}

TEST(PayloadTest, ARestingPayloadIsWeldedWhereItIsWithoutAJump) {
  // where the hands are after 0.8 s of the joint PD hold (the run is deterministic)
  constexpr double kPick = 0.8;
  constexpr int kPickTick = 800;
  Vec3 hands = Vec3::Zero();
  {
    auto plant = PlantWith("hector_humanoid.xml", {});
    const robot::JointCommand hold = Hold(*plant);
    Step(plant.get(), hold, kPickTick);
    hands = HandsCentre(*plant);
  }
  // a 1 kg box resting on a small table, its centre 3 cm ahead of and 1 cm above the hands'
  // centre (within the grasp reach), picked at 0.8 s
  const Vec3 offset(0.03, 0.0, 0.01);
  PayloadSpec box;
  box.mass = 1.0;
  box.size = Vec3(0.1, 0.1, 0.1);
  box.p0_W = hands + offset;
  box.t_pick = kPick;
  SceneObject table;
  table.type = SceneObjectType::kTable;
  table.position = Vec3(box.p0_W->x(), box.p0_W->y(), box.p0_W->z() - 0.05);
  table.size = Vec3(0.12, 0.12, table.position.z());
  TerrainConfig terrain;
  terrain.objects = {table};
  auto plant = std::make_unique<MujocoPlant>(
      BuildScene(terrain, "hector_humanoid.xml", "", {box}), NoiselessConfig());
  plant->Reset("stand");
  const robot::JointCommand hold = Hold(*plant);
  const int body = plant->payloads().body(0);
  Step(plant.get(), hold, kPickTick - 1);
  ASSERT_EQ(plant->payloads().held(), -1);
  const Vec3 before = BodyPos(*plant, body);
  EXPECT_LT((before - *box.p0_W).norm(), 0.002);  // settled on the table
  // the table carries its weight
  const Vec3 support = plant->payloads().ContactForce(plant->model(), plant->data(), 0);
  EXPECT_NEAR(support.z(), box.mass * kG, 0.02 * box.mass * kG);
  EXPECT_LT(support.head<2>().norm(), 0.05);
  // the weld switches on at its own pose: no jump onto the hands' centre, no shake after
  Step(plant.get(), hold, 2);
  ASSERT_EQ(plant->payloads().held(), 0);
  double max_step = 0.0;
  Vec3 previous = BodyPos(*plant, body);
  EXPECT_LT((previous - before).norm(), 5e-4);
  const int left = mj_name2id(plant->model(), mjOBJ_BODY, "left_forearm");
  const Vec3 rel0 = previous - BodyPos(*plant, left);
  for (int k = 0; k < 300; ++k) {
    Step(plant.get(), hold, 1);
    const Vec3 p = BodyPos(*plant, body);
    max_step = std::max(max_step, (p - previous).norm());
    previous = p;
  }
  EXPECT_LT(max_step, 2e-4);  // m per 1 ms tick: below 0.2 m/s
  EXPECT_LT((previous - before).norm(), 0.003);
  EXPECT_LT((previous - BodyPos(*plant, left) - rel0).norm(), 0.002);
  // the grasp offset recorded at the pick is where it rested: 3 cm ahead, 1 cm up (B ~ W
  // standing), not the hands' centre
  const Vec3 grasp = plant->payloads().outcome(0).grasp_offset_B;
  EXPECT_LT((grasp - offset).norm(), 0.005) << grasp.transpose();
}

}  // namespace
}  // namespace hector::sim
