#include "hector/scenario/plots.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "hector/io/subprocess.h"
#include "hector/scenario/log_reader.h"

namespace hector::scenario {
namespace {

namespace fs = std::filesystem;

using model::kSideNames;

// line styles defined in the script preamble
constexpr int kStyleLeft = 1;       // left foot / x component / first joint
constexpr int kStyleRight = 2;      // right foot / y component / second joint
constexpr int kStyleThird = 3;      // z component / third joint
constexpr int kStyleReference = 4;  // MPC reference
constexpr int kStyleCommand = 5;    // operator command
constexpr int kStylePeak = 6;       // +-peak torque
constexpr int kStyleLimit = 7;      // +-90 % of peak
constexpr int kStyleLeftThin = 8;   // measured force, left (under the MPC force)
constexpr int kStyleRightThin = 9;  // measured force, right
constexpr int kStyleDropout = 10;   // shaded VIO dropout interval
constexpr int kStyleSlipLeft = 11;  // left foot slip marks
constexpr int kStyleSlipRight = 12; // right foot slip marks

// VIO sample age above which the estimator is shown as running without VIO [s]; the VIO
// rate is 20-30 Hz, so a fused sample is at most ~0.05 s old while VIO works
constexpr double kVioDropoutAge = 0.05;

// One curve of a panel: a column of log.csv against t_s, or a constant.
struct Curve {
  std::string y;  // gnuplot using-expression for y: "\"name\"" or "(expression)"; empty: constant
  double constant = 0.0;
  std::string title;  // empty: notitle
  int style = kStyleLeft;
  // gnuplot plot style; empty: "lines". A curve with a style on the flag axis (on_flags) is
  // drawn against the panel's second y axis, fixed to [0, 1] without tics
  std::string with = {};
  bool on_flags = false;
};

struct Panel {
  std::string title;
  std::string ylabel;
  std::vector<Curve> curves;
};

bool HasFlagCurve(const Panel& panel) {
  return std::any_of(panel.curves.begin(), panel.curves.end(),
                     [](const Curve& c) { return c.on_flags; });
}

struct Figure {
  std::string file;
  std::string title;
  std::vector<Panel> panels;
  int rows = 0;  // panels per column (filled column by column); 0: from the panel count
};

void SetError(std::string* error, const std::string& message) {
  if (error != nullptr) *error = message;
}

// a string literal for a gnuplot script (double quotes, backslash escapes)
std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  out += '"';
  return out;
}

std::string Col(const std::string& name) { return Quote(name); }

std::string FormatNumber(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", v);
  return buffer;
}

class ColumnSet {
 public:
  explicit ColumnSet(const std::vector<std::string>& columns)
      : names_(columns.begin(), columns.end()) {}
  bool Has(const std::string& name) const { return names_.count(name) > 0; }
  bool HasAll(std::initializer_list<std::string> names) const {
    return std::all_of(names.begin(), names.end(), [&](const std::string& n) { return Has(n); });
  }
  bool HasPrefix(const std::string& prefix) const {
    auto it = names_.lower_bound(prefix);
    return it != names_.end() && it->compare(0, prefix.size(), prefix) == 0;
  }

 private:
  std::set<std::string> names_;
};

// adds the curve if its column exists
void AddColumnCurve(const ColumnSet& cols, const std::string& name, const std::string& title,
                    int style, Panel* panel) {
  if (cols.Has(name)) panel->curves.push_back({Col(name), 0.0, title, style});
}

bool HasData(const Panel& panel) {
  return std::any_of(panel.curves.begin(), panel.curves.end(),
                     [](const Curve& c) { return !c.y.empty(); });
}

void AddPanel(Panel panel, Figure* figure) {
  if (HasData(panel)) figure->panels.push_back(std::move(panel));
}

// (a) CoM position and velocity against the MPC reference and the command
Figure ComFigure(const ColumnSet& cols) {
  Figure figure{"com.png", "CoM position and velocity", {}};
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const std::string a = axes[i];
    Panel position{"CoM " + a, a + " [m]", {}};
    AddColumnCurve(cols, "com_" + a + "_m", "CoM " + a, kStyleLeft, &position);
    if (HasData(position)) {
      AddColumnCurve(cols, "com_ref_" + a + "_m", "reference", kStyleReference, &position);
    }
    AddPanel(std::move(position), &figure);
  }
  for (int i = 0; i < 3; ++i) {
    const std::string a = axes[i];
    Panel velocity{"CoM velocity v" + a, "v" + a + " [m/s]", {}};
    AddColumnCurve(cols, "com_v" + a + "_mps", "CoM v" + a, kStyleLeft, &velocity);
    AddColumnCurve(cols, "com_ref_v" + a + "_mps", "reference", kStyleReference, &velocity);
    if (a != "z") AddColumnCurve(cols, "cmd_v" + a + "_mps", "command", kStyleCommand, &velocity);
    AddPanel(std::move(velocity), &figure);
  }
  return figure;
}

