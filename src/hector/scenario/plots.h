// Figures of a run folder as PNG, drawn by gnuplot from log.csv (SPEC section 10: "metrics
// (JSON), a CSV log, plots and optionally a video"). The figures follow the paper's results
// plots:
//   com.png       CoM position x, y, z and velocity against the MPC reference and the command
//   forces.png    MPC forces and moments per foot (W), else the measured ground forces
//   torques.png   commanded joint torques per joint with the peak (and 90 % of peak) limits
//   yaw.png       yaw rate against the commanded yaw rate, yaw against the reference yaw
//   attitude.png  trunk roll and pitch
// Only columns present in the header with at least one finite value are drawn, so the same
// code serves logs with and without the MPC columns. The gnuplot script is written next to
// the log as plots.gp, so a user can edit it and rerun `cd RUN_DIR && gnuplot plots.gp`.
#pragma once

#include <string>
#include <vector>

namespace hector::scenario {

/// How the figures are drawn.
struct PlotOptions {
  std::string gnuplot = "gnuplot";  // executable, looked up on PATH
  int width_px = 1200;              // figure size in pixels (each PNG)
  int height_px = 800;
  double peak_torque = 33.5;        // N m, every joint but the knee (SPEC section 3)
  double knee_peak_torque = 51.9;   // N m, knee (SPEC section 3)
  double limit_fraction = 0.9;      // SPEC section 10: "torques within limits" threshold
};

/// Names in the header line of a CSV file, in order. Empty with *error set (if error is not
/// null) when the file cannot be read or has no header.
std::vector<std::string> ReadCsvHeader(const std::string& csv_path, std::string* error);

/// Header columns of a CSV file that hold at least one finite value (NaN-only columns, such
/// as MPC columns of a run that never reached the MPC, are left out: gnuplot stops a script
/// on a plot with no valid point). Empty with *error set when the file cannot be read.
std::vector<std::string> ReadCsvColumnsWithData(const std::string& csv_path, std::string* error);

/// Title used on the figures: the "scenario" string of run_dir/metrics.json when present and
/// non-empty, else the last component of run_dir.
std::string ScenarioTitle(const std::string& run_dir);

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

/// Reads run_dir/log.csv, writes run_dir/plots.gp and runs gnuplot in run_dir. Returns the
/// full paths of the PNG files written. On failure (no log, no gnuplot on PATH, gnuplot
/// error) returns what was written, possibly nothing, and sets *error (if not null) to a
/// message naming the cause; never throws for these.
std::vector<std::string> WritePlots(const std::string& run_dir, const PlotOptions& options,
                                    std::string* error);
/// WritePlots with default options.
std::vector<std::string> WritePlots(const std::string& run_dir, std::string* error);

}  // namespace hector::scenario
