// The overlay geoms (viewer/overlays.h) on an abstract mjvScene (no GL context needed):
// arrows from the foot along the force drawn |F| force_scale long, the CoM path, footholds,
// support polygon and CoP, the payload box, the switches and a full scene.
#include "hector/viewer/overlays.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <vector>

#include "hector/sim/mujoco_util.h"

namespace hector::viewer {
namespace {

static constexpr char kXml[] = R"(
<mujoco model="overlay_test">
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="trunk" pos="0 0 0.8"><freejoint/><geom type="box" size="0.1 0.1 0.1"/></body>
  </worldbody>
</mujoco>
)";

// a scene of the test model after mjv_updateScene, with room for max_geoms geoms
class SceneFixture : public ::testing::Test {
 protected:
  void MakeScene(int max_geoms) {
    sim::InstallMujocoErrorHandlers();
    model_ = sim::LoadModelString(kXml, "overlay_test");
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
    mjv_defaultScene(&scene_);
    mjv_makeScene(model_.get(), &scene_, max_geoms);
    mjvOption option;
    mjv_defaultOption(&option);
    mjvCamera camera;
    mjv_defaultCamera(&camera);
    mjv_updateScene(model_.get(), data_.get(), &option, nullptr, &camera, mjCAT_ALL, &scene_);
    model_geoms_ = scene_.ngeom;
    made_ = true;
  }
  void TearDown() override {
    if (made_) mjv_freeScene(&scene_);
  }
  const mjvGeom& Geom(int i) const { return scene_.geoms[model_geoms_ + i]; }
  bool SameColour(const mjvGeom& g, const std::array<float, 4>& rgba) const {
    for (int i = 0; i < 4; ++i) {
      if (g.rgba[i] != rgba[i]) return false;
    }
    return true;
  }