// (b) MPC forces and moments per foot, over the measured ground force when both exist
Figure ForcesFigure(const ColumnSet& cols) {
  const bool mpc = cols.HasPrefix("mpc_left_F") || cols.HasPrefix("mpc_right_F");
  Figure figure{"forces.png",
                mpc ? "MPC ground forces and moments per foot (W)"
                    : "measured ground reaction forces per foot (W)",
                {}};
  for (const char* axis : {"z", "x", "y"}) {
    const std::string a = axis;
    Panel panel{"F" + a, "F" + a + " [N]", {}};
    for (int side = 0; side < 2; ++side) {
      const std::string s = kSideNames[side];
      const std::string measured = s + "_grf_" + a + "_N";
      if (mpc) {
        AddColumnCurve(cols, "mpc_" + s + "_F" + a + "_N", s + " MPC", side == 0 ? kStyleLeft : kStyleRight,
                       &panel);
        AddColumnCurve(cols, measured, s + " measured", side == 0 ? kStyleLeftThin : kStyleRightThin,
                       &panel);
      } else {
        AddColumnCurve(cols, measured, s, side == 0 ? kStyleLeft : kStyleRight, &panel);
      }
    }
    AddPanel(std::move(panel), &figure);
  }
  if (mpc) {
    for (const char* axis : {"y", "z", "x"}) {
      const std::string a = axis;
      Panel panel{"M" + a, "M" + a + " [N m]", {}};
      for (int side = 0; side < 2; ++side) {
        const std::string s = kSideNames[side];
        AddColumnCurve(cols, "mpc_" + s + "_M" + a + "_Nm", s + " MPC",
                       side == 0 ? kStyleLeft : kStyleRight, &panel);
      }
      AddPanel(std::move(panel), &figure);
    }
  }
  return figure;
}

// +-peak and +-limit_fraction*peak lines for a torque panel
void AddTorqueLimits(double peak, const PlotOptions& options, Panel* panel) {
  panel->title += " (peak ±" + FormatNumber(peak) + " N m)";
  panel->curves.push_back({"", peak, "peak", kStylePeak});
  panel->curves.push_back({"", -peak, "", kStylePeak});
  const double limit = options.limit_fraction * peak;
  const std::string pct = FormatNumber(100.0 * options.limit_fraction);
  panel->curves.push_back({"", limit, pct + " %", kStyleLimit});
  panel->curves.push_back({"", -limit, "", kStyleLimit});
}

// the larger peak torque of the two sides' joint `suffix`; 0 when neither has one
double PeakTorque(const PlotOptions& options, const char* suffix) {
  double peak = 0.0;
  for (int side = 0; side < kNumLegs; ++side) {
    const std::string joint = model::SidedName(side, suffix);
    for (const JointTorqueLimit& l : options.torque_limits) {
      if (l.joint == joint) peak = std::max(peak, l.peak);
    }
  }
  return peak;
}

// one panel per joint suffix with both sides' torques; false when no column has data
bool AddJointPanel(const ColumnSet& cols, const std::string& prefix, const char* suffix,
                   const PlotOptions& options, Figure* figure) {
  Panel panel{suffix, "torque [N m]", {}};
  for (int side = 0; side < kNumLegs; ++side) {
    AddColumnCurve(cols, prefix + model::SidedName(side, suffix) + "_Nm", kSideNames[side],
                   side == 0 ? kStyleLeft : kStyleRight, &panel);
  }
  if (!HasData(panel)) return false;
  const double peak = PeakTorque(options, suffix);
  if (peak > 0.0) AddTorqueLimits(peak, options, &panel);
  figure->panels.push_back(std::move(panel));
  return true;
}

