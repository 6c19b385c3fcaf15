#include "hector/sim/payload.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hector/common/error.h"
#include "hector/sim/terrain.h"

namespace hector::sim {
namespace {

std::string Name(int i) { return "payload_" + std::to_string(i); }

// solid box (edge lengths) or ball (diameter size.x) inertia about the centre [kg m^2]
Vec3 SolidInertia(const PayloadSpec& p) {
  if (p.shape == PayloadShape::kBall) {
    const double r = 0.5 * p.size.x();
    return Vec3::Constant(0.4 * p.mass * r * r);
  }
  const Vec3 s2 = p.size.cwiseProduct(p.size);
  return p.mass / 12.0 * Vec3(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
}

// where a handed-over payload waits: below the floor, apart from the others
Vec3 ParkPosition(int i) { return Vec3(0.0, 2.0 * i, -3.0); }

// pos/quat of body b in W
void BodyPose(const mjData* d, int b, Vec3* p, mjtNum q[4]) {
  *p = Vec3(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
  mju_copy4(q, d->xquat + 4 * b);
}

// weld relpose of body2 in body1's frame from the current poses:
// relpos = R1^T (p2 - p1), relquat = q1^-1 q2
void CaptureRelpose(const mjData* d, int body1, int body2, mjtNum* eq_data) {
  Vec3 p1, p2;
  mjtNum q1[4], q2[4], q1_inv[4], rel[3], dp[3];
  BodyPose(d, body1, &p1, q1);
  BodyPose(d, body2, &p2, q2);
  for (int k = 0; k < 3; ++k) dp[k] = p2[k] - p1[k];
  mju_negQuat(q1_inv, q1);
  mju_rotVecQuat(rel, dp, q1_inv);
  mjtNum relquat[4];
  mju_mulQuat(relquat, q1_inv, q2);
  mju_zero3(eq_data);  // anchor: body2's origin
  mju_copy3(eq_data + 3, rel);
  mju_copy4(eq_data + 6, relquat);
}

// connect anchors of a point grasp at the hand site: the site in body1's frame and the same
// point in body2's frame, from the current poses
void CaptureHandPoint(const mjData* d, int body1, int site, int body2, mjtNum* eq_data) {
  for (int j = 0; j < 2; ++j) {
    const int b = j == 0 ? body1 : body2;
    mjtNum dp[3];
    for (int k = 0; k < 3; ++k) dp[k] = d->site_xpos[3 * site + k] - d->xpos[3 * b + k];
    mju_mulMatTVec(eq_data + 3 * j, d->xmat + 9 * b, dp, 3, 3);
  }
}

int Lookup(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw ConfigError("payloads", 0, name, "not in the scene (built without payloads?)");
  return id;
}

}  // namespace

double PayloadMassAt(const PayloadSpec& spec, double t) {
  const auto& prof = spec.mass_profile;
  if (prof.empty()) return spec.mass;
  if (t <= prof.front().first) return prof.front().second;
  if (t >= prof.back().first) return prof.back().second;
  for (std::size_t k = 1; k < prof.size(); ++k) {
    if (t <= prof[k].first) {
      const double t0 = prof[k - 1].first, t1 = prof[k].first;
      const double a = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
      return prof[k - 1].second + a * (prof[k].second - prof[k - 1].second);
    }
  }
  return prof.back().second;
}

std::string PayloadSceneXml(const std::vector<PayloadSpec>& payloads,
                            const std::vector<std::string>& hand_bodies) {
  if (payloads.empty()) return "";
  std::ostringstream xml;
  xml.precision(17);
  xml << "  <worldbody>\n";
  for (std::size_t i = 0; i < payloads.size(); ++i) {
    const PayloadSpec& p = payloads[i];
    const Vec3 pos = p.p0_W ? *p.p0_W : ParkPosition(static_cast<int>(i));
    const Vec3 inertia = SolidInertia(p);
    const std::string name = Name(static_cast<int>(i));
    xml << "    <body name=\"" << name << "\" pos=\"" << pos.x() << " " << pos.y() << " "
        << pos.z() << "\">\n"
        << "      <freejoint name=\"" << name << "\"/>\n"
        << "      <inertial pos=\"0 0 0\" mass=\"" << p.mass << "\" diaginertia=\""
        << inertia.x() << " " << inertia.y() << " " << inertia.z() << "\"/>\n";
    // like the robot's geoms (contype 1, conaffinity 0): it rests on the floor and terrain
    // but never collides with the robot, which holds it through the welds
    // and on the scene objects (their conaffinity bit)
    xml << "      <geom name=\"" << name << "\" contype=\"" << (1 | kObjectContactBit)
        << "\" conaffinity=\"0\" condim=\"3\""
        << " friction=\"0.8 0.005 0.0001\" rgba=\"0.85 0.55 0.15 1\" ";
    if (p.shape == PayloadShape::kBall) {
      xml << "type=\"sphere\" size=\"" << 0.5 * p.size.x() << "\"/>\n";
    } else {
      xml << "type=\"box\" size=\"" << 0.5 * p.size.x() << " " << 0.5 * p.size.y() << " "
          << 0.5 * p.size.z() << "\"/>\n";
    }
    xml << "    </body>\n";
  }
  xml << "  </worldbody>\n  <equality>\n";
  for (std::size_t i = 0; i < payloads.size(); ++i) {
    const std::string name = Name(static_cast<int>(i));
    for (std::size_t h = 0; h < hand_bodies.size(); ++h) {
      // two hands: a point grasp at each hand (connect, set at the pick): 3-DoF arms cannot
      // move a body welded rigidly to both forearms (the loop would have no freedom left);
      // one hand body (the trunk, no arms): a weld
      const char* kind = hand_bodies.size() > 1 ? "connect" : "weld";
      xml << "    <" << kind << " name=\"" << name << "_grip_" << h << "\" body1=\""
          << hand_bodies[h] << "\" body2=\"" << name << "\""
          << (hand_bodies.size() > 1 ? " anchor=\"0 0 0\"" : "") << " active=\"false\"/>\n";
    }
    if (!payloads[i].p0_W) {
      xml << "    <weld name=\"" << name << "_park\" body1=\"world\" body2=\"" << name
          << "\"/>\n";
    }
  }
  xml << "  </equality>\n";
  return xml.str();
}

std::vector<std::string> PayloadHandBodies(const mjModel* m) {
  if (mj_name2id(m, mjOBJ_BODY, "left_forearm") >= 0 &&
      mj_name2id(m, mjOBJ_BODY, "right_forearm") >= 0) {
    return {"left_forearm", "right_forearm"};
  }
  return {"trunk"};
}

void PayloadSet::Setup(const mjModel* m, const std::vector<PayloadSpec>& payloads) {
  items_.clear();
  hand_bodies_.clear();
  hand_sites_.clear();
  for (const std::string& h : PayloadHandBodies(m)) {
    hand_bodies_.push_back(Lookup(m, mjOBJ_BODY, h));
  }
  if (hand_bodies_.size() == 2) {
    hand_sites_ = {Lookup(m, mjOBJ_SITE, "left_hand"), Lookup(m, mjOBJ_SITE, "right_hand")};
  }
  geom_contype_.assign(m->geom_contype, m->geom_contype + m->ngeom);
  geom_conaffinity_.assign(m->geom_conaffinity, m->geom_conaffinity + m->ngeom);
  for (std::size_t i = 0; i < payloads.size(); ++i) {
    Item item;
    item.spec = payloads[i];
    const std::string name = Name(static_cast<int>(i));
    item.body = Lookup(m, mjOBJ_BODY, name);
    item.joint = Lookup(m, mjOBJ_JOINT, name);
    for (std::size_t h = 0; h < hand_bodies_.size(); ++h) {
      item.grips.push_back(Lookup(m, mjOBJ_EQUALITY, name + "_grip_" + std::to_string(h)));
    }
    if (!item.spec.p0_W) item.park = Lookup(m, mjOBJ_EQUALITY, name + "_park");
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] == item.body) item.geoms.push_back(g);
    }
    item.mass0 = m->body_mass[item.body];
    item.inertia0 = Vec3(m->body_inertia[3 * item.body], m->body_inertia[3 * item.body + 1],
                         m->body_inertia[3 * item.body + 2]);
    items_.push_back(std::move(item));
  }
  held_ = -1;
  failed_picks_ = 0;
}

