// Figures of a run folder as PNG, drawn by gnuplot from log.csv (SPEC section 10: "metrics
// (JSON), a CSV log, plots and optionally a video"); log_reader.h reads the log. The figures
// follow the paper's results plots:
//   com.png       CoM position x, y, z (W) and velocity against the MPC reference and the
//                 command, the horizontal velocity in the trunk's yaw frame Y (the frame of
//                 the command; rotated by the log's yaw_rad)
//   forces.png    the detail figure: per foot (one column each), the MPC's forces and moments
//                 (W, moments about the foot point) beside the measured ones, over a window
//                 of a few seconds (PlotOptions::detail_window, `--plot-window`, the
//                 scenario's plot_window; else DetailWindow chooses 3 s from the log)
//   torques.png   commanded joint torques per joint with the robot model's peak torque (and
//                 90 % of it); with payloads the arm joints, which hold them, are titled so
//                 and scaled to their torques and 0 (the limit lines off the scale unless
//                 reached), so the load is readable
//   payload.png   only for runs with payloads (the scenario's, or a held mass in the log):
//                 the payload mass as the plant holds it (payload_true_kg), as the load
//                 schedule gives it (payload_scheduled_kg, what the controller uses with
//                 payload_source scenario) and as the controller estimates it
//                 (payload_mass_est_kg); each hand (B, from the trunk origin) against its
//                 target per axis, and both hands' tracking errors
//   yaw.png       yaw rate against the commanded yaw rate, yaw against the reference yaw
//   attitude.png  trunk roll and pitch
//   external.png  the applied push against the controller's external-force estimate
//   estimator.png the state estimate (trunk position, velocity in W, roll/pitch/yaw) against
//                 the ground truth, with the intervals without VIO (fused sample older than
//                 0.05 s) shaded and the feet's slip flags marked; only for runs on the
//                 estimator (est_vio_age_s has data)
// All but forces.png span the whole run. Every panel marks the pushes (shaded, from the log's
// push_f*_W_N columns) and the payload picks and drops (vertical lines, from the scenario:
// PlotOptions::payloads, which also name the mass), and sets its y range from
// the data in its time window (the measured contact forces and moments without their
// touchdown spikes: RobustRange), not from constants.
// Only columns present in the header with at least one finite value are drawn, so the same
// code serves logs with and without the MPC columns. The gnuplot script is written next to
// the log as plots.gp, so a user can edit it and rerun `cd RUN_DIR && gnuplot plots.gp`;
// `hector plot RUN_DIR` (app/plot_command.h) redraws a finished run.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hector/common/types.h"
#include "hector/model/robot_model.h"
#include "hector/scenario/log_reader.h"
#include "hector/scenario/scenario_config.h"

