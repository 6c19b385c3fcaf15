// Figures of a run folder as PNG, drawn by gnuplot from log.csv (SPEC section 10: "metrics
// (JSON), a CSV log, plots and optionally a video"); log_reader.h reads the log. The figures
// follow the paper's results plots:
//   com.png       CoM position x, y, z and velocity against the MPC reference and the command
//   forces.png    MPC forces and moments per foot (W), else the measured ground forces
//   torques.png   commanded joint torques per joint with the robot model's peak torque (and
//                 90 % of it)
//   yaw.png       yaw rate against the commanded yaw rate, yaw against the reference yaw
//   attitude.png  trunk roll and pitch
//   external.png  the applied push against the controller's external-force estimate
//   estimator.png the state estimate (trunk position, velocity in W, roll/pitch/yaw) against
//                 the ground truth, with the intervals without VIO (fused sample older than
//                 0.05 s) shaded and the feet's slip flags marked; only for runs on the
//                 estimator (est_vio_age_s has data)
// Only columns present in the header with at least one finite value are drawn, so the same
// code serves logs with and without the MPC columns. The gnuplot script is written next to
// the log as plots.gp, so a user can edit it and rerun `cd RUN_DIR && gnuplot plots.gp`.
#pragma once

#include <string>
#include <vector>

#include "hector/model/robot_model.h"

namespace hector::scenario {

/// Peak torque of one joint, drawn on its torque panel as +-peak and +-limit_fraction * peak.
struct JointTorqueLimit {
  std::string joint;   // MJCF joint name, e.g. "left_knee" (the log's tau_cmd_<joint>_Nm)
  double peak = 0.0;   // N m
};

/// How the figures are drawn.
struct PlotOptions {
  std::string gnuplot = "gnuplot";  // executable, looked up on PATH
  std::string title;                // figure title prefix; empty: the run folder's name
  int width_px = 1200;              // figure size in pixels (each PNG)
  int height_px = 800;
  /// Peak torques per joint, from the robot model (PlotOptionsFor); a joint without an entry
  /// gets no limit lines.
  std::vector<JointTorqueLimit> torque_limits;
  double limit_fraction = 0.9;      // SPEC section 10: "torques within limits" threshold
};

/// Options for a run of `robot`: its peak torques (model::JointLimitsOf, read from the MJCF)
/// and the title (the scenario name).
PlotOptions PlotOptionsFor(const model::RobotModel& robot, const std::string& title);

/// Title on the figures: options.title, or the last component of run_dir when it is empty.
std::string PlotTitle(const PlotOptions& options, const std::string& run_dir);

/// A gnuplot script and the PNG files (names relative to the run folder) it writes.
struct PlotScript {
  std::string text;
  std::vector<std::string> figures;
};

/// Builds the script that draws the figures from "log.csv" in the working directory, using
/// only the given columns (names as in the log header). Figures with nothing to draw are left
/// out. Pure function: no file or process access.
PlotScript BuildPlotScript(const std::vector<std::string>& columns, const std::string& title,
                           const PlotOptions& options);

/// Reads run_dir/log.csv (log_reader.h), writes run_dir/plots.gp and runs gnuplot in run_dir
/// (io::RunProcess), titled PlotTitle(options, run_dir). Returns the
/// full paths of the PNG files written. On failure (no log, no gnuplot on PATH, gnuplot
/// error) returns what was written, possibly nothing, and sets *error (if not null) to a
/// message naming the cause; never throws for these.
std::vector<std::string> WritePlots(const std::string& run_dir, const PlotOptions& options,
                                    std::string* error);
/// WritePlots with default options.
std::vector<std::string> WritePlots(const std::string& run_dir, std::string* error);

}  // namespace hector::scenario
