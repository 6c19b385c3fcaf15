// FillOverlayFrame (viewer/overlay_source.h) on the repository's walk scenario: in double
// stance the measured and MPC forces carry the robot's weight, the support polygon spans both
// line feet and holds the CoP, the CoM path is the MPC's plan starting at the CoM; walking, a
// swinging foot has a foothold and the polygon shrinks to the stance foot; the payload box is
// drawn only while held; the panel names state and estimator error.
#include "hector/viewer/overlay_source.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "hector/scenario/runner.h"

namespace hector::viewer {
namespace {

scenario::RunConfig LoadWalk(const std::vector<std::string>& overrides = {}) {
  scenario::LoadOptions options;
  options.overrides = overrides;
  return scenario::LoadRunConfig(std::string(HECTOR_SOURCE_DIR) + "/scenarios/walk.yaml",
                                 options);
}

void StepTo(scenario::ClosedLoop* loop, double t) {
  while (loop->time() + 0.5 * loop->dt() < t) ASSERT_TRUE(loop->Step().ok);
}

// the panel's value of label ("" when absent)
std::string PanelValue(const OverlayFrame& frame, const std::string& label) {
  for (const OverlayTextLine& line : frame.panel) {
    if (line.label == label) return line.value;
  }
  return "";
}

// z of (b - a) x (p - a) >= 0 for every edge: p inside the counter-clockwise polygon
bool Inside(const std::vector<Vec3>& polygon, const Vec3& p) {
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec3& a = polygon[i];
    const Vec3& b = polygon[(i + 1) % polygon.size()];
    if ((b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x()) < -1e-9) {
      return false;
    }
  }
  return true;
}

TEST(OverlaySourceTest, DoubleStanceCarriesTheWeightInsideTheSupportPolygon) {
  scenario::RunConfig config = LoadWalk();
  scenario::PayloadConfig payload;
  payload.t_pick = 1.2;
  payload.mass = 2.0;
  config.scenario.payloads.push_back(payload);
  scenario::ClosedLoopOptions options;
  options.record = false;
  scenario::ClosedLoop loop(config, options);
  OverlayFrame frame;
  OverlayContext context;
  context.title = "walk";
  context.realtime_factor = 1.5;

  // before the pick: no payload
  StepTo(&loop, 1.0);
  FillOverlayFrame(loop, context, &frame);
  EXPECT_FALSE(frame.has_payload);

  // balancing at 1.4 s (walking starts at 1.5 s), holding the payload
  StepTo(&loop, 1.4);
  FillOverlayFrame(loop, context, &frame);
  const robot::GroundTruth& truth = loop.plant().ground_truth();
  const double weight = loop.robot().total_mass * kGravity;
  double measured_z = 0.0;
  double mpc_z = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const FootOverlay& foot = frame.feet[leg];
    EXPECT_TRUE(foot.in_contact) << leg;
    EXPECT_TRUE(foot.mpc_stance) << leg;
    EXPECT_FALSE(foot.has_foothold) << leg;
    EXPECT_EQ(foot.p_WF, truth.p_WF[leg]);
    measured_z += foot.f_measured_W.z();
    mpc_z += foot.f_mpc_W.z();
  }
  // the robot plus the 2 kg held payload (which the MPC plans for)
  EXPECT_NEAR(measured_z, weight, 0.25 * weight);
  EXPECT_NEAR(mpc_z, weight + payload.mass * kGravity, 0.15 * weight);

  // support polygon: toe and heel of both feet, 0.14 m long and 0.2 m wide, the CoP inside
  ASSERT_EQ(frame.support_polygon_W.size(), 4u);
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (const Vec3& c : frame.support_polygon_W) {
    min_x = std::min(min_x, c.x());
    max_x = std::max(max_x, c.x());
    min_y = std::min(min_y, c.y());
    max_y = std::max(max_y, c.y());
  }
  EXPECT_NEAR(max_x - min_x, loop.robot().toe_length + loop.robot().heel_length, 0.02);
  EXPECT_NEAR(max_y - min_y, truth.p_WF[kLeft].y() - truth.p_WF[kRight].y(), 0.01);
  ASSERT_TRUE(frame.has_cop);
  EXPECT_TRUE(Inside(frame.support_polygon_W, frame.cop_W));

  // the MPC's predicted CoM path: h + 1 points from near the CoM
  const mpc::MpcPlan& plan = loop.controller()->mpc().plan();
  ASSERT_TRUE(plan.valid);
  ASSERT_EQ(static_cast<int>(frame.com_path_W.size()), plan.horizon + 1);
  EXPECT_LT((frame.com_path_W.front() - truth.p_WC).norm(), 0.03);

  // the payload at r_o from the CoM, a 2 kg cube (side 0.126 m at 1000 kg/m^3)
  ASSERT_TRUE(frame.has_payload);
  EXPECT_LT((frame.payload_p_W - truth.p_WC).norm() - payload.r_o.norm(), 1e-9);
  EXPECT_NEAR(2.0 * frame.payload_half_size.x(), 0.126, 0.001);

  // text: state, MPC time, real time factor, estimator error (walk runs on the estimator)
  EXPECT_EQ(PanelValue(frame, "state"), "balance");
  EXPECT_NE(PanelValue(frame, "MPC solve").find("us"), std::string::npos);
  EXPECT_EQ(PanelValue(frame, "real time"), "1.50x");
  EXPECT_NE(PanelValue(frame, "estimate err").find("mm"), std::string::npos);
  EXPECT_NE(frame.caption.find("walk"), std::string::npos);
  EXPECT_NE(frame.caption.find("t = 1.40 s"), std::string::npos) << frame.caption;
}

TEST(OverlaySourceTest, WalkingSwingFootHasAFootholdAndOneFootSupports) {
  scenario::ClosedLoopOptions options;
  options.record = false;
  scenario::ClosedLoop loop(LoadWalk({"control.state_source=ground_truth"}), options);
  OverlayFrame frame;
  StepTo(&loop, 2.0);
  // walk on until one foot swings (contact lost), then check that frame
  bool seen = false;
  for (int tick = 0; tick < 1000 && !seen; ++tick) {
    ASSERT_TRUE(loop.Step().ok);
    FillOverlayFrame(loop, OverlayContext{}, &frame);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const FootOverlay& foot = frame.feet[leg];
      const FootOverlay& other = frame.feet[1 - leg];
      if (foot.in_contact || foot.mpc_stance || !other.in_contact) continue;
      seen = true;
      EXPECT_TRUE(foot.has_foothold);
      // walking forward at 0.6 m/s: the foothold is ahead of the swinging foot's lift-off
      EXPECT_GT(foot.foothold_W.x(), other.p_WF.x() - 0.2);
      EXPECT_TRUE(other.mpc_stance);
      EXPECT_GT(other.f_mpc_W.z(), 0.5 * loop.robot().total_mass * kGravity);
      // one line foot: a segment, toe and heel
      ASSERT_EQ(frame.support_polygon_W.size(), 2u);
      EXPECT_NEAR((frame.support_polygon_W[0] - frame.support_polygon_W[1]).norm(),
                  loop.robot().toe_length + loop.robot().heel_length, 1e-6);
    }
  }
  EXPECT_TRUE(seen) << "no single-stance tick in 1 s of walking";
  EXPECT_EQ(PanelValue(frame, "state"), "walk");
  // ground truth state source: no estimator line
  EXPECT_EQ(PanelValue(frame, "estimate err"), "");
}

}  // namespace
}  // namespace hector::viewer