void PayloadSet::Reset(mjModel* m, mjData* d) {
  held_ = -1;
  failed_picks_ = 0;
  for (Item& item : items_) {
    item.picked = item.dropped = item.pick_tried = false;
    item.outcome = PayloadOutcome{};
    for (int e : item.grips) m->eq_active[e] = 0;
    m->body_mass[item.body] = item.mass0;
    for (int k = 0; k < 3; ++k) m->body_inertia[3 * item.body + k] = item.inertia0[k];
    for (int g : item.geoms) {
      const bool parked = item.park >= 0;
      m->geom_contype[g] = parked ? 0 : geom_contype_[g];
      m->geom_conaffinity[g] = parked ? 0 : geom_conaffinity_[g];
    }
    if (item.park >= 0) {
      // park weld: holds the payload where it was built (relpose in the world = its pose)
      m->eq_active[item.park] = 1;
      mjtNum* data = m->eq_data + mjNEQDATA * item.park;
      const int qadr = m->jnt_qposadr[item.joint];
      mju_zero3(data);
      mju_copy3(data + 3, m->qpos0 + qadr);
      mju_copy4(data + 6, m->qpos0 + qadr + 3);
      mju_copy(d->qpos + qadr, m->qpos0 + qadr, 7);
      mju_zero(d->qvel + m->jnt_dofadr[item.joint], 6);
    }
  }
}

