// Fills an OverlayFrame (overlays.h) from a running closed loop (scenario/closed_loop.h): the
// plant's measured contact forces and moments (ground truth: forces at the feet, the support
// polygon of the feet in contact, the centre of pressure), the controller's telemetry and
// plan (MPC first-step forces, the predicted CoM path x[0..h], planned footholds, FSM state,
// MPC solve time) and the held payload of the scenario. The drawing code never sees the
// controller; this file is the one place that reads it for the overlays. Used by the video of
// `hector run --video` and by `hector view`.
#pragma once

#include <string>

#include "hector/scenario/closed_loop.h"
#include "hector/viewer/overlays.h"

namespace hector::viewer {

/// What the overlays show that the loop does not know.
struct OverlayContext {
  double realtime_factor = 0.0;  // simulated s per wall s; <= 0: not shown
  std::string title;             // first word of the caption (e.g. the scenario name)
  double payload_density = 1000.0;  // kg/m^3, the payload is drawn as a cube of its mass
};

/// Fills *frame from loop's state after its last Step() (or its initial state). Feet:
/// plant contact flags, ground-on-foot forces at the foot sites; MPC first-step forces and
/// stance of the product controller (none with the PD fixture); footholds of swinging feet;
/// the CoM path of the MPC's current plan (when valid). Support polygon: the convex hull of
/// the toe and heel points (RobotModel toe_length, heel_length along each foot's x axis) of
/// the feet in contact; CoP from the measured forces and moments about the foot sites. Panel:
/// state, command, MPC solve time, real-time factor, estimator-vs-truth error (estimator
/// state source only), arrow legend. Caption: title, time and forward speed against the
/// command. Reuses frame's buffers (allocates only when they grow).
void FillOverlayFrame(const scenario::ClosedLoop& loop, const OverlayContext& context,
                      OverlayFrame* frame);

}  // namespace hector::viewer
