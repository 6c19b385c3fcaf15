#include "hector/control/contact_estimator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "common/alloc_counter.h"
#include "control/control_test_util.h"
#include "hector/common/rotation.h"
#include "hector/control/chain_gravity.h"
#include "hector/control/stance_leg.h"
#include "hector/control/stand_pd_controller.h"
#include "hector/model/kinematics.h"
#include "hector/robot/robot_interface.h"
#include "hector/sim/mujoco_plant.h"

namespace hector::control {
namespace {

constexpr double kDt = 1e-3;  // s, control period
// a walk of period 0.4 s, stance 0.24 s and swing 0.16 s, the legs half a period apart:
// double stance for 40 ms after each touchdown
constexpr int kCycleTicks = 400;
constexpr int kStanceTicks = 240;
constexpr int kSwingTicks = kCycleTicks - kStanceTicks;
constexpr double kApex = 0.08;  // m, swing apex height

double Mass() { return test::Humanoid().total_mass; }
double WeightShare() { return 0.5 * Mass() * kGravity; }  // N

ContactEstimatorConfig Config() {
  ContactEstimatorConfig c;
  c.robot_mass = Mass();
  return c;
}

// ticks of the leg's cycle at tick k (0 = scheduled touchdown)
int CycleTick(int leg, int k) { return (k + (leg == kLeft ? 0 : kCycleTicks / 2)) % kCycleTicks; }

bool Scheduled(int leg, int k) { return CycleTick(leg, k) < kStanceTicks; }

// the schedule's part of the observation of `leg` at tick k
FootObservation ScheduleOf(int leg, int k) {
  FootObservation o;
  const int u = CycleTick(leg, k);
  o.scheduled_contact = u < kStanceTicks;
  o.phase = o.scheduled_contact ? static_cast<double>(u) / kStanceTicks
                                : static_cast<double>(u - kStanceTicks) / kSwingTicks;
  o.phase_duration = (o.scheduled_contact ? kStanceTicks : kSwingTicks) * kDt;
  return o;
}

// swing foot at swing phase s: z = apex sin^2(pi s) on flat ground at z = 0, no load
void SwingFoot(double s, double swing_duration, FootObservation* o) {
  const double sn = std::sin(M_PI * s);
  o->p_WF = Vec3(0.0, 0.0, kApex * sn * sn);
  o->v_WF = Vec3(0.0, 0.0, kApex * 2.0 * sn * std::cos(M_PI * s) * M_PI / swing_duration);
  o->f_W.setZero();
}

// stance foot on flat ground carrying half the weight
void StanceFoot(FootObservation* o) {
  o->p_WF.setZero();
  o->v_WF.setZero();
  o->f_W = Vec3(0.0, 0.0, WeightShare());
}

// the nominal walk: every foot where and when the schedule says
FootObservation NominalFoot(int leg, int k) {
  FootObservation o = ScheduleOf(leg, k);
  if (o.scheduled_contact) {
    StanceFoot(&o);
  } else {
    SwingFoot(o.phase, o.phase_duration, &o);
  }
  return o;
}

ContactEstimator Started() {
  ContactEstimator e;
  e.Setup(Config(), kDt);
  e.Reset({true, true}, {Vec3::Zero(), Vec3::Zero()});
  return e;
}

// ticks within `margin` ticks of a scheduled touchdown or liftoff of `leg`
bool NearEdge(int leg, int k, int margin) {
  for (int d = -margin; d <= margin; ++d) {
    if (k + d < 1) continue;
    if (Scheduled(leg, k + d) != Scheduled(leg, k + d - 1)) return true;
  }
  return false;
}

TEST(ContactEstimatorTest, NominalWalkFollowsTheSchedule) {
  ContactEstimator e = Started();
  std::array<FootContact, kNumLegs> out;
  std::array<int, kNumLegs> touchdowns{0, 0}, liftoffs{0, 0}, scheduled_touchdowns{0, 0};
  int mismatches = 0;
  const int ticks = 5 * kCycleTicks;
  for (int k = 0; k < ticks; ++k) {
    e.Update({NominalFoot(kLeft, k), NominalFoot(kRight, k)}, &out);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (out[leg].contact != Scheduled(leg, k)) {
        ++mismatches;
        EXPECT_TRUE(NearEdge(leg, k, 2)) << "leg " << leg << " tick " << k;
      }
      touchdowns[leg] += out[leg].touchdown;
      liftoffs[leg] += out[leg].liftoff;
      if (k > 0 && Scheduled(leg, k) && !Scheduled(leg, k - 1)) ++scheduled_touchdowns[leg];
      EXPECT_FALSE(out[leg].early);
      EXPECT_EQ(out[leg].late_s, 0.0);
    }
  }
  // on flat ground the foot is down at the scheduled touchdown: no tick off
  EXPECT_EQ(mismatches, 0);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_EQ(touchdowns[leg], scheduled_touchdowns[leg]);
    EXPECT_GE(touchdowns[leg], 4);
    EXPECT_NEAR(liftoffs[leg], touchdowns[leg], 1);
  }
}