void PayloadSet::HandsCentre(const mjModel* m, const mjData* d, const Item& item, Vec3* c_out,
                             Vec3* v_out) const {
  Vec3 c = Vec3::Zero();
  Vec3 v = Vec3::Zero();
  mjtNum v6[6];
  if (!hand_sites_.empty()) {
    for (int site : hand_sites_) {
      c += Vec3(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]);
      mj_objectVelocity(m, d, mjOBJ_SITE, site, v6, 0);  // [rot; lin] at the site, W
      v += Vec3(v6[3], v6[4], v6[5]);
    }
    c /= static_cast<double>(hand_sites_.size());
    v /= static_cast<double>(hand_sites_.size());
  } else {
    const int b = hand_bodies_.front();
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * b);
    const Vec3 r = R * item.spec.trunk_offset_B;
    c = Vec3(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]) + r;
    mj_objectVelocity(m, d, mjOBJ_BODY, b, v6, 0);
    v = Vec3(v6[3], v6[4], v6[5]) + Vec3(v6[0], v6[1], v6[2]).cross(r);
  }
  *c_out = c;
  *v_out = v;
}

void PayloadSet::RecordRelease(const mjModel* m, const mjData* d, Item* item) const {
  PayloadOutcome& o = item->outcome;
  const int qadr = m->jnt_qposadr[item->joint];
  const int vadr = m->jnt_dofadr[item->joint];
  o.released = true;
  o.t_release = d->time;
  o.p_release_W = Vec3(d->qpos[qadr], d->qpos[qadr + 1], d->qpos[qadr + 2]);
  o.v_release_W = Vec3(d->qvel[vadr], d->qvel[vadr + 1], d->qvel[vadr + 2]);
  Vec3 c;
  HandsCentre(m, d, *item, &c, &o.v_hands_release_W);
  const int trunk = mj_name2id(m, mjOBJ_BODY, "trunk");
  if (trunk >= 0) {
    o.p_trunk_release_W = Vec3(d->xpos[3 * trunk], d->xpos[3 * trunk + 1], d->xpos[3 * trunk + 2]);
  }
}

int PayloadSet::TouchedGeom(const mjModel* m, const mjData* d, int i) const {
  (void)m;
  return ContactOf(d, items_[i], nullptr);
}

Vec3 PayloadSet::ContactForce(const mjModel* m, const mjData* d, int i) const {
  const Item& item = items_[i];
  const auto mine = [&](int g) {
    return std::find(item.geoms.begin(), item.geoms.end(), g) != item.geoms.end();
  };
  Vec3 force_W = Vec3::Zero();
  for (int k = 0; k < d->ncon; ++k) {
    const mjContact& con = d->contact[k];
    const bool mine1 = mine(con.geom1), mine2 = mine(con.geom2);
    if (mine1 == mine2) continue;
    // MuJoCo: the force (contact frame, normal first) acts on geom2 with +, on geom1 with -
    mjtNum f[6];
    mj_contactForce(m, d, k, f);
    Vec3 f_W = Vec3::Zero();
    for (int r = 0; r < 3; ++r) {
      f_W += f[r] * Vec3(con.frame[3 * r], con.frame[3 * r + 1], con.frame[3 * r + 2]);
    }
    force_W += mine2 ? f_W : Vec3(-f_W);
  }
  return force_W;
}

int PayloadSet::ContactOf(const mjData* d, const Item& item, Vec3* pos_W) {
  for (int k = 0; k < d->ncon; ++k) {
    const mjContact& con = d->contact[k];
    const auto mine = [&](int g) {
      return std::find(item.geoms.begin(), item.geoms.end(), g) != item.geoms.end();
    };
    const bool mine1 = mine(con.geom1), mine2 = mine(con.geom2);
    if (mine1 == mine2) continue;
    if (pos_W != nullptr) *pos_W = Vec3(con.pos[0], con.pos[1], con.pos[2]);
    return mine1 ? con.geom2 : con.geom1;
  }
  return -1;
}