  sim::ModelPtr model_;
  sim::DataPtr data_;
  mjvScene scene_;
  int model_geoms_ = 0;
  bool made_ = false;
};

// one foot in stance, 200 N up and 40 N forward measured, the MPC asking for 180 N up
OverlayFrame OneFootFrame() {
  OverlayFrame frame;
  FootOverlay& foot = frame.feet[kLeft];
  foot.p_WF = Vec3(0.1, 0.1, 0.0);
  foot.in_contact = true;
  foot.f_measured_W = Vec3(40.0, 0.0, 200.0);
  foot.mpc_stance = true;
  foot.f_mpc_W = Vec3(0.0, 0.0, 180.0);
  return frame;
}

TEST_F(SceneFixture, ForceArrowsStartAtTheFootAndScaleWithTheForce) {
  MakeScene(200);
  OverlayStyle style;
  style.force_scale = 1.0 / 400.0;
  const OverlayFrame frame = OneFootFrame();
  ASSERT_EQ(AddOverlayGeoms(frame, style, &scene_), 2);
  ASSERT_EQ(scene_.ngeom, model_geoms_ + 2);
  // measured arrow: red, from the foot (offset back along x) along F, |F| / 400 m long
  const mjvGeom& measured = Geom(0);
  EXPECT_EQ(measured.type, mjGEOM_ARROW);
  EXPECT_EQ(measured.category, mjCAT_DECOR);
  EXPECT_TRUE(SameColour(measured, style.measured_force_rgba));
  const Vec3 start(0.1 - style.force_pair_offset, 0.1, 0.0);
  EXPECT_NEAR(measured.pos[0], start.x(), 1e-6);
  EXPECT_NEAR(measured.pos[1], start.y(), 1e-6);
  EXPECT_NEAR(measured.pos[2], start.z(), 1e-6);
  // MuJoCo 2.2.2 draws an arrow at half its size[2]: size[2] is twice the drawn length
  const double length = Vec3(40.0, 0.0, 200.0).norm() / 400.0;
  EXPECT_NEAR(measured.size[2], 2.0 * length, 1e-5);
  // the arrow's axis (mat column 2) is the force direction
  const Vec3 axis(measured.mat[2], measured.mat[5], measured.mat[8]);
  EXPECT_NEAR(axis.dot(Vec3(40.0, 0.0, 200.0).normalized()), 1.0, 1e-5);
  // MPC arrow: green, 180 N / 400 = 0.45 m straight up from the other side of the foot
  const mjvGeom& planned = Geom(1);
  EXPECT_TRUE(SameColour(planned, style.mpc_force_rgba));
  EXPECT_NEAR(planned.pos[0], 0.1 + style.force_pair_offset, 1e-6);
  EXPECT_NEAR(planned.size[2], 2.0 * 0.45, 1e-5);
  EXPECT_NEAR(planned.mat[8], 1.0, 1e-6);

  // another scale: twice as long
  scene_.ngeom = model_geoms_;
  style.force_scale = 2.0 / 400.0;
  ASSERT_EQ(AddOverlayGeoms(frame, style, &scene_), 2);
  EXPECT_NEAR(Geom(1).size[2], 2.0 * 0.9, 1e-5);
}

TEST_F(SceneFixture, NoArrowWithoutContactStanceOrForce) {
  MakeScene(200);
  OverlayFrame frame = OneFootFrame();
  frame.feet[kLeft].in_contact = false;           // measured arrow only in contact
  frame.feet[kLeft].f_mpc_W = Vec3(0.0, 0.0, 1.0);  // 1 N < min_force
  frame.feet[kRight].f_measured_W = Vec3(0.0, 0.0, 100.0);  // not in contact, no stance
  frame.feet[kRight].f_mpc_W = Vec3(0.0, 0.0, 100.0);
  EXPECT_EQ(AddOverlayGeoms(frame, OverlayStyle{}, &scene_), 0);
  // the switches turn each kind off
  OverlayStyle off;
  off.show_measured_forces = false;
  off.show_mpc_forces = false;
  EXPECT_EQ(AddOverlayGeoms(OneFootFrame(), off, &scene_), 0);
}

TEST_F(SceneFixture, PathFootholdsSupportCopAndPayload) {
  MakeScene(200);
  OverlayFrame frame;
  for (int k = 0; k < 5; ++k) frame.com_path_W.emplace_back(0.05 * k, 0.0, 0.47);
  frame.feet[kRight].has_foothold = true;
  frame.feet[kRight].foothold_W = Vec3(0.2, -0.1, 0.0);
  frame.support_polygon_W = {Vec3(-0.05, 0.1, 0), Vec3(0.09, 0.1, 0), Vec3(0.09, -0.1, 0),
                             Vec3(-0.05, -0.1, 0)};
  frame.has_cop = true;
  frame.cop_W = Vec3(0.01, 0.0, 0.0);
  frame.has_payload = true;
  frame.payload_p_W = Vec3(0.3, 0.0, 0.6);
  frame.payload_half_size = Vec3(0.05, 0.06, 0.07);
  const OverlayStyle style;
  // 1 foothold + (5 spheres + 4 segments) + 4 edges + CoP + payload
  ASSERT_EQ(AddOverlayGeoms(frame, style, &scene_), 1 + 9 + 4 + 1 + 1);
  const mjvGeom& foothold = Geom(0);
  EXPECT_EQ(foothold.type, mjGEOM_CYLINDER);
  EXPECT_TRUE(SameColour(foothold, style.foothold_rgba));
  EXPECT_NEAR(foothold.pos[0], 0.2, 1e-6);
  EXPECT_NEAR(foothold.pos[1], -0.1, 1e-6);
  // path: sphere at x[0], segment x[0] -> x[1] (a capsule centred between them, 0.05 m long)
  EXPECT_EQ(Geom(1).type, mjGEOM_SPHERE);
  EXPECT_NEAR(Geom(1).pos[2], 0.47, 1e-6);
  EXPECT_EQ(Geom(2).type, mjGEOM_CAPSULE);
  EXPECT_NEAR(Geom(2).pos[0], 0.025, 1e-6);
  EXPECT_NEAR(Geom(2).size[2], 0.025, 1e-6);  // capsule half length
  EXPECT_TRUE(SameColour(Geom(2), style.com_path_rgba));
  // polygon edges lifted above the ground, closed: the last edge ends at the first corner
  const mjvGeom& last_edge = Geom(1 + 9 + 3);
  EXPECT_TRUE(SameColour(last_edge, style.polygon_rgba));
  EXPECT_NEAR(last_edge.pos[0], -0.05, 1e-6);
  EXPECT_NEAR(last_edge.pos[2], style.ground_lift, 1e-6);
  EXPECT_TRUE(SameColour(Geom(1 + 9 + 4), style.cop_rgba));
  const mjvGeom& payload = Geom(1 + 9 + 5);
  EXPECT_EQ(payload.type, mjGEOM_BOX);
  EXPECT_NEAR(payload.size[1], 0.06, 1e-6);
  EXPECT_NEAR(payload.pos[2], 0.6, 1e-6);
}

TEST_F(SceneFixture, TwoCornersAreOneEdgeAndAFullSceneStops) {
  // the model draws 2 geoms (floor, box): room for 3 overlay geoms
  MakeScene(5);
  ASSERT_EQ(model_geoms_, 2);
  OverlayFrame frame;
  frame.support_polygon_W = {Vec3(0, 0, 0), Vec3(0.1, 0, 0)};
  EXPECT_EQ(AddOverlayGeoms(frame, OverlayStyle{}, &scene_), 1);
  // a long path in a scene with room for two more geoms: two added, no overflow
  frame.support_polygon_W.clear();
  for (int k = 0; k < 20; ++k) frame.com_path_W.emplace_back(0.01 * k, 0.0, 0.5);
  EXPECT_EQ(AddOverlayGeoms(frame, OverlayStyle{}, &scene_), scene_.maxgeom - model_geoms_ - 1);
  EXPECT_EQ(scene_.ngeom, scene_.maxgeom);
  EXPECT_EQ(AddOverlayGeoms(frame, OverlayStyle{}, &scene_), 0);
}

}  // namespace
}  // namespace hector::viewer