// (c) commanded (before saturation) joint torques with the peak limits
Figure TorquesFigure(const ColumnSet& cols, const PlotOptions& options) {
  const bool commanded = cols.HasPrefix("tau_cmd_");
  const std::string prefix = commanded ? "tau_cmd_" : "tau_";
  Figure figure{"torques.png",
                commanded ? "commanded joint torques (before saturation)" : "applied joint torques",
                {}};
  for (const char* joint : model::kLegJointSuffixes) {
    AddJointPanel(cols, prefix, joint, options, &figure);
  }
  const int num_leg_panels = static_cast<int>(figure.panels.size());
  for (const char* joint : model::kArmJointSuffixes) {
    AddJointPanel(cols, prefix, joint, options, &figure);
  }
  // legs in the left column, arms (humanoid) in the right one
  if (static_cast<int>(figure.panels.size()) > num_leg_panels && num_leg_panels > 0) {
    figure.rows = std::max(num_leg_panels, static_cast<int>(figure.panels.size()) - num_leg_panels);
  }
  return figure;
}

// (d) yaw rate against the command, yaw against the reference
Figure YawFigure(const ColumnSet& cols) {
  Figure figure{"yaw.png", "yaw rate and heading", {}};
  Panel rate{"yaw rate", "yaw rate [rad/s]", {}};
  if (cols.Has("yaw_rate_W_radps")) {
    AddColumnCurve(cols, "yaw_rate_W_radps", "yaw rate (W z)", kStyleLeft, &rate);
  } else if (cols.HasAll({"roll_rad", "pitch_rad", "wx_B_radps", "wy_B_radps", "wz_B_radps"})) {
    // z row of R_WB (Z-Y-X Euler) times w_B: (R_WB w_B).z
    rate.curves.push_back(
        {"(-sin(column(\"pitch_rad\"))*column(\"wx_B_radps\")"
         " + sin(column(\"roll_rad\"))*cos(column(\"pitch_rad\"))*column(\"wy_B_radps\")"
         " + cos(column(\"roll_rad\"))*cos(column(\"pitch_rad\"))*column(\"wz_B_radps\"))",
         0.0, "yaw rate (W z, from w_B)", kStyleLeft});
  } else {
    AddColumnCurve(cols, "wz_B_radps", "wz_B (approx. yaw rate)", kStyleLeft, &rate);
  }
  if (HasData(rate)) {
    AddColumnCurve(cols, "cmd_yaw_rate_radps", "command", kStyleCommand, &rate);
  }
  AddPanel(std::move(rate), &figure);
  Panel heading{"yaw (unwrapped)", "yaw [rad]", {}};
  if (cols.Has("yaw_rad")) heading.curves.push_back({"(unwrap(column(\"yaw_rad\")))", 0.0, "yaw", kStyleLeft});
  if (cols.Has("yaw_ref_rad") && HasData(heading)) {
    heading.curves.push_back({"(unwrap(column(\"yaw_ref_rad\")))", 0.0, "reference", kStyleReference});
  }
  AddPanel(std::move(heading), &figure);
  return figure;
}

// (f) external force: the applied push (ground truth) and the controller's observer estimate
Figure ExternalForceFigure(const ColumnSet& cols) {
  Figure figure{"external.png", "external force on the robot: applied push and estimate (W)", {}};
  for (const std::string a : {"x", "y", "z"}) {
    Panel panel{"F" + a, "F" + a + " [N]", {}};
    AddColumnCurve(cols, "push_f" + a + "_W_N", "applied push", kStyleReference, &panel);
    AddColumnCurve(cols, "ext_f" + a + "_W_N", "observer estimate", kStyleLeft, &panel);
    AddPanel(std::move(panel), &figure);
  }
  return figure;
}

// shades the intervals where the estimator has gone without a VIO sample for longer than
// kVioDropoutAge (behind the curves: call before adding them)
void AddVioDropouts(const ColumnSet& cols, bool with_title, Panel* panel) {
  if (!cols.Has("est_vio_age_s")) return;
  panel->curves.push_back({"(column(\"est_vio_age_s\") > " + FormatNumber(kVioDropoutAge) +
                               " ? 1 : 0)",
                           0.0,
                           with_title ? "no VIO (age > " + FormatNumber(kVioDropoutAge) + " s)" : "",
                           kStyleDropout, "filledcurves y=0", true});
}

