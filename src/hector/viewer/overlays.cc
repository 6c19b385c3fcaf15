#include "hector/viewer/overlays.h"

#include <string>

namespace hector::viewer {
namespace {

// the next free geom of scene with type, size, pos, orientation and colour set, or nullptr
// when the buffer is full
mjvGeom* NewGeom(mjvScene* scene, int type, const Vec3& size, const Vec3& pos, const Mat3& R,
                 const std::array<float, 4>& rgba) {
  if (scene->ngeom >= scene->maxgeom) return nullptr;
  mjvGeom* geom = scene->geoms + scene->ngeom;
  mjtNum size_m[3] = {size.x(), size.y(), size.z()};
  mjtNum pos_m[3] = {pos.x(), pos.y(), pos.z()};
  mjtNum mat[9];
  // mjtNum matrices are row-major, Eigen's column-major
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) mat[3 * i + j] = R(i, j);
  }
  mjv_initGeom(geom, type, size_m, pos_m, mat, rgba.data());
  geom->category = mjCAT_DECOR;
  geom->objtype = mjOBJ_UNKNOWN;
  geom->objid = -1;
  geom->segid = scene->ngeom;
  ++scene->ngeom;
  return geom;
}

// a connector (arrow, capsule) of radius width from a to b; false when the scene is full
bool AddConnector(mjvScene* scene, int type, double width, const Vec3& a, const Vec3& b,
                  const std::array<float, 4>& rgba) {
  mjvGeom* geom = NewGeom(scene, type, Vec3::Zero(), Vec3::Zero(), Mat3::Identity(), rgba);
  if (geom == nullptr) return false;
  mjv_makeConnector(geom, type, width, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  return true;
}

bool AddSphere(mjvScene* scene, double radius, const Vec3& p, const std::array<float, 4>& rgba) {
  return NewGeom(scene, mjGEOM_SPHERE, Vec3::Constant(radius), p, Mat3::Identity(), rgba) !=
         nullptr;
}

// MuJoCo 2.2.2 draws an mjGEOM_ARROW half as long as the connector it was made for (measured:
// a connector of 1 m drew 0.48 m next to a 1 m capsule), so arrows are made twice as long
constexpr double kArrowConnectorPerDrawnLength = 2.0;

// an arrow from p along force f_W (N), drawn |f| force_scale long; nothing below min_force
bool AddForceArrow(mjvScene* scene, const OverlayStyle& style, const Vec3& p, const Vec3& f_W,
                   double width, const std::array<float, 4>& rgba) {
  if (!f_W.allFinite() || f_W.norm() < style.min_force) return true;
  return AddConnector(scene, mjGEOM_ARROW, width, p,
                      p + kArrowConnectorPerDrawnLength * style.force_scale * f_W, rgba);
}

}  // namespace

int AddOverlayGeoms(const OverlayFrame& frame, const OverlayStyle& style, mjvScene* scene) {
  const int start = scene->ngeom;
  const Vec3 lift(0.0, 0.0, style.ground_lift);
  const Vec3 pair_offset(style.force_pair_offset, 0.0, 0.0);
  // contact forces: measured (plant) and planned (MPC first step), side by side at each foot
  for (const FootOverlay& foot : frame.feet) {
    if (style.show_measured_forces && foot.in_contact &&
        !AddForceArrow(scene, style, foot.p_WF - pair_offset, foot.f_measured_W,
                       style.arrow_width, style.measured_force_rgba)) {
      return scene->ngeom - start;
    }
    if (style.show_mpc_forces && foot.mpc_stance &&
        !AddForceArrow(scene, style, foot.p_WF + pair_offset, foot.f_mpc_W, style.arrow_width,
                       style.mpc_force_rgba)) {
      return scene->ngeom - start;
    }
  }
  // planned footholds: flat discs on the ground
  if (style.show_footholds) {
    for (const FootOverlay& foot : frame.feet) {
      if (!foot.has_foothold || !foot.foothold_W.allFinite()) continue;
      const Vec3 size(2.0 * style.marker_radius, 2.0 * style.marker_radius, style.ground_lift);
      if (NewGeom(scene, mjGEOM_CYLINDER, size, foot.foothold_W + lift, Mat3::Identity(),
                  style.foothold_rgba) == nullptr) {
        return scene->ngeom - start;
      }
    }
  }
  // the MPC's predicted CoM path: a sphere per step, segments between them
  if (style.show_com_path) {
    const std::vector<Vec3>& path = frame.com_path_W;
    for (std::size_t k = 0; k < path.size(); ++k) {
      if (!AddSphere(scene, 1.6 * style.path_width, path[k], style.com_path_rgba)) {
        return scene->ngeom - start;
      }
      if (k + 1 < path.size() && !AddConnector(scene, mjGEOM_CAPSULE, style.path_width, path[k],
                                               path[k + 1], style.com_path_rgba)) {
        return scene->ngeom - start;
      }
    }
  }
  // support polygon edges (closed when it has an area) and the centre of pressure
  if (style.show_support) {
    const std::vector<Vec3>& corners = frame.support_polygon_W;
    const std::size_t n = corners.size();
    const std::size_t edges = n >= 3 ? n : (n == 2 ? 1 : 0);
    for (std::size_t i = 0; i < edges; ++i) {
      if (!AddConnector(scene, mjGEOM_CAPSULE, style.polygon_width, corners[i] + lift,
                        corners[(i + 1) % n] + lift, style.polygon_rgba)) {
        return scene->ngeom - start;
      }
    }
    if (frame.has_cop && frame.cop_W.allFinite() &&
        !AddSphere(scene, style.marker_radius, frame.cop_W + lift, style.cop_rgba)) {
      return scene->ngeom - start;
    }
  }
  // the held payload as a box
  if (style.show_payload && frame.has_payload) {
    NewGeom(scene, mjGEOM_BOX, frame.payload_half_size, frame.payload_p_W, frame.payload_R_W,
            style.payload_rgba);
  }
  return scene->ngeom - start;
}

void DrawOverlayText(const OverlayFrame& frame, const OverlayStyle& style,
                     const mjrRect& viewport, const mjrContext* context) {
  if (!style.show_text) return;
  if (!frame.panel.empty()) {
    std::string labels;
    std::string values;
    for (const OverlayTextLine& line : frame.panel) {
      if (!labels.empty()) {
        labels += '\n';
        values += '\n';
      }
      labels += line.label;
      values += line.value;
    }
    mjr_overlay(style.font, mjGRID_TOPLEFT, viewport, labels.c_str(), values.c_str(), context);
  }
  if (!frame.caption.empty()) {
    mjr_overlay(style.font, mjGRID_BOTTOMLEFT, viewport, frame.caption.c_str(), nullptr,
                context);
  }
}

}  // namespace hector::viewer
