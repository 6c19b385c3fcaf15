#include "hector/gait/contact_schedule.h"

#include <gtest/gtest.h>

namespace hector::gait {
namespace {

TEST(ContactScheduleTest, StandingIsDoubleStance) {
  GaitConfig g;
  g.standing = true;
  const ContactSchedule s(g);
  HorizonSchedule h;
  s.FillHorizon(1.234, 0.04, 10, &h);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(h.StanceCount(k), 2);
}

TEST(ContactScheduleTest, AlternatingGait) {
  GaitConfig g;
  g.standing = false;
  g.period = 0.4;
  g.duty = 0.5;
  const ContactSchedule s(g, 0.0);
  HorizonSchedule h;
  s.FillHorizon(0.0, 0.04, 10, &h);
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(h.StanceCount(k), 1);
    EXPECT_EQ(h.sigma[kLeft][k], k < 5 ? 1 : 0) << k;
    EXPECT_EQ(h.sigma[kRight][k], k < 5 ? 0 : 1) << k;
  }
  EXPECT_NEAR(s.TimeToTouchdown(kRight, 0.05), 0.15, 1e-12);
  EXPECT_NEAR(s.TimeToLiftoff(kLeft, 0.05), 0.15, 1e-12);
  EXPECT_NEAR(s.Phase(kLeft, 0.5), 0.25, 1e-12);
  EXPECT_NEAR(s.StanceDuration(), 0.2, 1e-12);
  EXPECT_NEAR(s.SwingDuration(), 0.2, 1e-12);
}

TEST(ContactScheduleTest, DoubleSupportWithLongDuty) {
  GaitConfig g;
  g.standing = false;
  g.duty = 0.6;
  const ContactSchedule s(g, 0.0);
  int doubles = 0;
  for (int i = 0; i < 400; ++i) {
    const double t = i * 0.001;
    doubles += s.InContact(kLeft, t) && s.InContact(kRight, t);
    EXPECT_TRUE(s.InContact(kLeft, t) || s.InContact(kRight, t));
  }
  EXPECT_NEAR(doubles, 80, 2);  // 2 x 0.1 duty overlap of a 0.4 s period
}

}  // namespace
}  // namespace hector::gait