// marks the ticks where the estimator flags a foot as slipping (bottom of the panel: the
// legend covers the top)
void AddSlipMarks(const ColumnSet& cols, bool with_title, Panel* panel) {
  for (int side = 0; side < kNumLegs; ++side) {
    const std::string s = kSideNames[side];
    const std::string name = "est_" + s + "_slip";
    if (!cols.Has(name)) continue;
    panel->curves.push_back({"(column(" + Col(name) + ") > 0.5 ? " + (side == 0 ? "0.06" : "0.02") +
                                 " : NaN)",
                             0.0, with_title ? s + " slip" : "",
                             side == 0 ? kStyleSlipLeft : kStyleSlipRight, "points", true});
  }
}

// a panel of one quantity's estimate against its truth (dashed, over the estimate) on the
// shaded VIO dropouts; no curves when either column is missing. unwrap: angles in (-pi, pi]
// drawn unwrapped. legend: name the dropouts (the slips instead on a panel with slip marks)
Panel EstimatePanel(const ColumnSet& cols, const std::string& title, const std::string& ylabel,
                    const std::string& estimate, const std::string& truth, bool unwrap,
                    bool slips, bool legend) {
  Panel panel{title, ylabel, {}};
  if (!cols.Has(estimate) || !cols.Has(truth)) return panel;
  AddVioDropouts(cols, legend && !slips, &panel);
  if (slips) AddSlipMarks(cols, legend, &panel);
  auto y = [&](const std::string& name) {
    return unwrap ? "(unwrap(column(" + Col(name) + ")))" : Col(name);
  };
  panel.curves.push_back({y(estimate), 0.0, "estimate", kStyleLeft});
  panel.curves.push_back({y(truth), 0.0, "truth", kStyleReference});
  return panel;
}

// (g) the controller's state estimate against the ground truth, with the VIO dropouts and
// the slip flags; only for runs on the estimator (est_vio_age_s has data; it is NaN when the
// controller reads ground truth)
Figure EstimatorFigure(const ColumnSet& cols) {
  Figure figure{"estimator.png", "state estimate against ground truth (W)", {}, 3};
  if (!cols.Has("est_vio_age_s")) return figure;
  // filled column by column: one column per axis, position / velocity / attitude as rows
  const char* axes[] = {"x", "y", "z"};
  const char* angles[] = {"roll", "pitch", "yaw"};
  for (int i = 0; i < 3; ++i) {
    const std::string a = axes[i];
    const std::string angle = angles[i];
    AddPanel(EstimatePanel(cols, "trunk " + a, a + " [m]", "est_trunk_" + a + "_m",
                           "trunk_" + a + "_m", false, false, i == 0),
             &figure);
    AddPanel(EstimatePanel(cols, "trunk velocity v" + a + " (W)", "v" + a + " [m/s]",
                           "est_trunk_v" + a + "_W_mps", "trunk_v" + a + "_W_mps", false, true,
                           i == 0),
             &figure);
    AddPanel(EstimatePanel(cols, "trunk " + angle + (i == 2 ? " (unwrapped)" : ""),
                           angle + " [rad]", "est_" + angle + "_rad", angle + "_rad", i == 2,
                           false, false),
             &figure);
  }
  return figure;
}

// (e) trunk roll and pitch
Figure AttitudeFigure(const ColumnSet& cols) {
  Figure figure{"attitude.png", "trunk attitude", {}};
  Panel roll{"roll", "roll [rad]", {}};
  AddColumnCurve(cols, "roll_rad", "roll", kStyleLeft, &roll);
  AddPanel(std::move(roll), &figure);
  Panel pitch{"pitch", "pitch [rad]", {}};
  AddColumnCurve(cols, "pitch_rad", "pitch", kStyleRight, &pitch);
  AddPanel(std::move(pitch), &figure);
  return figure;
}

