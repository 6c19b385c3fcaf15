#include "hector/control/chain_gravity.h"

namespace hector::control {

template <int N>
Eigen::Matrix<double, N, 1> ChainGravityTorque(const model::Chain<N>& chain,
                                               const model::ChainKinematics<N>& kin,
                                               const Mat3& R_WB, double end_load_mass) {
  // upward support force per unit mass, in B: -g_B = R_WB^T (g e_z)
  const Vec3 up_B = R_WB.transpose() * Vec3(0.0, 0.0, kGravity);
  Eigen::Matrix<double, N, 1> tau = Eigen::Matrix<double, N, 1>::Zero();
  for (int i = 0; i < N; ++i) {
    const model::LinkInertia& link = chain.links[i].inertia;
    const Vec3 p_BCi = kin.p_BL[i] + kin.R_BL[i] * link.p_LC;
    const Vec3 f_B = link.mass * up_B;
    // revolute joint j <= i: tau_j += (a_j x (p_Ci - p_Lj)) . f
    for (int j = 0; j <= i; ++j) {
      const Vec3 axis_B = kin.R_BL[j] * chain.links[j].axis_L;
      tau(j) += axis_B.cross(p_BCi - kin.p_BL[j]).dot(f_B);
    }
  }
  if (end_load_mass != 0.0) {
    const Vec3 f_B = end_load_mass * up_B;
    tau += kin.J_B.template topRows<3>().transpose() * f_B;
  }
  return tau;
}

template Vec5 ChainGravityTorque<kLegJoints>(const model::LegChain&, const model::LegKinematics&,
                                             const Mat3&, double);
template Vec3 ChainGravityTorque<kArmJoints>(const model::ArmChain&, const model::ArmKinematics&,
                                             const Mat3&, double);

}  // namespace hector::control
