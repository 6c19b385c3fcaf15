// External pushes on the robot (SPEC section 10, push scenario): a timed wrench on a body,
// applied through mjData::xfrc_applied, i.e. at the body's centre of mass, expressed in W.
// The push itself (sim::Disturbance) is plain data in disturbance_config.h.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "hector/common/types.h"
#include "hector/sim/disturbance_config.h"

namespace hector::sim {

/// Applies a list of disturbances. Setup resolves body names (ConfigError when unknown) and
/// allocates; Apply does not allocate.
class DisturbanceSet {
 public:
  void Setup(const mjModel* m, const std::vector<Disturbance>& disturbances);
  /// Writes the wrench active at time `t` [s] into xfrc_applied of every body that has a
  /// disturbance (those rows are overwritten; other bodies are left alone).
  void Apply(const mjModel* m, mjData* d, double t) const;
  /// Zeroes the rows this set writes.
  void Clear(mjData* d) const;
  /// Total force [N] in W active at time t on body `body_id` (for tests and logs).
  Vec3 ForceAt(int body_id, double t) const;
  /// Total force [N] in W of every disturbance active at time t (any body).
  Vec3 TotalForceAt(double t) const;
  const std::vector<Disturbance>& disturbances() const { return disturbances_; }

 private:
  std::vector<Disturbance> disturbances_;
  std::vector<int> body_ids_;       // per disturbance
  std::vector<int> touched_bodies_; // unique body ids
};

}  // namespace hector::sim
