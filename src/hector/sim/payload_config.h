// Payload bodies of the scene as data (no MuJoCo types): shape, size, mass, start position,
// pick and drop times, mass profile. The plant's side is payload.h.
#pragma once

#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "hector/common/types.h"
#include "hector/common/visit.h"

namespace hector::sim {

/// Shape of a payload body.
enum class PayloadShape { kBox, kBall };
inline constexpr EnumName<PayloadShape> kPayloadShapeNames[] = {{PayloadShape::kBox, "box"},
                                                                {PayloadShape::kBall, "ball"}};
/// Name table of PayloadShape (common/visit.h).
constexpr std::span<const EnumName<PayloadShape>> EnumNames(PayloadShape) {
  return kPayloadShapeNames;
}

/// One payload of the scene.
struct PayloadSpec {
  PayloadShape shape = PayloadShape::kBox;
  Vec3 size = Vec3(0.15, 0.15, 0.15);  // m: box edge lengths, ball diameter in x
  double mass = 1.0;                    // kg, at the pick (and without a profile)
  std::optional<Vec3> p0_W;             // m, start position of the centre; none: handed over
  double t_pick = 0.0;                  // s
  double t_drop = 1e6;                  // s
  std::vector<std::pair<double, double>> mass_profile;  // (t [s], mass [kg]), sorted by t
  // m, B: where a handed-over payload is strapped on a robot without hands (the biped), from
  // the trunk origin
  Vec3 trunk_offset_B = Vec3(0.2, 0.0, 0.0);
};

}  // namespace hector::sim
