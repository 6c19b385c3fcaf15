// The project's overlays on a MuJoCo scene (SPEC section 12, issue #16): contact forces per
// foot as arrows (measured by the plant and planned by the MPC), the MPC's predicted CoM path
// over the horizon, the planned footholds, the support polygon and the centre of pressure, the
// held payload, a text panel and a caption. Used by the headless video (`hector run --video`,
// video_recorder.h) and the interactive viewer (`hector view`).
//
// The drawing code reads only an OverlayFrame, a plain struct in world coordinates: it knows
// nothing of the controller. overlay_source.h fills one from a running scenario::ClosedLoop.
//
// Usage (any renderer):
//   mjv_updateScene(m, d, &option, nullptr, &camera, mjCAT_ALL, &scene);
//   viewer::AddOverlayGeoms(frame, style, &scene);       // 3D: arrows, path, polygon, boxes
//   mjr_render(viewport, &scene, &context);
//   viewer::DrawOverlayText(frame, style, viewport, &context);  // 2D: panel and caption
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "hector/common/types.h"

namespace hector::viewer {

/// One foot's overlay data, all in W.
struct FootOverlay {
  Vec3 p_WF = Vec3::Zero();          // m, foot contact site (sole, at the ankle projection)
  bool in_contact = false;           // the plant's contact flag
  Vec3 f_measured_W = Vec3::Zero();  // N, measured force of the ground on the foot, at p_WF
  bool mpc_stance = false;           // the MPC's first step has this foot in stance
  Vec3 f_mpc_W = Vec3::Zero();       // N, the MPC's first-step force of the ground on the foot
  bool has_foothold = false;         // a planned touchdown point (the foot swings)
  Vec3 foothold_W = Vec3::Zero();    // m, planned foothold
};

/// One row of the text panel: a label (left column) and its value (right column).
struct OverlayTextLine {
  std::string label;
  std::string value;
};

/// What the overlays show in one frame, in W (m, N). Filled by the caller (overlay_source.h
/// from a ClosedLoop); empty vectors and false flags draw nothing.
struct OverlayFrame {
  std::array<FootOverlay, kNumLegs> feet{};  // kLeft, kRight
  std::vector<Vec3> com_path_W;              // m, MPC predicted CoM x[0..h] (column 0 first)
  // m, corners of the support polygon (convex, in order around it), on the ground
  std::vector<Vec3> support_polygon_W;
  bool has_cop = false;
  Vec3 cop_W = Vec3::Zero();                 // m, centre of pressure of the measured forces
  bool has_payload = false;                  // a payload is held now
  Vec3 payload_p_W = Vec3::Zero();           // m, payload centre
  Mat3 payload_R_W = Mat3::Identity();       // payload box orientation (R_WB of the trunk)
  Vec3 payload_half_size = Vec3::Zero();     // m, box half sizes along the payload axes
  std::vector<OverlayTextLine> panel;        // text panel (top left)
  std::string caption;                       // one line at the bottom: time and a metric
};

/// Colours (RGBA, 0..1), sizes and switches of the overlays.
struct OverlayStyle {
  double force_scale = 1.0 / 400.0;  // m of arrow per N of force (1 m per 400 N)
  double min_force = 5.0;            // N, shorter forces draw no arrow
  double arrow_width = 0.012;        // m, arrow shaft radius
  double path_width = 0.006;         // m, CoM path segment radius
  double marker_radius = 0.02;       // m, foothold and CoP markers
  double polygon_width = 0.004;      // m, support polygon edge radius
  double ground_lift = 0.003;        // m, polygon and footholds drawn this far above them
  // m, the measured and the MPC arrow of a foot start this far on either side of it along W x
  // (both stay visible when they agree)
  double force_pair_offset = 0.02;
  std::array<float, 4> measured_force_rgba{0.95f, 0.15f, 0.1f, 1.0f};  // red
  std::array<float, 4> mpc_force_rgba{0.1f, 0.85f, 0.2f, 1.0f};        // green
  std::array<float, 4> com_path_rgba{0.1f, 0.6f, 1.0f, 1.0f};          // blue
  std::array<float, 4> foothold_rgba{1.0f, 0.8f, 0.0f, 1.0f};          // yellow
  std::array<float, 4> polygon_rgba{1.0f, 0.5f, 0.0f, 1.0f};           // orange
  std::array<float, 4> cop_rgba{0.9f, 0.1f, 0.9f, 1.0f};               // magenta
  std::array<float, 4> payload_rgba{0.6f, 0.4f, 0.2f, 0.8f};           // brown
  bool show_measured_forces = true;
  bool show_mpc_forces = true;
  bool show_com_path = true;
  bool show_footholds = true;
  bool show_support = true;  // support polygon and CoP
  bool show_payload = true;
  bool show_text = true;     // panel and caption
  int font = mjFONT_NORMAL;  // mjtFont of the panel and caption
};

/// Appends the overlay geoms of frame to scene (call after mjv_updateScene, before
/// mjr_render): arrows from each foot along its forces (drawn |F| force_scale long; the geom's
/// size[2] is twice that, as MuJoCo 2.2.2 draws arrows at half their size[2]), the CoM
/// path as connected segments with a sphere per step, foothold discs, the support polygon's
/// edges, a CoP sphere and the payload box. Stops quietly when the scene's geom buffer is
/// full. Returns the number of geoms added.
int AddOverlayGeoms(const OverlayFrame& frame, const OverlayStyle& style, mjvScene* scene);

/// Draws frame's text panel (top left, labels and values in two columns) and caption
/// (bottom left) with mjr_overlay into viewport of the current buffer (call after
/// mjr_render). Nothing when style.show_text is false.
void DrawOverlayText(const OverlayFrame& frame, const OverlayStyle& style,
                     const mjrRect& viewport, const mjrContext* context);

}  // namespace hector::viewer