void WriteFigure(const Figure& figure, const std::string& title, const PlotOptions& options,
                 std::ostringstream* out) {
  const int n = static_cast<int>(figure.panels.size());
  const int cols = figure.rows > 0 ? (n + figure.rows - 1) / figure.rows : (n <= 3 ? 1 : 2);
  const int rows = figure.rows > 0 ? figure.rows : (n + cols - 1) / cols;
  const int height = rows <= 3 ? options.height_px : options.height_px * rows / 3;
  std::ostringstream& s = *out;
  s << "\n# ---- " << figure.file << ": " << figure.title << "\n";
  s << "eval sprintf(\"set terminal %s size %d,%d\", hector_terminal, " << options.width_px << ", "
    << height << ")\n";
  s << "set output " << Quote(figure.file) << "\n";
  s << "set multiplot layout " << rows << "," << cols << " columnsfirst title "
    << Quote(title + ": " + figure.title) << " font \",14\"\n";
  for (int i = 0; i < n; ++i) {
    const Panel& panel = figure.panels[static_cast<size_t>(i)];
    // time label under the bottom panel of each column only
    const bool bottom = i % rows == rows - 1 || i == n - 1;
    s << (bottom ? "set xlabel \"t [s]\"\n" : "unset xlabel\n");
    s << "set title " << Quote(panel.title) << "\n";
    s << "set ylabel " << Quote(panel.ylabel) << "\n";
    const bool flags = HasFlagCurve(panel);
    if (flags) s << "set y2range [0:1]\nunset y2tics\n";
    s << "plot ";
    bool first = true;
    for (const Curve& curve : panel.curves) {
      if (!first) s << ", \\\n     ";
      first = false;
      if (curve.y.empty()) {
        s << FormatNumber(curve.constant);
      } else {
        s << "\"log.csv\" using \"t_s\":" << curve.y;
      }
      if (curve.on_flags) s << " axes x1y2";
      s << " with " << (curve.with.empty() ? std::string("lines") : curve.with) << " ls "
        << curve.style << " "
        << (curve.title.empty() ? std::string("notitle") : "title " + Quote(curve.title));
    }
    s << "\n";
    if (flags) s << "set autoscale y2\n";
  }
  s << "unset multiplot\nset output\n";
}

}  // namespace

PlotOptions PlotOptionsFor(const model::RobotModel& robot, const std::string& title) {
  PlotOptions options;
  options.title = title;
  for (int j = 0; j < robot.num_joints(); ++j) {
    const model::ChainLink& joint = model::JointOf(robot, j);
    options.torque_limits.push_back({joint.joint_name, joint.limits.tau_max});
  }
  return options;
}

std::string PlotTitle(const PlotOptions& options, const std::string& run_dir) {
  if (!options.title.empty()) return options.title;
  fs::path path = fs::path(run_dir).lexically_normal();
  if (!path.has_filename()) path = path.parent_path();
  const std::string folder = path.filename().string();
  return folder.empty() || folder == "." ? std::string("run") : folder;
}