TEST(ContactEstimatorTest, ProbabilityFollowsTheCues) {
  ContactEstimator e = Started();
  std::array<FootContact, kNumLegs> out;
  for (int k = 0; k < 2 * kCycleTicks; ++k) {
    e.Update({NominalFoot(kLeft, k), NominalFoot(kRight, k)}, &out);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const FootObservation o = ScheduleOf(leg, k);
      if (o.phase > 0.3 && o.phase < 0.7) {
        // mid stance loaded and down: near 1; mid swing high and unloaded: near 0
        if (o.scheduled_contact) {
          EXPECT_GT(out[leg].probability, 0.999) << k;
        } else {
          EXPECT_LT(out[leg].probability, 1e-3) << k;
        }
      }
    }
  }
  // a swing foot on the ground and loaded late in its swing: likely; high in the air: not
  FootObservation down = ScheduleOf(kLeft, kStanceTicks + 130);  // swing phase 0.81
  StanceFoot(&down);
  FootObservation up = down;
  up.p_WF.z() = 0.03;
  FootObservation unloaded = down;
  unloaded.f_W.setZero();
  const FootObservation stance = NominalFoot(kRight, kStanceTicks + 130);
  ContactEstimator a = Started(), b = Started(), c = Started();
  std::array<FootContact, kNumLegs> ra, rb, rc;
  a.Update({down, stance}, &ra);
  b.Update({up, stance}, &rb);
  c.Update({unloaded, stance}, &rc);
  EXPECT_GT(ra[kLeft].probability, 0.99);
  EXPECT_LT(rb[kLeft].probability, 0.5);
  EXPECT_LT(rc[kLeft].probability, ra[kLeft].probability);
  EXPECT_NEAR(ra[kLeft].height, 0.0, 1e-12);
  EXPECT_NEAR(rb[kLeft].height, 0.03, 1e-12);
}

// the left foot lands at swing phase `hit` (ground and load from then on)
FootObservation EarlyFoot(int k, double hit) {
  FootObservation o = ScheduleOf(kLeft, k);
  if (o.scheduled_contact) {
    StanceFoot(&o);
  } else if (o.phase >= hit) {
    StanceFoot(&o);
  } else {
    SwingFoot(o.phase / hit, hit * o.phase_duration, &o);
  }
  return o;
}

TEST(ContactEstimatorTest, EarlyTouchdownIsDetectedBeforeTheSchedule) {
  ContactEstimator e = Started();
  std::array<FootContact, kNumLegs> out;
  // the left foot swings from tick 240 to 400; it lands at swing phase 0.8 (tick 368)
  const int hit_tick = kStanceTicks + static_cast<int>(0.8 * kSwingTicks);
  int touchdown_tick = -1;
  for (int k = 0; k < kCycleTicks + kStanceTicks + 20; ++k) {
    e.Update({EarlyFoot(k, 0.8), NominalFoot(kRight, k)}, &out);
    if (out[kLeft].touchdown) {
      EXPECT_EQ(touchdown_tick, -1) << "a second touchdown at " << k;
      touchdown_tick = k;
    }
    if (touchdown_tick >= 0 && k < kCycleTicks + kStanceTicks) {
      // in contact from the early touchdown through the scheduled stance that follows
      EXPECT_TRUE(out[kLeft].contact) << k;
      EXPECT_EQ(out[kLeft].early, k < kCycleTicks) << k;
    }
  }
  // within the debounce of the hit, 30 ms before the scheduled touchdown at tick 400
  EXPECT_GE(touchdown_tick, hit_tick);
  EXPECT_LE(touchdown_tick, hit_tick + Config().debounce_ticks);
  EXPECT_LT(touchdown_tick, kCycleTicks - 20);
  // and the scheduled liftoff after that stance happened
  EXPECT_FALSE(out[kLeft].contact);
}