void PayloadSet::Pick(mjModel* m, mjData* d, Item* item) {
  const int qadr = m->jnt_qposadr[item->joint];
  const int vadr = m->jnt_dofadr[item->joint];
  // the hands' centre and velocity (W); without hands, the trunk point trunk_offset_B
  Vec3 c, v;
  HandsCentre(m, d, *item, &c, &v);
  if (item->park >= 0) {
    // handed over: the payload appears between the hands, upright in the trunk's yaw, moving
    // with them
    m->eq_active[item->park] = 0;
    for (int k = 0; k < 3; ++k) d->qpos[qadr + k] = c[k];
    const int trunk = mj_name2id(m, mjOBJ_BODY, "trunk");
    const mjtNum* qt = d->xquat + 4 * trunk;
    const double yaw = std::atan2(2.0 * (qt[0] * qt[3] + qt[1] * qt[2]),
                                  1.0 - 2.0 * (qt[2] * qt[2] + qt[3] * qt[3]));
    d->qpos[qadr + 3] = std::cos(0.5 * yaw);
    d->qpos[qadr + 4] = 0.0;
    d->qpos[qadr + 5] = 0.0;
    d->qpos[qadr + 6] = std::sin(0.5 * yaw);
    for (int k = 0; k < 3; ++k) d->qvel[vadr + k] = v[k];
    for (int k = 3; k < 6; ++k) d->qvel[vadr + k] = 0.0;
    for (int g : item->geoms) {
      m->geom_contype[g] = geom_contype_[g];
      m->geom_conaffinity[g] = geom_conaffinity_[g];
    }
    mj_kinematics(m, d);
  } else {
    // resting: the hands must be at the payload (its half extent plus the reach)
    const Vec3 p(d->xpos[3 * item->body], d->xpos[3 * item->body + 1],
                 d->xpos[3 * item->body + 2]);
    const double half = 0.5 * item->spec.size.maxCoeff();
    if ((p - c).norm() > half + kGraspReach) {
      ++failed_picks_;
      return;
    }
  }
  // welded where it is now: each grip holds the payload's current pose relative to its hand
  for (std::size_t h = 0; h < hand_bodies_.size(); ++h) {
    mjtNum* data = m->eq_data + mjNEQDATA * item->grips[h];
    if (hand_sites_.empty()) {
      CaptureRelpose(d, hand_bodies_[h], item->body, data);
    } else {
      CaptureHandPoint(d, hand_bodies_[h], hand_sites_[h], item->body, data);
    }
    m->eq_active[item->grips[h]] = 1;
  }
  item->picked = true;
  // the grasp offset: the payload's centre from the hands' centre, in the trunk frame
  const int trunk = mj_name2id(m, mjOBJ_BODY, "trunk");
  const Vec3 p_WO(d->xpos[3 * item->body], d->xpos[3 * item->body + 1],
                  d->xpos[3 * item->body + 2]);
  if (trunk >= 0) {
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * trunk);
    item->outcome.grasp_offset_B = R_WB.transpose() * (p_WO - c);
  } else {
    item->outcome.grasp_offset_B = p_WO - c;
  }
}

void PayloadSet::Update(mjModel* m, mjData* d) {
  const double t = d->time;
  for (int i = 0; i < size(); ++i) {
    Item& item = items_[i];
    if (!item.pick_tried && t >= item.spec.t_pick) {
      item.pick_tried = true;
      Pick(m, d, &item);
      if (item.picked) held_ = i;
    }
    if (item.picked && !item.dropped && t >= item.spec.t_drop) {
      item.dropped = true;
      for (int e : item.grips) m->eq_active[e] = 0;
      if (held_ == i) held_ = -1;
      RecordRelease(m, d, &item);
    }
    // the first contact after the release (the contacts of the last step)
    if (item.outcome.released && !item.outcome.landed) {
      Vec3 p;
      const int g = ContactOf(d, item, &p);
      if (g >= 0) {
        item.outcome.landed = true;
        item.outcome.t_land = t;
        item.outcome.p_land_W = p;
        item.outcome.land_geom = g;
      }
    }
    if (held_ == i && !item.spec.mass_profile.empty()) {
      const double mass = PayloadMassAt(item.spec, t);
      const double scale = mass / item.mass0;
      m->body_mass[item.body] = mass;
      for (int k = 0; k < 3; ++k) m->body_inertia[3 * item.body + k] = scale * item.inertia0[k];
    }
  }
}

double PayloadSet::held_mass(const mjModel* m) const {
  return held_ >= 0 ? m->body_mass[items_[held_].body] : 0.0;
}

}  // namespace hector::sim
