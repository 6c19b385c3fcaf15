#include "hector/control/chain_gravity.h"

#include <gtest/gtest.h>

#include "control/control_test_util.h"
#include "hector/model/kinematics.h"

namespace hector::control {
namespace {

// potential energy g sum m_i z_Ci (+ load at the end point) of a chain, trunk at the origin
template <int N>
double Potential(const model::Chain<N>& chain, const Eigen::Matrix<double, N, 1>& q,
                 const Mat3& R_WB, double load) {
  model::ChainKinematics<N> kin;
  model::ComputeChainKinematics(chain, q, &kin);
  double v = 0.0;
  for (int i = 0; i < N; ++i) {
    const Vec3 p_BC = kin.p_BL[i] + kin.R_BL[i] * chain.links[i].inertia.p_LC;
    v += chain.links[i].inertia.mass * kGravity * (R_WB * p_BC).z();
  }
  v += load * kGravity * (R_WB * kin.p_BE).z();
  return v;
}

// the holding torque is the gradient of the potential energy
template <int N>
void CheckAgainstPotential(const model::Chain<N>& chain, const Eigen::Matrix<double, N, 1>& q,
                           const Mat3& R_WB, double load) {
  model::ChainKinematics<N> kin;
  model::ComputeChainKinematics(chain, q, &kin);
  const Eigen::Matrix<double, N, 1> tau = ChainGravityTorque(chain, kin, R_WB, load);
  constexpr double h = 1e-6;
  for (int j = 0; j < N; ++j) {
    Eigen::Matrix<double, N, 1> dq = Eigen::Matrix<double, N, 1>::Zero();
    dq(j) = h;
    const double grad =
        (Potential(chain, Eigen::Matrix<double, N, 1>(q + dq), R_WB, load) -
         Potential(chain, Eigen::Matrix<double, N, 1>(q - dq), R_WB, load)) / (2 * h);
    EXPECT_NEAR(tau(j), grad, 1e-6) << "joint " << j;
  }
}

TEST(ChainGravityTest, LegTorqueIsThePotentialGradient) {
  const model::RobotModel& m = test::Humanoid();
  test::Random rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int leg = trial % 2;
    CheckAgainstPotential(m.legs[leg], rng.LegAngles(m, leg), rng.Rotation(), 0.0);
  }
}

TEST(ChainGravityTest, ArmTorqueWithLoadIsThePotentialGradient) {
  const model::RobotModel& m = test::Humanoid();
  test::Random rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    CheckAgainstPotential(m.arms[trial % 2], rng.Vector<3>(-1.0, 1.0), rng.Rotation(),
                          trial * 0.2);
  }
}

TEST(ChainGravityTest, ZeroForVerticalAxesOnly) {
  // a hip-yaw joint (vertical axis, trunk level) feels no gravity torque
  const model::RobotModel& m = test::Humanoid();
  model::LegKinematics kin;
  model::ComputeLegKinematics(m, kLeft, model::LegJointsOf(m.q_nominal, kLeft), &kin);
  const Vec5 tau = ChainGravityTorque(m.legs[kLeft], kin, Mat3::Identity());
  EXPECT_NEAR(tau(model::kHipYaw), 0.0, 1e-9);
  EXPECT_GT(tau.norm(), 0.1);
}

}  // namespace
}  // namespace hector::control