TEST(ContactEstimatorTest, NoEarlyTouchdownInMidSwingOrWithoutLoad) {
  const int debounce = Config().debounce_ticks;
  const int min_tick = kStanceTicks + static_cast<int>(
                                          std::ceil(Config().early_min_phase * kSwingTicks));
  for (const bool loaded : {true, false}) {
    ContactEstimator e = Started();
    std::array<FootContact, kNumLegs> out;
    int touchdown_tick = -1;
    for (int k = 0; k <= kCycleTicks; ++k) {
      // loaded: on the ground and loaded from swing phase 0.5; unloaded: down at 0.8, no load
      FootObservation left = EarlyFoot(k, loaded ? 0.5 : 0.8);
      if (!loaded && !left.scheduled_contact) left.f_W.setZero();
      e.Update({left, NominalFoot(kRight, k)}, &out);
      if (out[kLeft].touchdown) touchdown_tick = k;
    }
    // loaded: not before early_min_phase (then within the debounce); unloaded: the schedule
    EXPECT_EQ(touchdown_tick, loaded ? min_tick + debounce - 1 : kCycleTicks) << loaded;
  }
}

// the left foot hovers at `hover` m above the ground from its scheduled touchdown (tick 400)
// until tick `down_tick` (then stance)
FootObservation LateFoot(int k, double hover, int down_tick) {
  FootObservation o = ScheduleOf(kLeft, k);
  if (k >= down_tick) {
    StanceFoot(&o);
  } else if (o.scheduled_contact && k >= kCycleTicks) {
    o.p_WF = Vec3(0.0, 0.0, hover);
    o.v_WF.setZero();
    o.f_W.setZero();
  } else if (o.scheduled_contact) {
    StanceFoot(&o);
  } else {
    SwingFoot(o.phase, o.phase_duration, &o);
  }
  return o;
}

TEST(ContactEstimatorTest, LateTouchdownWaitsForTheFoot) {
  ContactEstimator e = Started();
  std::array<FootContact, kNumLegs> out;
  const int down_tick = kCycleTicks + 30;
  int touchdown_tick = -1;
  for (int k = 0; k < kCycleTicks + 100; ++k) {
    e.Update({LateFoot(k, 0.04, down_tick), NominalFoot(kRight, k)}, &out);
    if (out[kLeft].touchdown) touchdown_tick = k;
    if (k >= kCycleTicks && k < down_tick) {
      EXPECT_FALSE(out[kLeft].contact) << k;
      EXPECT_NEAR(out[kLeft].late_s, (k - kCycleTicks) * kDt, 1e-9);
    }
  }
  EXPECT_EQ(touchdown_tick, down_tick);
  EXPECT_EQ(out[kLeft].late_s, 0.0);
}

TEST(ContactEstimatorTest, LateTouchdownTimesOutAndTheOtherFootWaits) {
  ContactEstimator e = Started();
  std::array<FootContact, kNumLegs> out;
  const ContactEstimatorConfig c = Config();
  const int timeout_tick = kCycleTicks + static_cast<int>(std::lround(c.max_touchdown_delay / kDt));
  int touchdown_tick = -1, right_liftoff_tick = -1;
  // the right foot's scheduled liftoff is 40 ms after the left's scheduled touchdown
  ASSERT_LT(kCycleTicks + 40, timeout_tick);
  for (int k = 0; k < kCycleTicks + 150; ++k) {
    // the right foot stays down while it is held in contact
    FootObservation right = NominalFoot(kRight, k);
    if (k >= kCycleTicks && out[kRight].contact) StanceFoot(&right);
    e.Update({LateFoot(k, 0.04, 1 << 30), right}, &out);
    if (out[kLeft].touchdown) touchdown_tick = k;
    if (out[kRight].liftoff && k > kCycleTicks) right_liftoff_tick = k;
    EXPECT_TRUE(out[kLeft].contact || out[kRight].contact) << k;
    // the right foot is held past its scheduled liftoff with a reduced trust
    if (k >= kCycleTicks + 40 && k < timeout_tick) {
      EXPECT_TRUE(out[kRight].contact) << k;
      EXPECT_NEAR(out[kRight].trust, c.liftoff_wait_trust, 1e-12) << k;
    }
  }
  EXPECT_EQ(touchdown_tick, timeout_tick);
  EXPECT_EQ(right_liftoff_tick, timeout_tick);
}

