// External-wrench observer on the robot's momentum (SPEC sections 4 and 10: sustained pushes,
// unmodelled loads).
//
// The SRBD of the MPC says
//   d/dt (m v_C)   = sum_m F_m - (m + sigma_o m_o) g e_z + f_ext
//   d/dt (I_W w)   = sum_m (r_m x F_m + M_m) + sigma_o r_o x (-m_o g e_z) + m_ext
// with F_m, M_m the stance wrenches the controller commanded (there are no foot force sensors).
// A first-order momentum observer (De Luca's generalized-momentum observer applied to the SRBD)
//   r(t) = K (p(t) - p(0) - integral_0^t (known forces + r) ds)
// gives dr/dt = K (f_ext - r): the estimate is the external force through a first-order low
// pass of bandwidth K [rad/s], without differentiating the measured velocity. The same on the
// angular momentum I_W w gives m_ext (off by default: the SRBD's angular momentum ignores the
// legs' own motion, so its residual is dominated by model error while stepping).
//
// Frames: everything in W; forces in N, moments in N m about the CoM. Allocation-free.
#pragma once

#include <span>

#include "hector/common/types.h"
#include "hector/common/visit.h"

namespace hector::control {

/// Where the external-wrench estimate enters the MPC (external_wrench.use): nowhere, in
/// double-stance balance only, or also while walking (where leg swing dynamics bias it).
enum class ExternalWrenchUse { kOff, kBalance, kAlways };
inline constexpr EnumName<ExternalWrenchUse> kExternalWrenchUseNames[] = {
    {ExternalWrenchUse::kOff, "off"},
    {ExternalWrenchUse::kBalance, "balance"},
    {ExternalWrenchUse::kAlways, "always"}};
/// Name table of ExternalWrenchUse (common/visit.h).
constexpr std::span<const EnumName<ExternalWrenchUse>> EnumNames(ExternalWrenchUse) {
  return kExternalWrenchUseNames;
}

/// Settings of the observer and of how the controller uses the estimate
/// (config/controller.yaml, group external_wrench).
struct ExternalWrenchConfig {
  /// where the estimate goes into the MPC
  ExternalWrenchUse use = ExternalWrenchUse::kBalance;
  double force_bandwidth = 10.0;   // rad/s, K of the force observer
  double moment_bandwidth = 0.0;   // rad/s, K of the moment observer (0: not estimated)
  double max_force = 60.0;         // N, |f_ext| limit (per horizontal axis and vertical)
  double max_moment = 10.0;        // N m, |m_ext| limit per axis
  /// balance: the CoM set point leans into a sustained horizontal push by
  /// lean_gain * (-h f_ext,xy / (m g)), the static shift that keeps the centre of pressure
  /// between the feet (h = CoM height above the feet), at most lean_max
  double lean_gain = 1.0;
  double lean_max = 0.06;          // m
  /// the leaned CoM stays this far inside the feet's support (toe, heel, foot lines)
  double lean_margin = 0.03;       // m

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("use", &use,
             "where the external-wrench estimate enters the MPC (balance: double-stance "
             "balance only; always: also walking)");
    a->Visit("force_bandwidth", &force_bandwidth, "force observer bandwidth [rad/s]",
             Range{0, 1000});
    a->Visit("moment_bandwidth", &moment_bandwidth,
             "moment observer bandwidth [rad/s] (0: off)", Range{0, 1000});
    a->Visit("max_force", &max_force, "external force estimate limit [N]", Range{0, 1e4});
    a->Visit("max_moment", &max_moment, "external moment estimate limit [N m]", Range{0, 1e4});
    a->Visit("lean_gain", &lean_gain, "fraction of the static lean into a push",
             Range{0, 2});
    a->Visit("lean_max", &lean_max, "largest balance lean into a push [m]", Range{0, 0.3});
    a->Visit("lean_margin", &lean_margin,
             "leaned CoM stays this far inside the feet's support [m]", Range{0, 0.3});
  }
};

/// Momentum-based observer of the external force (and optionally moment) on the SRBD.
class WrenchObserver {
 public:
  /// Starts the observer at the current momentum with a zero estimate.
  void Reset(double mass, const Vec3& v_WC, const Mat3& inertia_W, const Vec3& w_W);

  /// One step of length dt [s]: v_WC, w_W the measured CoM velocity and angular velocity,
  /// inertia_W the SRBD inertia in W, force_W / moment_W the known wrench on the body over the
  /// step (commanded stance wrenches, gravity and payload weight; moment about the CoM).
  void Update(const ExternalWrenchConfig& config, double dt, const Vec3& v_WC,
              const Mat3& inertia_W, const Vec3& w_W, const Vec3& force_W,
              const Vec3& moment_W);

  /// Changes the mass whose momentum m v_WC the observer tracks (a held payload moves with
  /// the robot: m + m_o), keeping the unexplained momentum, so the estimate does not jump.
  void SetMass(double mass, const Vec3& v_WC) {
    p_hat_ += (mass - mass_) * v_WC;
    mass_ = mass;
  }
  double mass() const { return mass_; }

  /// Stops the observer (off the MPC states); the estimate reads zero.
  void Deactivate() {
    active_ = false;
    f_ext_.setZero();
    m_ext_.setZero();
  }

  bool active() const { return active_; }
  const Vec3& force_W() const { return f_ext_; }    // N
  const Vec3& moment_W() const { return m_ext_; }   // N m

 private:
  bool active_ = false;
  double mass_ = 0.0;
  Vec3 p_hat_ = Vec3::Zero();  // observer's linear momentum [kg m/s]
  Vec3 l_hat_ = Vec3::Zero();  // observer's angular momentum [kg m^2/s]
  Vec3 f_ext_ = Vec3::Zero();
  Vec3 m_ext_ = Vec3::Zero();
};

}  // namespace hector::control
