#include "hector/sim/disturbance.h"

#include <algorithm>

#include "hector/common/error.h"

namespace hector::sim {

void DisturbanceSet::Setup(const mjModel* m, const std::vector<Disturbance>& disturbances) {
  disturbances_ = disturbances;
  body_ids_.clear();
  touched_bodies_.clear();
  for (std::size_t i = 0; i < disturbances_.size(); ++i) {
    const Disturbance& dist = disturbances_[i];
    const int id = mj_name2id(m, mjOBJ_BODY, dist.body.c_str());
    if (id <= 0) {
      throw ConfigError("disturbances", 0, "disturbances[" + std::to_string(i) + "].body",
                        "no body named '" + dist.body + "' in the model");
    }
    body_ids_.push_back(id);
    if (std::find(touched_bodies_.begin(), touched_bodies_.end(), id) == touched_bodies_.end()) {
      touched_bodies_.push_back(id);
    }
  }
}

void DisturbanceSet::Clear(mjData* d) const {
  for (const int id : touched_bodies_) mju_zero(d->xfrc_applied + 6 * id, 6);
}

void DisturbanceSet::Apply(const mjModel* m, mjData* d, double t) const {
  Clear(d);
  for (std::size_t i = 0; i < disturbances_.size(); ++i) {
    const Disturbance& dist = disturbances_[i];
    if (t < dist.t || t >= dist.t + dist.duration) continue;
    // xfrc_applied: [force; torque] in W at the body CoM (xipos)
    mjtNum* row = d->xfrc_applied + 6 * body_ids_[i];
    for (int k = 0; k < 3; ++k) {
      row[k] += dist.force_W[k];
      row[3 + k] += dist.torque_W[k];
    }
  }
}

Vec3 DisturbanceSet::ForceAt(int body_id, double t) const {
  Vec3 f = Vec3::Zero();
  for (std::size_t i = 0; i < disturbances_.size(); ++i) {
    const Disturbance& dist = disturbances_[i];
    if (body_ids_[i] == body_id && t >= dist.t && t < dist.t + dist.duration) {
      f += dist.force_W;
    }
  }
  return f;
}

Vec3 DisturbanceSet::TotalForceAt(double t) const {
  Vec3 f = Vec3::Zero();
  for (const Disturbance& dist : disturbances_) {
    if (t >= dist.t && t < dist.t + dist.duration) f += dist.force_W;
  }
  return f;
}

}  // namespace hector::sim