// Walking down a slope: at its scheduled touchdown the left foot is at the right (stance)
// foot's height but still 4 cm above the ground ahead, which the owner expects there. Measured
// from the expected ground it is not down until it lands; measured from the stance foot (no
// expectation given) it would count as down at once, in the air.
TEST(ContactEstimatorTest, DownslopeFootMeasuresFromTheExpectedGround) {
  const double drop = 0.04;  // m, the ground under the left foot below the right foot's
  const int down_tick = kCycleTicks + 30;
  for (const bool expect : {true, false}) {
    ContactEstimator e = Started();
    std::array<FootContact, kNumLegs> out;
    int touchdown_tick = -1;
    for (int k = 0; k < kCycleTicks + 100; ++k) {
      FootObservation left = LateFoot(k, 0.0, 1 << 30);
      if (k >= down_tick) {
        StanceFoot(&left);
        left.p_WF.z() = -drop;
      }
      FootObservation right = NominalFoot(kRight, k);
      if (expect && k >= kCycleTicks - kSwingTicks) {
        left.expected_ground_W = -drop;
        right.expected_ground_W = 0.0;
      }
      e.Update({left, right}, &out);
      if (out[kLeft].touchdown && touchdown_tick < 0 && k >= kCycleTicks) touchdown_tick = k;
    }
    if (expect) {
      EXPECT_EQ(touchdown_tick, down_tick);
      EXPECT_NEAR(out[kLeft].ground_height_W, -drop, 1e-3);
    } else {
      EXPECT_EQ(touchdown_tick, kCycleTicks);
    }
  }
}

TEST(ContactEstimatorTest, StepUpTouchesDownByForceAtTheSchedule) {
  // the left foot lands on a 3 cm step: too high for the height cue, but it stops and loads
  ContactEstimator e = Started();
  std::array<FootContact, kNumLegs> out;
  const double step = 0.03;
  int touchdown_tick = -1;
  for (int k = 0; k < kCycleTicks + kStanceTicks / 2; ++k) {
    FootObservation left = NominalFoot(kLeft, k);
    if (k >= kCycleTicks - 20) {
      // from swing phase 0.875 on the step, loaded
      StanceFoot(&left);
      left.p_WF.z() = step;
    }
    e.Update({left, NominalFoot(kRight, k)}, &out);
    if (out[kLeft].touchdown) touchdown_tick = k;
  }
  const int debounce = Config().debounce_ticks;
  EXPECT_GE(touchdown_tick, kCycleTicks);
  EXPECT_LE(touchdown_tick, kCycleTicks + debounce);
  // the ground under the left foot is the step now; the right foot's ground stays
  EXPECT_NEAR(out[kLeft].ground_height_W, step, 1e-6);
  EXPECT_NEAR(out[kRight].ground_height_W, 0.0, 1e-12);
}

