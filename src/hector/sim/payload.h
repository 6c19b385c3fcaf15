// Payloads as real MuJoCo bodies (issue #15 item 1; SPEC sections 4 and 10): each payload is
// a free body in the scene (a box or a ball, with its own mass and inertia). Picking it
// switches on equality constraints between the payload and the hands, taken from the poses at
// the pick, so the robot feels the payload's weight, its inertia and the impulse of the pick;
// dropping switches them off and the payload falls (or flies off with the hands' velocity:
// a throw). Two hands (the humanoid) hold it at two points, a connect at each hand site: a
// weld to both forearms would leave two 3-DoF arms and one rigid body no freedom (6 + 6
// against 12 constraints), and the hands could then move it only through the welds'
// softness, with internal wrenches the arm torques read as load (docs/payload_estimation.md).
// One hand body (the biped's trunk, no arms) holds it with a weld. Constraints rather than a
// contact grasp: HECTOR's hands are spheres without fingers (the paper's payloads are held by
// a gripper or strapped), and the constraints carry the full load through the arms' joints,
// which is what the arm and leg torques must resist.
//
// A payload with a start position (`p0_W`) rests in the scene from t = 0 (on the floor, a
// table, a conveyor) and the pick only succeeds when the hands are within `grasp_reach` of
// it; it is then held where it is (each grip holds the payload's point at its hand, or its
// pose relative to the trunk, as at the pick: no jump onto the hands, and its offset from the
// hands' centre, PayloadOutcome::grasp_offset_B, is whatever the reach left); one without
// appears between the hands at t_pick, moving with them (handed over: the scenarios that only
// need a held mass; on the biped, strapped to the trunk at trunk_offset_B). Parked payloads
// (not yet handed over) are welded to the world below the floor with their collisions off.
//
// The held mass may vary over time (SPEC "varying load": a container being filled):
// `mass_profile` (t [s], m [kg]) breakpoints, linear in between, scale the body's mass and
// inertia while it is held.
//
// Each payload's release (position, velocity, the hands' velocity, the trunk) and its first
// contact after it (the landing point of a throw, the touchdown on a conveyor) are recorded
// for the metrics (PayloadOutcome). The payloads' geoms also collide with the scene objects
// (terrain.objects: table, conveyor), which the robot never touches.
//
// Frames and units: W world; SI units. No heap in Update().
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "hector/common/types.h"
#include "hector/sim/payload_config.h"

namespace hector::sim {

/// Mass [kg] of `spec` at time t while held: its profile interpolated (held flat outside its
/// breakpoints), or spec.mass without one.
double PayloadMassAt(const PayloadSpec& spec, double t);

/// MJCF sections (worldbody and equality) adding the payload bodies payload_<i> and their
/// welds (grip to `hand_bodies`, parked to the world) for the scene. Box and ball inertias are
/// the solid ones of their shape and mass.
std::string PayloadSceneXml(const std::vector<PayloadSpec>& payloads,
                            const std::vector<std::string>& hand_bodies);

/// The hand bodies a payload is welded to: both forearms in the humanoid form (their hand
/// sites left_hand / right_hand mark where it is held), the trunk in the biped form.
std::vector<std::string> PayloadHandBodies(const mjModel* m);

/// What happened to one payload (ground truth for the metrics), W, SI units.
struct PayloadOutcome {
  // m, B (trunk frame): the payload's centre from the hands' centre (without hands: from
  // the strap point trunk_offset_B) at the pick, the offset the welds hold from then on;
  // 0 for a handed-over payload, which appears there
  Vec3 grasp_offset_B = Vec3::Zero();
  bool released = false;          // dropped (or thrown) after a pick
  double t_release = 0.0;         // s
  Vec3 p_release_W = Vec3::Zero();      // m, payload centre at the release
  Vec3 v_release_W = Vec3::Zero();      // m/s, payload centre velocity at the release
  Vec3 v_hands_release_W = Vec3::Zero();  // m/s, hands' centre velocity at the release
  Vec3 p_trunk_release_W = Vec3::Zero();  // m, trunk origin at the release
  bool landed = false;            // touched anything after the release
  double t_land = 0.0;            // s, first contact after the release
  Vec3 p_land_W = Vec3::Zero();   // m, that contact's point
  int land_geom = -1;             // the geom it first touched
};

/// What happens to the payloads at run time (see the file comment).
class PayloadSet {
 public:
  /// How close [m] the hands' centre must be to a resting payload's surface to pick it.
  static constexpr double kGraspReach = 0.06;

  /// Finds the payload bodies and welds of `payloads` (built with PayloadSceneXml) in m.
  /// Throws ConfigError when they are missing.
  void Setup(const mjModel* m, const std::vector<PayloadSpec>& payloads);
  /// Back to the start: welds as built, masses at their nominal value.
  void Reset(mjModel* m, mjData* d);
  /// Picks, drops and mass changes due at d->time (call before each mj_step). No heap.
  void Update(mjModel* m, mjData* d);

  int size() const { return static_cast<int>(items_.size()); }
  /// Index of the payload held now, or -1.
  int held() const { return held_; }
  /// Mass [kg] held now (0 without a payload).
  double held_mass(const mjModel* m) const;
  /// Whether payload i was picked (its grip switched on) at its t_pick.
  bool picked(int i) const { return items_[i].picked; }
  /// Picks that failed because the hands were out of reach (resting payloads).
  int failed_picks() const { return failed_picks_; }
  /// Body id of payload i.
  int body(int i) const { return items_[i].body; }
  /// Release and first contact after it of payload i.
  const PayloadOutcome& outcome(int i) const { return items_[i].outcome; }
  /// A geom (not payload i's own) that payload i touches in d's contacts now, or -1.
  int TouchedGeom(const mjModel* m, const mjData* d, int i) const;
  /// Force [N, W] of d's contacts on payload i (from the floor and the scene objects: a held
  /// payload still touching the table it was picked from). No heap.
  Vec3 ContactForce(const mjModel* m, const mjData* d, int i) const;

 private:
  struct Item {
    PayloadSpec spec;
    int body = -1;
    int joint = -1;           // its free joint
    std::vector<int> grips;   // weld ids, one per hand body
    int park = -1;            // world weld while parked (handed-over payloads), else -1
    std::vector<int> geoms;
    double mass0 = 0.0;       // kg, body mass as built
    Vec3 inertia0 = Vec3::Zero();
    bool picked = false;
    bool dropped = false;
    bool pick_tried = false;
    PayloadOutcome outcome;
  };
  void Pick(mjModel* m, mjData* d, Item* item);
  /// The hands' centre and its velocity (W); without hands the trunk point trunk_offset_B.
  void HandsCentre(const mjModel* m, const mjData* d, const Item& item, Vec3* c, Vec3* v) const;
  void RecordRelease(const mjModel* m, const mjData* d, Item* item) const;
  /// A geom (not the item's) touching the item in d's contacts (its point in *pos_W if not
  /// null), or -1.
  static int ContactOf(const mjData* d, const Item& item, Vec3* pos_W);
  std::vector<Item> items_;
  std::vector<int> hand_bodies_;
  std::vector<int> hand_sites_;       // left_hand, right_hand; empty: the trunk (biped)
  std::vector<int> geom_contype_;     // as built, to restore after parking
  std::vector<int> geom_conaffinity_;
  int held_ = -1;
  int failed_picks_ = 0;
};

}  // namespace hector::sim