namespace hector::scenario {

/// Peak torque of one joint, drawn on its torque panel as +-peak and +-limit_fraction * peak.
struct JointTorqueLimit {
  std::string joint;   // MJCF joint name, e.g. "left_knee" (the log's tau_cmd_<joint>_Nm)
  double peak = 0.0;   // N m
};

/// A time interval of a run [s], t0 < t1.
struct TimeWindow {
  double t0 = 0.0;
  double t1 = 0.0;
};

/// A payload held from t_pick to t_drop (scenario payloads[]), marked as two vertical lines.
struct PayloadMark {
  double t_pick = 0.0;  // s
  double t_drop = 0.0;  // s
  double mass = 0.0;    // kg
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
  /// Time window [t0, t1] of the force and moment figure [s]; none: DetailWindow's choice.
  std::optional<TimeWindow> detail_window;
  double detail_window_s = 3.0;     // s, length of the window DetailWindow chooses
  /// Payload picks and drops marked on every panel, from the scenario's payloads[]
  /// (PlotOptionsFor(robot, scenario), `hector plot` from the run folder's config.yaml).
  std::vector<PayloadMark> payloads;
};

/// Options for a run of `robot`: its peak torques (model::JointLimitsOf, read from the MJCF)
/// and the title (the scenario name).
PlotOptions PlotOptionsFor(const model::RobotModel& robot, const std::string& title);

/// Options for a run of `scenario` on `robot`: PlotOptionsFor(robot, scenario.name) with the
/// scenario's plot_window as the detail window and its payloads as marks.
PlotOptions PlotOptionsFor(const model::RobotModel& robot, const ScenarioConfig& scenario);

/// An interval in which the plant pushed the robot: consecutive log rows with a nonzero
/// push_f*_W_N, from the first such row to the first row after it without.
struct PushWindow {
  double t0 = 0.0;                 // s
  double t1 = 0.0;                 // s
  Vec3 peak_W = Vec3::Zero();      // N, the push of largest magnitude in the interval, W
};

/// The pushes in a log (push_fx_W_N, push_fy_W_N, push_fz_W_N against t_s), in time order;
/// none when the columns are missing.
std::vector<PushWindow> PushWindows(const CsvTable& log);

/// A short label of a push, e.g. "push 30 N +x", "push 28 N +x-y" (|peak_W| and the axes
/// holding over 30 % of it).
std::string PushLabel(const PushWindow& push);

/// The window of the force and moment figure: options.detail_window when set; else
/// options.detail_window_s (or the whole log, when shorter) starting 0.5 s before the first
/// push or payload pick or drop in the log, or centred on the middle of the log without one;
/// its start on a 0.1 s grid, shifted to lie within the log's t_s. None when the log has no
/// time values.
std::optional<TimeWindow> DetailWindow(const CsvTable& log, const PlotOptions& options);

/// Range [lo, hi] of the finite samples, robust to spikes shorter than spike_width / 2
/// samples (a touchdown's force peak): each sample is replaced by the median of the
/// spike_width samples around it (odd, >= 1), then lo and hi are the low_percentile and
/// high_percentile (in [0, 100]) of the filtered samples. A sustained excursion (a push's
/// response, a fall) is kept. None when no sample is finite.
std::optional<std::array<double, 2>> RobustRange(std::span<const double> samples,
                                                 int spike_width = 5,
                                                 double low_percentile = 0.5,
                                                 double high_percentile = 99.5);

/// Title on the figures: options.title, or the last component of run_dir when it is empty.
std::string PlotTitle(const PlotOptions& options, const std::string& run_dir);

/// A gnuplot script and the PNG files (names relative to the run folder) it writes.
struct PlotScript {
  std::string text;
  std::vector<std::string> figures;
};

/// Builds the script that draws the figures from "log.csv" in the working directory, for the
/// log's columns with data (ColumnsWithData): y ranges from its values (RobustRange, with a
/// margin and room for the legend), the push windows and payload marks on every panel and the
/// detail window (DetailWindow) as the x range of forces.png. Figures with nothing to draw are
/// left out. Pure function: no file or process access.
PlotScript BuildPlotScript(const CsvTable& log, const std::string& title,
                           const PlotOptions& options);

/// The script for a log of which only the column names (with data) are known: the same
/// figures, autoscaled y ranges, no push marks, the detail window only when the options set it.
PlotScript BuildPlotScript(const std::vector<std::string>& columns, const std::string& title,
                           const PlotOptions& options);

/// Reads run_dir/log.csv (ReadCsvTable), writes run_dir/plots.gp and runs gnuplot in run_dir
/// (io::RunProcess), titled PlotTitle(options, run_dir). Returns the
/// full paths of the PNG files written. On failure (no log, no gnuplot on PATH, gnuplot
/// error) returns what was written, possibly nothing, and sets *error (if not null) to a
/// message naming the cause; never throws for these.
std::vector<std::string> WritePlots(const std::string& run_dir, const PlotOptions& options,
                                    std::string* error);
/// WritePlots with default options.
std::vector<std::string> WritePlots(const std::string& run_dir, std::string* error);

}  // namespace hector::scenario