TEST(ContactEstimatorTest, NoChatterOnNoisyForceAndHeight) {
  ContactEstimator e = Started();
  std::array<FootContact, kNumLegs> out;
  std::mt19937 rng(7);
  std::normal_distribution<double> force_noise(0.0, 10.0);   // N
  std::normal_distribution<double> height_noise(0.0, 0.003); // m
  std::normal_distribution<double> speed_noise(0.0, 0.03);   // m/s
  std::array<int, kNumLegs> touchdowns{0, 0}, liftoffs{0, 0}, scheduled_touchdowns{0, 0};
  const int ticks = 10 * kCycleTicks;
  for (int k = 0; k < ticks; ++k) {
    std::array<FootObservation, kNumLegs> obs{NominalFoot(kLeft, k), NominalFoot(kRight, k)};
    for (FootObservation& o : obs) {
      o.f_W += Vec3(force_noise(rng), force_noise(rng), force_noise(rng));
      o.p_WF.z() += height_noise(rng);
      o.v_WF.z() += speed_noise(rng);
    }
    e.Update(obs, &out);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      touchdowns[leg] += out[leg].touchdown;
      liftoffs[leg] += out[leg].liftoff;
      if (k > 0 && Scheduled(leg, k) && !Scheduled(leg, k - 1)) ++scheduled_touchdowns[leg];
      if (out[leg].contact != Scheduled(leg, k)) {
        EXPECT_TRUE(NearEdge(leg, k, 3)) << "leg " << leg << " tick " << k;
      }
    }
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // one touchdown and one liftoff per scheduled stance, none in between
    EXPECT_EQ(touchdowns[leg], scheduled_touchdowns[leg]);
    EXPECT_NEAR(liftoffs[leg], touchdowns[leg], 1);
  }
}

TEST(ContactEstimatorTest, TrustRampsInAndOutOfEachStance) {
  ContactEstimator e = Started();
  std::array<FootContact, kNumLegs> out;
  const ContactEstimatorConfig c = Config();
  const int rise = static_cast<int>(std::lround(c.trust_rise_time / kDt));
  const int fall = static_cast<int>(std::lround(c.trust_fall_time / kDt));
  double last = 0.0;
  for (int k = 0; k < 3 * kCycleTicks; ++k) {
    e.Update({NominalFoot(kLeft, k), NominalFoot(kRight, k)}, &out);
    const int u = CycleTick(kLeft, k);
    const double trust = out[kLeft].trust;
    if (k < kCycleTicks) {
      last = trust;
      continue;  // the stance started at Reset (firm)
    }
    if (!Scheduled(kLeft, k)) {
      EXPECT_EQ(trust, 0.0) << k;
    } else if (u <= rise) {
      // 0 at the touchdown, rising linearly to 1
      EXPECT_NEAR(trust, static_cast<double>(u) / rise, 1e-9) << k;
      if (u > 0) {
        EXPECT_GT(trust, last) << k;
      }
    } else if (u < kStanceTicks - fall) {
      EXPECT_EQ(trust, 1.0) << k;
    } else {
      // falling to 0 at the scheduled liftoff
      EXPECT_NEAR(trust, static_cast<double>(kStanceTicks - u) / fall, 1e-9) << k;
      if (u > kStanceTicks - fall) {
        EXPECT_LT(trust, last) << k;
      }
    }
    last = trust;
  }
}

TEST(ContactEstimatorTest, StandingIsFirmAndASlippingFootIsNotTrusted) {
  ContactEstimator e = Started();
  std::array<FootContact, kNumLegs> out;
  FootObservation standing;  // scheduled contact, no phase (standing)
  StanceFoot(&standing);
  for (int k = 0; k < 100; ++k) e.Update({standing, standing}, &out);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_TRUE(out[leg].contact);
    EXPECT_EQ(out[leg].trust, 1.0);
    EXPECT_GT(out[leg].probability, 0.999);
  }
  // the left foot slides at 1.5 and 2 slip speeds: trust halves, then goes to 0
  const double slip = Config().slip_speed;
  FootObservation sliding = standing;
  sliding.v_WF = Vec3(1.5 * slip, 0.0, 0.0);
  e.Update({sliding, standing}, &out);
  EXPECT_TRUE(out[kLeft].contact);
  EXPECT_NEAR(out[kLeft].trust, 0.5, 1e-9);
  EXPECT_EQ(out[kRight].trust, 1.0);
  sliding.v_WF = Vec3(0.0, 2.0 * slip, 0.0);
  e.Update({sliding, standing}, &out);
  EXPECT_EQ(out[kLeft].trust, 0.0);
}

