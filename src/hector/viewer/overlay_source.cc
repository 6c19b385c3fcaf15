#include "hector/viewer/overlay_source.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "hector/common/rotation.h"
#include "hector/control/fsm/fsm.h"
#include "hector/gait/gait_scheduler.h"
#include "hector/model/robot_model.h"
#include "hector/mpc/srbd_dynamics.h"

namespace hector::viewer {
namespace {

constexpr double kMinCopForce = 5.0;  // N, total vertical force below which no CoP is drawn

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), format, a, b, c);
  return buffer;
}

// z of the 2D cross product (b - a) x (c - a)
double Cross(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// convex hull of points in the x-y plane, counter-clockwise (Andrew's monotone chain); the z of
// each corner is kept. Two points give a segment, one a point.
void ConvexHull(std::vector<Vec3> points, std::vector<Vec3>* hull) {
  hull->clear();
  std::sort(points.begin(), points.end(), [](const Vec3& a, const Vec3& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (points.size() < 3) {
    *hull = points;
    return;
  }
  std::vector<Vec3>& h = *hull;
  h.resize(2 * points.size());
  std::size_t k = 0;
  for (const Vec3& p : points) {  // lower hull
    while (k >= 2 && Cross(h[k - 2], h[k - 1], p) <= 0.0) --k;
    h[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper hull
    while (k >= lower && Cross(h[k - 2], h[k - 1], points[i]) <= 0.0) --k;
    h[k++] = points[i];
  }
  h.resize(k - 1);
}

}  // namespace

void FillOverlayFrame(const scenario::ClosedLoop& loop, const OverlayContext& context,
                      OverlayFrame* frame) {
  const sim::MujocoPlant& plant = loop.plant();
  const robot::GroundTruth& truth = plant.ground_truth();
  const model::RobotModel& robot = loop.robot();
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  const control::HectorController* controller = loop.controller();
  const control::ControllerTelemetry* tm =
      controller != nullptr ? &controller->telemetry() : nullptr;

  // feet: measured contact and force (plant), MPC stance and force, footholds of swing feet
  std::vector<Vec3> support_points;
  double cop_weight = 0.0;
  Vec3 cop_sum = Vec3::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    FootOverlay& foot = frame->feet[leg];
    foot.p_WF = truth.p_WF[leg];
    foot.in_contact = truth.foot_contact[leg];
    foot.f_measured_W = truth.contact_force_W[leg];
    const bool mpc_running = tm != nullptr && (tm->state == control::FsmState::kBalance ||
                                               tm->state == control::FsmState::kWalk);
    foot.mpc_stance = mpc_running && tm->stance[leg];
    foot.f_mpc_W = mpc_running ? Vec3(tm->wrench_W.segment<3>(3 * leg)) : Vec3::Zero();
    foot.has_foothold = mpc_running && !tm->stance[leg];
    foot.foothold_W = mpc_running ? tm->foothold_W[leg] : Vec3::Zero();
    if (!foot.in_contact) continue;
    // toe and heel of the line foot along the foot site's x axis (W)
    const std::string site_name = model::kSideNames[leg] + std::string("_foot");
    const int site = mj_name2id(m, mjOBJ_SITE, site_name.c_str());
    if (site >= 0) {
      const mjtNum* R = d->site_xmat + 9 * site;  // row-major R_WF
      const Vec3 x_F(R[0], R[3], R[6]);
      support_points.push_back(foot.p_WF + robot.toe_length * x_F);
      support_points.push_back(foot.p_WF - robot.heel_length * x_F);
    } else {
      support_points.push_back(foot.p_WF);
    }
    // CoP of this foot on its sole plane: M = (r - p_WF) x F with r - p_WF = (dx, dy, 0)
    const Vec3& f = truth.contact_force_W[leg];
    const Vec3& moment = truth.contact_moment_W[leg];
    if (f.z() > 1e-6) {
      const Vec3 cop = foot.p_WF + Vec3(-moment.y() / f.z(), moment.x() / f.z(), 0.0);
      cop_sum += f.z() * cop;
      cop_weight += f.z();
    }
  }
  ConvexHull(support_points, &frame->support_polygon_W);
  frame->has_cop = cop_weight > kMinCopForce;
  frame->cop_W = frame->has_cop ? Vec3(cop_sum / cop_weight) : Vec3::Zero();

  // the MPC's predicted CoM path x[0..h]
  frame->com_path_W.clear();
  if (tm != nullptr && (tm->state == control::FsmState::kBalance ||
                        tm->state == control::FsmState::kWalk)) {
    const mpc::MpcPlan& plan = controller->mpc().plan();
    if (plan.valid) {
      for (int k = 0; k <= plan.horizon && k < plan.states.cols(); ++k) {
        frame->com_path_W.emplace_back(plan.states(mpc::kPx, k), plan.states(mpc::kPy, k),
                                       plan.states(mpc::kPz, k));
      }
    }
  }

  // the payload held now: a cube of its mass at r_o (B) from the CoM
  const Mat3 R_WB = RotationFromQuat(truth.quat_WB(0), truth.quat_WB(1), truth.quat_WB(2),
                                     truth.quat_WB(3));
  frame->has_payload = false;
  const double t = plant.time();
  for (const scenario::PayloadConfig& p : loop.config().scenario.payloads) {
    if (t < p.t_pick || t >= p.t_drop || p.mass <= 0.0) continue;
    frame->has_payload = true;
    frame->payload_p_W = truth.p_WC + R_WB * p.r_o;
    frame->payload_R_W = R_WB;
    frame->payload_half_size = Vec3::Constant(0.5 * std::cbrt(p.mass / context.payload_density));
    break;
  }

  // text panel
  const control::OperatorCommand& cmd = loop.operator_command();
  frame->panel.clear();
  frame->panel.push_back(
      {"state", tm != nullptr ? std::string(control::FsmStateName(tm->state)) : "PD fixture"});
  frame->panel.push_back({"command", Format("vx %.2f  vy %.2f m/s  yaw %.2f rad/s", cmd.vx,
                                            cmd.vy, cmd.yaw_rate) +
                                         "  " + gait::GaitName(cmd.gait)});
  if (tm != nullptr && tm->mpc_updates > 0) {
    frame->panel.push_back({"MPC solve", Format("%.0f us", tm->mpc_solve_s * 1e6)});
  }
  if (context.realtime_factor > 0.0) {
    frame->panel.push_back({"real time", Format("%.2fx", context.realtime_factor)});
  }
  if (loop.config().scenario.control.state_source == estimation::StateSourceKind::kEstimator) {
    const estimation::BaseState& est = loop.base_state();
    const Vec3 rpy_error = EulerZyxFromRotation(R_WB.transpose() * est.R_WB);
    frame->panel.push_back({"estimate err", Format("%.1f mm  yaw %.2f deg",
                                                   1e3 * (est.p_WB - truth.p_WB).norm(),
                                                   rpy_error.z() * 180.0 / std::numbers::pi)});
  }
  frame->panel.push_back({"arrows", "red measured, green MPC force"});

  // caption: title, time and forward speed (yaw frame Y, as the command) against the command
  const double yaw = EulerZyxFromRotation(R_WB).z();
  const double vx_Y = std::cos(yaw) * truth.v_WC.x() + std::sin(yaw) * truth.v_WC.y();
  frame->caption = (context.title.empty() ? std::string() : context.title + "   ") +
                   Format("t = %.2f s   forward speed %.2f m/s (command %.2f)", t, vx_Y, cmd.vx);
}

}  // namespace hector::viewer
