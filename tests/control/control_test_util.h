// Shared helpers of the control tests: the repository's robot models (built from the MJCF by
// sim/model_loader) and random inputs from a fixed-seed RNG (STYLE.md section 9).
#pragma once

#include <random>
#include <string>

#include "hector/common/rotation.h"
#include "hector/common/types.h"
#include "hector/model/robot_model.h"
#include "hector/sim/model_loader.h"

namespace hector::control::test {

inline std::string ModelFile(const std::string& name) {
  return std::string(HECTOR_SOURCE_DIR) + "/models/" + name;
}

/// The humanoid RobotModel (loaded once per test binary).
inline const model::RobotModel& Humanoid() {
  static const model::RobotModel model = sim::LoadRobotModel(ModelFile("hector_humanoid.xml"));
  return model;
}

/// The biped RobotModel.
inline const model::RobotModel& Biped() {
  static const model::RobotModel model = sim::LoadRobotModel(ModelFile("hector_biped.xml"));
  return model;
}

/// Uniform random numbers in [lo, hi] from a seeded engine.
class Random {
 public:
  explicit Random(unsigned seed) : engine_(seed) {}
  double Uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  template <int N>
  Eigen::Matrix<double, N, 1> Vector(double lo, double hi) {
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v(i) = Uniform(lo, hi);
    return v;
  }
  /// Leg joint angles inside the joint ranges (margin 0.1 rad).
  Vec5 LegAngles(const model::RobotModel& m, int leg) {
    Vec5 q;
    for (int j = 0; j < kLegJoints; ++j) {
      const model::JointLimits& l = m.legs[leg].links[j].limits;
      q(j) = Uniform(l.q_min + 0.1, l.q_max - 0.1);
    }
    return q;
  }
  /// A rotation with roll and pitch within +-0.3 rad and any yaw.
  Mat3 Rotation() {
    return RotationFromEulerZyx(Vec3(Uniform(-0.3, 0.3), Uniform(-0.3, 0.3), Uniform(-3, 3)));
  }

 private:
  std::mt19937 engine_;
};

/// Rotation vector of R (log map), for small finite differences.
inline Vec3 RotationVector(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace hector::control::test