TEST(ContactEstimatorTest, NeverBothFeetOutOfContactOnRandomLateFeet) {
  // every touchdown of either foot is late by a random 0 to 120 ms (the timeout is 80 ms),
  // the foot hovering at a random height meanwhile: whenever the schedule has a foot down,
  // so does the estimate
  ContactEstimator e = Started();
  std::array<FootContact, kNumLegs> out;
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> delay(0, 120);
  std::uniform_real_distribution<double> hover(0.015, 0.06);
  std::array<int, kNumLegs> down_at{0, 0};
  std::array<double, kNumLegs> hover_height{0.0, 0.0};
  std::array<int, kNumLegs> late_touchdowns{0, 0};
  for (int k = 0; k < 20 * kCycleTicks; ++k) {
    std::array<FootObservation, kNumLegs> obs;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (k > 0 && Scheduled(leg, k) && !Scheduled(leg, k - 1)) {
        down_at[leg] = k + delay(rng);
        hover_height[leg] = hover(rng);
      }
      obs[leg] = NominalFoot(leg, k);
      if (obs[leg].scheduled_contact && k < down_at[leg]) {
        obs[leg].p_WF = Vec3(0.0, 0.0, hover_height[leg]);
        obs[leg].v_WF.setZero();
        obs[leg].f_W.setZero();
      }
    }
    e.Update(obs, &out);
    if (Scheduled(kLeft, k) || Scheduled(kRight, k)) {
      ASSERT_TRUE(out[kLeft].contact || out[kRight].contact) << k;
    }
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (out[leg].touchdown && k > down_at[leg] - 120) ++late_touchdowns[leg];
      // a touchdown never comes later than the timeout
      EXPECT_LE(out[leg].late_s, Config().max_touchdown_delay + 1e-9);
    }
  }
  EXPECT_GT(late_touchdowns[kLeft], 10);
  EXPECT_GT(late_touchdowns[kRight], 10);
}

TEST(ContactEstimatorTest, DetectionOffIsTheSchedule) {
  ContactEstimatorConfig c = Config();
  c.detection = false;
  ContactEstimator e;
  e.Setup(c, kDt);
  e.Reset({true, true}, {Vec3::Zero(), Vec3::Zero()});
  std::array<FootContact, kNumLegs> out;
  for (int k = 0; k < 2 * kCycleTicks; ++k) {
    // the left foot hovers through its stances and lands early: the schedule decides anyway
    FootObservation left = LateFoot(k, 0.04, 1 << 30);
    if (!left.scheduled_contact && left.phase > 0.8) StanceFoot(&left);
    e.Update({left, NominalFoot(kRight, k)}, &out);
    EXPECT_EQ(out[kLeft].contact, Scheduled(kLeft, k)) << k;
    EXPECT_EQ(out[kRight].contact, Scheduled(kRight, k)) << k;
  }
}