PlotScript BuildPlotScript(const std::vector<std::string>& columns, const std::string& title,
                           const PlotOptions& options) {
  const ColumnSet cols(columns);
  PlotScript script;
  if (!cols.Has("t_s")) return script;
  std::ostringstream s;
  s << "# HECTOR run figures (src/hector/scenario/plots.cc), drawn from log.csv.\n"
       "# Edit and rerun in this folder: gnuplot plots.gp\n"
       "set encoding utf8\n"
       "set datafile separator comma\n"
       "# pngcairo when available (Debian gnuplot-nox has it), else libgd png\n"
       "hector_terminal = strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0 ? "
       "\"pngcairo noenhanced font 'Sans,10'\" : \"png noenhanced\"\n"
       "# colours: left/x, right/y, z, reference, command, peak, 90 % of peak, measured\n"
       "set style line 1 lc rgb \"#0072bd\" lw 2\n"
       "set style line 2 lc rgb \"#d95319\" lw 2\n"
       "set style line 3 lc rgb \"#77ac30\" lw 2\n"
       "set style line 4 lc rgb \"#000000\" lw 1.5 dt 2\n"
       "set style line 5 lc rgb \"#7e2f8e\" lw 1.5 dt 4\n"
       "set style line 6 lc rgb \"#c00000\" lw 1.5 dt 2\n"
       "set style line 7 lc rgb \"#909090\" lw 1 dt 3\n"
       "set style line 8 lc rgb \"#8fc1e6\" lw 1\n"
       "set style line 9 lc rgb \"#f0b497\" lw 1\n"
       "# VIO dropout shading, left and right slip marks\n"
       "set style line 10 lc rgb \"#e0a0a0\" lw 0\n"
       "set style line 11 lc rgb \"#0072bd\" pt 7 ps 0.4\n"
       "set style line 12 lc rgb \"#d95319\" pt 7 ps 0.4\n"
       "set style fill transparent solid 0.35 noborder\n"
       "set grid xtics ytics lt 1 lc rgb \"#dddddd\" lw 1\n"
       "# legends in one row at the top of each panel, above the curves (headroom of the\n"
       "# autoscaled y range)\n"
       "set key inside top right horizontal maxcols 8 opaque samplen 3 width 1 font \",9\"\n"
       "set offsets 0, 0, graph 0.2, graph 0.03\n"
       "set autoscale xfix\n"
       "set lmargin 10\n"
       "set samples 200\n"
       "# unwraps an angle column along a curve (the log keeps yaw in (-pi, pi])\n"
       "uw_offset = 0; uw_prev = 0; uw_step = 0\n"
       "unwrap(a) = (column(0) == 0 ? (uw_offset = 0, uw_prev = a) : 0, uw_step = a - uw_prev, "
       "uw_offset = uw_offset + (uw_step > pi ? -2*pi : (uw_step < -pi ? 2*pi : 0)), "
       "uw_prev = a, a + uw_offset)\n";
  const Figure figures[] = {ComFigure(cols), ForcesFigure(cols), TorquesFigure(cols, options),
                            YawFigure(cols), AttitudeFigure(cols), ExternalForceFigure(cols),
                            EstimatorFigure(cols)};
  for (const Figure& figure : figures) {
    if (figure.panels.empty()) continue;
    WriteFigure(figure, title, options, &s);
    script.figures.push_back(figure.file);
  }
  script.text = s.str();
  return script;
}

std::vector<std::string> WritePlots(const std::string& run_dir, const PlotOptions& options,
                                    std::string* error) {
  const fs::path dir(run_dir);
  const std::string log_path = (dir / "log.csv").string();
  std::string read_error;
  const std::vector<std::string> columns = ReadCsvColumnsWithData(log_path, &read_error);
  if (columns.empty()) {
    SetError(error, read_error.empty() ? log_path + ": no column with data" : read_error);
    return {};
  }
  const PlotScript script = BuildPlotScript(columns, PlotTitle(options, run_dir), options);
  if (script.figures.empty()) {
    SetError(error, log_path + ": nothing to plot (needs t_s and at least one plotted column)");
    return {};
  }
  const fs::path script_path = dir / "plots.gp";
  {
    std::ofstream out(script_path);
    out << script.text;
    if (!out) {
      SetError(error, script_path.string() + ": cannot write");
      return {};
    }
  }
  // stale figures of an earlier run must not count as written
  for (const std::string& file : script.figures) {
    std::error_code ignored;
    fs::remove(dir / file, ignored);
  }
  const io::ProcessResult gnuplot = io::RunProcess({options.gnuplot, "plots.gp"}, dir.string());
  std::vector<std::string> written;
  for (const std::string& file : script.figures) {
    std::error_code ec;
    const fs::path png = dir / file;
    if (fs::exists(png, ec) && fs::file_size(png, ec) > 0) written.push_back(png.string());
  }
  if (!gnuplot.started()) {
    SetError(error, "cannot run '" + options.gnuplot + "' (" + gnuplot.output +
                        "); install gnuplot (Debian: apt-get install gnuplot-nox), then run "
                        "`gnuplot plots.gp` in " + dir.string());
  } else if (gnuplot.exit_status != 0 || written.size() != script.figures.size()) {
    std::string output = gnuplot.output;
    while (!output.empty() && (output.back() == '\n' || output.back() == ' ')) output.pop_back();
    SetError(error, "gnuplot " + script_path.string() + " exited with status " +
                        std::to_string(gnuplot.exit_status) + ", wrote " +
                        std::to_string(written.size()) + " of " +
                        std::to_string(script.figures.size()) + " figures: " + output);
  }
  return written;
}

std::vector<std::string> WritePlots(const std::string& run_dir, std::string* error) {
  return WritePlots(run_dir, PlotOptions{}, error);
}

}  // namespace hector::scenario