TEST(ContactEstimatorTest, UpdateDoesNotAllocate) {
  ContactEstimator e = Started();
  std::array<FootContact, kNumLegs> out;
  const model::RobotModel& m = test::Humanoid();
  const Vec5 q = model::LegJointsOf(m.q_nominal, kLeft);
  const Vec5 tau = Vec5::Constant(3.0);
  Vec3 f = Vec3::Zero();
  hector::test::AllocCounter counter;
  for (int k = 0; k < 2 * kCycleTicks; ++k) {
    e.Update({NominalFoot(kLeft, k), NominalFoot(kRight, k)}, &out);
    f += FootForceFromTorques(m, kLeft, q, tau, Mat3::Identity());
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_TRUE(f.allFinite());
}

// the stance-leg law of stance_leg.h with gravity holding, inverted: the force comes back
TEST(FootForceFromTorquesTest, RecoversTheStanceWrenchForce) {
  test::Random rng(21);
  StanceConfig stance;
  stance.gravity_compensation = true;
  stance.joint_damping = 0.0;
  for (const model::RobotModel* m : {&test::Humanoid(), &test::Biped()}) {
    for (int trial = 0; trial < 40; ++trial) {
      const int leg = trial % 2;
      const Vec5 q = trial < 2 ? model::LegJointsOf(m->q_nominal, leg) : rng.LegAngles(*m, leg);
      const Mat3 R_WB = trial < 2 ? Mat3::Identity() : rng.Rotation();
      model::LegKinematics kin;
      model::ComputeLegKinematics(*m, leg, q, Vec3::Zero(), R_WB, &kin);
      // a line-foot wrench: any force, foot-frame moments about y and z only
      const Vec3 F_W = rng.Vector<3>(-40.0, 40.0) + Vec3(0.0, 0.0, 80.0);
      const Vec3 M_F(0.0, rng.Uniform(-5.0, 5.0), rng.Uniform(-3.0, 3.0));
      Vec6 w;
      w << F_W, kin.R_WE * M_F;
      const Vec5 tau = StanceLegTorque(stance, *m, leg, kin, R_WB, w, Vec5::Zero());
      const Vec3 F = FootForceFromTorques(*m, leg, q, tau, R_WB);
      EXPECT_LT((F - F_W).norm(), 1e-4 * F_W.norm()) << "trial " << trial << " " << F.transpose()
                                                     << " vs " << F_W.transpose();
    }
  }
}

TEST(FootForceFromTorquesTest, TheLegsOwnWeightIsNoGroundForce) {
  const model::RobotModel& m = test::Humanoid();
  test::Random rng(22);
  for (int trial = 0; trial < 10; ++trial) {
    const int leg = trial % 2;
    const Vec5 q = rng.LegAngles(m, leg);
    const Mat3 R_WB = rng.Rotation();
    model::LegKinematics kin;
    model::ComputeLegKinematics(m, leg, q, &kin);
    // holding the leg up in the air: the implied ground force is zero
    const Vec5 hold = ChainGravityTorque(m.legs[leg], kin, R_WB);
    EXPECT_LT(FootForceFromTorques(m, leg, q, hold, R_WB).norm(), 1e-6) << trial;
  }
  // a limp leg at the nominal stance: the ground carries part of its weight (upward force)
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec5 q = model::LegJointsOf(m.q_nominal, leg);
    const Vec3 F = FootForceFromTorques(m, leg, q, Vec5::Zero(), Mat3::Identity());
    double leg_mass = 0.0;
    for (const model::ChainLink& link : m.legs[leg].links) leg_mass += link.inertia.mass;
    EXPECT_GT(F.z(), 0.0);
    EXPECT_LT(F.z(), leg_mass * kGravity);
  }
}

// in MuJoCo: the humanoid held standing by a joint PD; the force implied by the torques the
// actuators applied matches the plant's measured contact force of each foot
TEST(FootForceFromTorquesTest, MatchesTheMeasuredContactForceInMujoco) {
  const model::RobotModel& m = test::Humanoid();
  sim::SimConfig config;
  config.imu.enabled = false;
  config.encoder.enabled = false;
  config.vio.enabled = false;
  sim::MujocoPlant plant(test::ModelFile("hector_humanoid.xml"), config);
  plant.Reset("stand");
  StandPdController pd(m.q_nominal, plant.num_joints(), StandPdConfig{});
  robot::Sensors s;
  robot::JointCommand cmd;
  const double mg = m.total_mass * kGravity;
  double max_error = 0.0;
  int samples = 0;
  for (int tick = 0; tick < 600; ++tick) {
    plant.ReadSensors(&s);
    if (tick >= 300) {
      // joints.tau is the torque applied over the last tick, the contact force its result
      const robot::GroundTruth& truth = plant.ground_truth();
      const Mat3 R_WB = RotationFromQuat(truth.quat_WB(0), truth.quat_WB(1), truth.quat_WB(2),
                                         truth.quat_WB(3));
      for (int leg = 0; leg < kNumLegs; ++leg) {
        ASSERT_TRUE(truth.foot_contact[leg]);
        const Vec3 F = FootForceFromTorques(m, leg, model::LegJointsOf(s.joints.q, leg),
                                            model::LegJointsOf(s.joints.tau, leg), R_WB);
        max_error = std::max(max_error, (F - truth.contact_force_W[leg]).cwiseAbs().maxCoeff());
        ++samples;
      }
    }
    pd.Compute(s, &cmd);
    plant.WriteCommand(cmd);
    ASSERT_TRUE(plant.Advance());
  }
  std::printf("[contact] torque-implied foot force vs measured: max error %.2f N (m g %.1f N)\n",
              max_error, mg);
  EXPECT_GT(samples, 0);
  // SPEC section 7's tolerance for commanded against measured contact forces
  EXPECT_LT(max_error, 0.05 * mg);
}

}  // namespace
}  // namespace hector::control
