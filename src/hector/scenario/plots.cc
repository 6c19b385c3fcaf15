#include "hector/scenario/plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <fstream>
#include <set>
#include <sstream>

#include "hector/io/subprocess.h"
#include "hector/scenario/log_reader.h"

namespace hector::scenario {
namespace {

namespace fs = std::filesystem;

using model::kSideNames;

constexpr double kPi = 3.14159265358979323846;

// line styles defined in the script preamble
constexpr int kStyleLeft = 1;       // left foot / x component / first joint / MPC
constexpr int kStyleRight = 2;      // right foot / y component / second joint
constexpr int kStyleThird = 3;      // z component / third joint
constexpr int kStyleReference = 4;  // MPC reference
constexpr int kStyleCommand = 5;    // operator command
constexpr int kStylePeak = 6;       // +-peak torque
constexpr int kStyleLimit = 7;      // +-90 % of peak
constexpr int kStyleDropout = 10;   // shaded VIO dropout interval
constexpr int kStyleSlipLeft = 11;  // left foot slip marks
constexpr int kStyleSlipRight = 12; // right foot slip marks
constexpr int kStyleMeasured = 13;  // measured ground force or moment (beside the MPC's)
constexpr int kStylePush = 14;      // shaded push window (legend entry)
constexpr int kStylePayload = 15;   // payload pick / drop line

// VIO sample age above which the estimator is shown as running without VIO [s]; the VIO
// rate is 20-30 Hz, so a fused sample is at most ~0.05 s old while VIO works
constexpr double kVioDropoutAge = 0.05;

// y range margins as fractions of the robust data range: below, and above (room for the
// legend row at the top of each panel)
constexpr double kMarginBelow = 0.06;
constexpr double kMarginAbove = 0.3;

// the detail window starts this long before the first push or payload event [s]
constexpr double kDetailLead = 0.5;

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
  // the curve's values per log row, as gnuplot computes them from y (for the y range);
  // empty when the log's values are not known
  std::vector<double> samples = {};
  // a measured contact quantity: its touchdown spikes are left out of the y range
  bool touchdown_spikes = false;
  // a constant that sets the y range (false: drawn only when the data reach it)
  bool sets_range = true;
};

struct Panel {
  std::string title;
  std::string ylabel;
  std::vector<Curve> curves;
  // room above the data for the legend, a fraction of the data range
  double margin_above = kMarginAbove;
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
  std::optional<TimeWindow> window = {};  // x range; none: the whole log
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

// the log a script is drawn from: the columns with data and, when known, their values
class LogData {
 public:
  LogData(const std::vector<std::string>& columns, const CsvTable* table)
      : names_(columns.begin(), columns.end()), table_(table) {}
  bool Has(const std::string& name) const { return names_.count(name) > 0; }
  bool HasAll(std::initializer_list<std::string> names) const {
    return std::all_of(names.begin(), names.end(), [&](const std::string& n) { return Has(n); });
  }
  bool HasPrefix(const std::string& prefix) const {
    auto it = names_.lower_bound(prefix);
    return it != names_.end() && it->compare(0, prefix.size(), prefix) == 0;
  }
  // the values of a column with data, one per row; nullptr when not known
  const std::vector<double>* Values(const std::string& name) const {
    if (table_ == nullptr || !Has(name)) return nullptr;
    return table_->Column(name);
  }
  // a copy of Values(name), empty when not known
  std::vector<double> Samples(const std::string& name) const {
    const std::vector<double>* v = Values(name);
    return v == nullptr ? std::vector<double>{} : *v;
  }
  // f of the named columns' values, row by row; empty when any is not known
  template <typename F>
  std::vector<double> Derived(std::initializer_list<std::string> names, F f) const {
    std::vector<const std::vector<double>*> columns;
    for (const std::string& n : names) {
      columns.push_back(Values(n));
      if (columns.back() == nullptr) return {};
    }
    const size_t rows = columns.front()->size();
    std::vector<double> out(rows);
    std::vector<double> row(columns.size());
    for (size_t r = 0; r < rows; ++r) {
      for (size_t c = 0; c < columns.size(); ++c) row[c] = (*columns[c])[r];
      out[r] = f(row);
    }
    return out;
  }

 private:
  std::set<std::string> names_;
  const CsvTable* table_;
};

// an angle unwrapped along the rows, as the script's unwrap() draws it
std::vector<double> Unwrapped(std::vector<double> angle) {
  double offset = 0.0;
  double previous = angle.empty() ? 0.0 : angle.front();
  for (double& a : angle) {
    const double step = a - previous;
    offset += step > kPi ? -2.0 * kPi : (step < -kPi ? 2.0 * kPi : 0.0);
    previous = a;
    a += offset;
  }
  return angle;
}

// adds the curve if its column exists
void AddColumnCurve(const LogData& log, const std::string& name, const std::string& title,
                    int style, Panel* panel) {
  if (log.Has(name)) {
    panel->curves.push_back({Col(name), 0.0, title, style, {}, false, log.Samples(name)});
  }
}

bool HasData(const Panel& panel) {
  return std::any_of(panel.curves.begin(), panel.curves.end(),
                     [](const Curve& c) { return !c.y.empty(); });
}

void AddPanel(Panel panel, Figure* figure) {
  if (HasData(panel)) figure->panels.push_back(std::move(panel));
}

// gnuplot expression and values of the horizontal velocity (vx_W, vy_W) rotated into the
// trunk's yaw frame Y by the log's yaw: v_Y = R_z(yaw)^T v_W; axis 0: x, 1: y
Curve YawFrameVelocity(const LogData& log, const std::string& vx_W, const std::string& vy_W,
                       int axis, const std::string& title, int style) {
  const std::string c = "cos(column(\"yaw_rad\"))";
  const std::string s = "sin(column(\"yaw_rad\"))";
  const std::string x = "column(" + Col(vx_W) + ")";
  const std::string y = "column(" + Col(vy_W) + ")";
  Curve curve;
  curve.y = axis == 0 ? "(" + c + "*" + x + " + " + s + "*" + y + ")"
                      : "(-" + s + "*" + x + " + " + c + "*" + y + ")";
  curve.title = title;
  curve.style = style;
  curve.samples = log.Derived({"yaw_rad", vx_W, vy_W}, [axis](const std::vector<double>& v) {
    return axis == 0 ? std::cos(v[0]) * v[1] + std::sin(v[0]) * v[2]
                     : -std::sin(v[0]) * v[1] + std::cos(v[0]) * v[2];
  });
  return curve;
}

// (a) CoM position (W) and velocity against the MPC reference and the command; the
// horizontal velocity in the yaw frame Y, where the command is given (scenario_config.h)
Figure ComFigure(const LogData& log) {
  Figure figure{"com.png", "CoM position (W) and velocity", {}};
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const std::string a = axes[i];
    Panel position{"CoM " + a + " (W)", a + "_W [m]", {}};
    AddColumnCurve(log, "com_" + a + "_m", "CoM " + a, kStyleLeft, &position);
    if (HasData(position)) {
      AddColumnCurve(log, "com_ref_" + a + "_m", "reference", kStyleReference, &position);
    }
    AddPanel(std::move(position), &figure);
  }
  const bool yaw_frame = log.HasAll({"yaw_rad", "com_vx_mps", "com_vy_mps"});
  for (int i = 0; i < 3; ++i) {
    const std::string a = axes[i];
    if (i < 2 && yaw_frame) {
      Panel velocity{"CoM velocity v" + a + " in the yaw frame Y (the command's frame)",
                     "v" + a + "_Y [m/s]", {}};
      velocity.curves.push_back(
          YawFrameVelocity(log, "com_vx_mps", "com_vy_mps", i, "CoM v" + a, kStyleLeft));
      if (log.HasAll({"com_ref_vx_mps", "com_ref_vy_mps"})) {
        velocity.curves.push_back(YawFrameVelocity(log, "com_ref_vx_mps", "com_ref_vy_mps", i,
                                                   "reference", kStyleReference));
      }
      AddColumnCurve(log, "cmd_v" + a + "_mps", "command", kStyleCommand, &velocity);
      AddPanel(std::move(velocity), &figure);
      continue;
    }
    // vz is the same in W and Y; without the yaw the command (in Y) is left out
    Panel velocity{"CoM velocity v" + a + " (W)", "v" + a + "_W [m/s]", {}};
    AddColumnCurve(log, "com_v" + a + "_mps", "CoM v" + a, kStyleLeft, &velocity);
    AddColumnCurve(log, "com_ref_v" + a + "_mps", "reference", kStyleReference, &velocity);
    AddPanel(std::move(velocity), &figure);
  }
  return figure;
}

// (b) the detail figure: per foot (a column each), the MPC's forces and moments beside the
// measured ones (W; moments about the foot point), over the detail window
Figure ForcesFigure(const LogData& log, const std::optional<TimeWindow>& window) {
  const bool mpc = log.HasPrefix("mpc_left_") || log.HasPrefix("mpc_right_");
  std::string title = mpc ? "ground forces and moments per foot, MPC and measured (W, moments "
                            "about the foot point)"
                          : "measured ground reaction forces and moments per foot (W, moments "
                            "about the foot point)";
  if (window) {
    title += ", t in [" + FormatNumber(window->t0) + ", " + FormatNumber(window->t1) + "] s";
  }
  Figure figure{"forces.png", title, {}, 0, window};
  struct Component {
    std::string mpc;       // MPC column suffix
    std::string measured;  // measured column suffix
    std::string name;
    std::string unit;
  };
  const Component components[] = {
      {"Fx_N", "grf_x_N", "Fx", "N"},    {"Fy_N", "grf_y_N", "Fy", "N"},
      {"Fz_N", "grf_z_N", "Fz", "N"},    {"Mx_Nm", "grm_x_Nm", "Mx", "N m"},
      {"My_Nm", "grm_y_Nm", "My", "N m"}, {"Mz_Nm", "grm_z_Nm", "Mz", "N m"}};
  for (int side = 0; side < kNumLegs; ++side) {
    const std::string s = kSideNames[side];
    for (const Component& c : components) {
      Panel panel{s + " foot " + c.name, c.name + " [" + c.unit + "]", {}};
      if (mpc) AddColumnCurve(log, "mpc_" + s + "_" + c.mpc, "MPC", kStyleLeft, &panel);
      AddColumnCurve(log, s + "_" + c.measured, "measured", mpc ? kStyleMeasured : kStyleLeft,
                     &panel);
      if (log.Has(s + "_" + c.measured)) panel.curves.back().touchdown_spikes = true;
      AddPanel(std::move(panel), &figure);
    }
  }
  // one column per foot when both have the same panels
  const int n = static_cast<int>(figure.panels.size());
  if (n % 2 == 0 && n > 0) figure.rows = n / 2;
  return figure;
}

// whether the run has payloads: the scenario's entries, or a held mass in the log
bool HasPayloads(const LogData& log, const PlotOptions& options) {
  if (!options.payloads.empty()) return true;
  const std::vector<double>* held = log.Values("payload_true_kg");
  return held != nullptr &&
         std::any_of(held->begin(), held->end(), [](double m) { return m > 0.0; });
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

// one panel per joint suffix with both sides' torques; false when no column has data. A
// loaded joint (an arm joint holding a payload) is titled so, and its y range is its torques
// and 0 (the limit lines only when the torques reach them), so the load is readable
bool AddJointPanel(const LogData& log, const std::string& prefix, const char* suffix,
                   const PlotOptions& options, bool loaded, Figure* figure) {
  Panel panel{loaded ? std::string(suffix) + ", holds the payload" : std::string(suffix),
              "torque [N m]", {}};
  for (int side = 0; side < kNumLegs; ++side) {
    AddColumnCurve(log, prefix + model::SidedName(side, suffix) + "_Nm", kSideNames[side],
                   side == 0 ? kStyleLeft : kStyleRight, &panel);
  }
  if (!HasData(panel)) return false;
  const double peak = PeakTorque(options, suffix);
  if (peak > 0.0) AddTorqueLimits(peak, options, &panel);
  if (loaded) {
    // the limit lines off the scale: no legend entries (the title gives the peak)
    for (Curve& curve : panel.curves) {
      if (!curve.y.empty()) continue;
      curve.sets_range = false;
      curve.title.clear();
    }
    Curve zero{"", 0.0, "", kStyleLimit};
    panel.curves.push_back(zero);
  }
  figure->panels.push_back(std::move(panel));
  return true;
}

// (c) commanded (before saturation) joint torques with the peak limits
Figure TorquesFigure(const LogData& log, const PlotOptions& options) {
  const bool commanded = log.HasPrefix("tau_cmd_");
  const std::string prefix = commanded ? "tau_cmd_" : "tau_";
  Figure figure{"torques.png",
                commanded ? "commanded joint torques (before saturation)" : "applied joint torques",
                {}};
  for (const char* joint : model::kLegJointSuffixes) {
    AddJointPanel(log, prefix, joint, options, false, &figure);
  }
  const int num_leg_panels = static_cast<int>(figure.panels.size());
  // the arms hold the payloads: with payloads, their panels are scaled to their torques
  const bool loaded = HasPayloads(log, options);
  for (const char* joint : model::kArmJointSuffixes) {
    AddJointPanel(log, prefix, joint, options, loaded, &figure);
  }
  // legs in the left column, arms (humanoid) in the right one
  if (static_cast<int>(figure.panels.size()) > num_leg_panels && num_leg_panels > 0) {
    figure.rows = std::max(num_leg_panels, static_cast<int>(figure.panels.size()) - num_leg_panels);
  }
  return figure;
}

// an angle column drawn unwrapped (the log keeps angles in (-pi, pi])
Curve UnwrappedCurve(const LogData& log, const std::string& name, const std::string& title,
                     int style) {
  Curve curve{"(unwrap(column(" + Col(name) + ")))", 0.0, title, style};
  curve.samples = Unwrapped(log.Samples(name));
  return curve;
}

// (d) yaw rate against the command, yaw against the reference
Figure YawFigure(const LogData& log) {
  Figure figure{"yaw.png", "yaw rate and heading", {}};
  Panel rate{"yaw rate", "yaw rate [rad/s]", {}};
  if (log.Has("yaw_rate_W_radps")) {
    AddColumnCurve(log, "yaw_rate_W_radps", "yaw rate (W z)", kStyleLeft, &rate);
  } else if (log.HasAll({"roll_rad", "pitch_rad", "wx_B_radps", "wy_B_radps", "wz_B_radps"})) {
    // z row of R_WB (Z-Y-X Euler) times w_B: (R_WB w_B).z
    Curve curve{"(-sin(column(\"pitch_rad\"))*column(\"wx_B_radps\")"
                " + sin(column(\"roll_rad\"))*cos(column(\"pitch_rad\"))*column(\"wy_B_radps\")"
                " + cos(column(\"roll_rad\"))*cos(column(\"pitch_rad\"))*column(\"wz_B_radps\"))",
                0.0, "yaw rate (W z, from w_B)", kStyleLeft};
    curve.samples = log.Derived(
        {"roll_rad", "pitch_rad", "wx_B_radps", "wy_B_radps", "wz_B_radps"},
        [](const std::vector<double>& v) {
          return -std::sin(v[1]) * v[2] + std::sin(v[0]) * std::cos(v[1]) * v[3] +
                 std::cos(v[0]) * std::cos(v[1]) * v[4];
        });
    rate.curves.push_back(std::move(curve));
  } else {
    AddColumnCurve(log, "wz_B_radps", "wz_B (approx. yaw rate)", kStyleLeft, &rate);
  }
  if (HasData(rate)) {
    AddColumnCurve(log, "cmd_yaw_rate_radps", "command", kStyleCommand, &rate);
  }
  AddPanel(std::move(rate), &figure);
  Panel heading{"yaw (unwrapped)", "yaw [rad]", {}};
  if (log.Has("yaw_rad")) heading.curves.push_back(UnwrappedCurve(log, "yaw_rad", "yaw", kStyleLeft));
  if (log.Has("yaw_ref_rad") && HasData(heading)) {
    heading.curves.push_back(UnwrappedCurve(log, "yaw_ref_rad", "reference", kStyleReference));
  }
  AddPanel(std::move(heading), &figure);
  return figure;
}

// (f) external force: the applied push (ground truth) and the controller's observer estimate
Figure ExternalForceFigure(const LogData& log) {
  Figure figure{"external.png", "external force on the robot: applied push and estimate (W)", {}};
  for (const std::string a : {"x", "y", "z"}) {
    Panel panel{"F" + a, "F" + a + " [N]", {}};
    AddColumnCurve(log, "push_f" + a + "_W_N", "applied push", kStyleReference, &panel);
    AddColumnCurve(log, "ext_f" + a + "_W_N", "observer estimate", kStyleLeft, &panel);
    AddPanel(std::move(panel), &figure);
  }
  return figure;
}

// shades the intervals where the estimator has gone without a VIO sample for longer than
// kVioDropoutAge (behind the curves: call before adding them)
void AddVioDropouts(const LogData& log, bool with_title, Panel* panel) {
  if (!log.Has("est_vio_age_s")) return;
  panel->curves.push_back({"(column(\"est_vio_age_s\") > " + FormatNumber(kVioDropoutAge) +
                               " ? 1 : 0)",
                           0.0,
                           with_title ? "no VIO (age > " + FormatNumber(kVioDropoutAge) + " s)" : "",
                           kStyleDropout, "filledcurves y=0", true});
}

// marks the ticks where the estimator flags a foot as slipping (bottom of the panel: the
// legend covers the top)
void AddSlipMarks(const LogData& log, bool with_title, Panel* panel) {
  for (int side = 0; side < kNumLegs; ++side) {
    const std::string s = kSideNames[side];
    const std::string name = "est_" + s + "_slip";
    if (!log.Has(name)) continue;
    panel->curves.push_back({"(column(" + Col(name) + ") > 0.5 ? " + (side == 0 ? "0.06" : "0.02") +
                                 " : NaN)",
                             0.0, with_title ? s + " slip" : "",
                             side == 0 ? kStyleSlipLeft : kStyleSlipRight, "points", true});
  }
}

// a panel of one quantity's estimate against its truth (dashed, over the estimate) on the
// shaded VIO dropouts; no curves when either column is missing. unwrap: angles in (-pi, pi]
// drawn unwrapped. legend: name the dropouts (the slips instead on a panel with slip marks)
Panel EstimatePanel(const LogData& log, const std::string& title, const std::string& ylabel,
                    const std::string& estimate, const std::string& truth, bool unwrap,
                    bool slips, bool legend) {
  Panel panel{title, ylabel, {}};
  if (!log.Has(estimate) || !log.Has(truth)) return panel;
  AddVioDropouts(log, legend && !slips, &panel);
  if (slips) AddSlipMarks(log, legend, &panel);
  if (unwrap) {
    panel.curves.push_back(UnwrappedCurve(log, estimate, "estimate", kStyleLeft));
    panel.curves.push_back(UnwrappedCurve(log, truth, "truth", kStyleReference));
  } else {
    AddColumnCurve(log, estimate, "estimate", kStyleLeft, &panel);
    AddColumnCurve(log, truth, "truth", kStyleReference, &panel);
  }
  return panel;
}

// (g) the controller's state estimate against the ground truth, with the VIO dropouts and
// the slip flags; only for runs on the estimator (est_vio_age_s has data; it is NaN when the
// controller reads ground truth)
Figure EstimatorFigure(const LogData& log) {
  Figure figure{"estimator.png", "state estimate against ground truth (W)", {}, 3};
  if (!log.Has("est_vio_age_s")) return figure;
  // filled column by column: one column per axis, position / velocity / attitude as rows
  const char* axes[] = {"x", "y", "z"};
  const char* angles[] = {"roll", "pitch", "yaw"};
  for (int i = 0; i < 3; ++i) {
    const std::string a = axes[i];
    const std::string angle = angles[i];
    AddPanel(EstimatePanel(log, "trunk " + a, a + " [m]", "est_trunk_" + a + "_m",
                           "trunk_" + a + "_m", false, false, i == 0),
             &figure);
    AddPanel(EstimatePanel(log, "trunk velocity v" + a + " (W)", "v" + a + " [m/s]",
                           "est_trunk_v" + a + "_W_mps", "trunk_v" + a + "_W_mps", false, true,
                           i == 0),
             &figure);
    AddPanel(EstimatePanel(log, "trunk " + angle + (i == 2 ? " (unwrapped)" : ""),
                           angle + " [rad]", "est_" + angle + "_rad", angle + "_rad", i == 2,
                           false, false),
             &figure);
  }
  return figure;
}

// (e) trunk roll and pitch
Figure AttitudeFigure(const LogData& log) {
  Figure figure{"attitude.png", "trunk attitude", {}};
  Panel roll{"roll", "roll [rad]", {}};
  AddColumnCurve(log, "roll_rad", "roll", kStyleLeft, &roll);
  AddPanel(std::move(roll), &figure);
  Panel pitch{"pitch", "pitch [rad]", {}};
  AddColumnCurve(log, "pitch_rad", "pitch", kStyleRight, &pitch);
  AddPanel(std::move(pitch), &figure);
  return figure;
}

// (h) the payload (issue #15 item 6), for runs with payloads: its mass as the plant holds
// it, as the scenario's load schedule gives it and as the controller estimates it, the hands'
// tracking errors, and each hand (B, from the trunk origin) against its target, one panel per
// axis: left hand in the first column under the mass, right hand in the second
Figure PayloadFigure(const LogData& log, const PlotOptions& options) {
  Figure figure{"payload.png", "payload mass and hands (B frame) against their targets", {}, 4};
  if (!HasPayloads(log, options)) return figure;
  // its legend (four entries in a half-width panel) takes two rows: more room above
  Panel mass{"payload mass", "m_o [kg]", {}, 0.6};
  AddColumnCurve(log, "payload_true_kg", "true (plant)", kStyleLeft, &mass);
  AddColumnCurve(log, "payload_scheduled_kg", "scheduled", kStyleReference, &mass);
  AddColumnCurve(log, "payload_mass_est_kg", "estimated", kStyleRight, &mass);
  AddPanel(std::move(mass), &figure);
  const char* axes[] = {"x", "y", "z"};
  std::vector<Panel> sides[kNumLegs];
  for (int side = 0; side < kNumLegs; ++side) {
    const std::string s = kSideNames[side];
    for (const char* a : axes) {
      Panel hand{s + " hand " + a + " (B, from the trunk origin)", std::string(a) + "_B [m]", {}};
      AddColumnCurve(log, "hand_" + s + "_" + a + "_B_m", s + " hand " + a,
                     side == 0 ? kStyleLeft : kStyleRight, &hand);
      if (HasData(hand)) {
        AddColumnCurve(log, "hand_" + s + "_target_" + a + "_B_m", "target", kStyleReference,
                       &hand);
      }
      if (HasData(hand)) sides[side].push_back(std::move(hand));
    }
  }
  // |hand - target| per hand [mm]
  Panel error{"hand tracking error |p_BE - p_BE,target|", "error [mm]", {}};
  for (int side = 0; side < kNumLegs; ++side) {
    const std::string s = kSideNames[side];
    std::vector<std::string> names;
    std::string sum;
    for (const char* a : axes) {
      const std::string hand = "hand_" + s + "_" + std::string(a) + "_B_m";
      const std::string target = "hand_" + s + "_target_" + std::string(a) + "_B_m";
      if (!log.HasAll({hand, target})) break;
      names.push_back(hand);
      names.push_back(target);
      sum += std::string(sum.empty() ? "" : " + ") + "(column(" + Col(hand) + ") - column(" +
             Col(target) + "))**2";
    }
    if (names.size() != 6) continue;
    Curve curve{"(1000*sqrt(" + sum + "))", 0.0, s + " hand", side == 0 ? kStyleLeft : kStyleRight};
    curve.samples = log.Derived({names[0], names[1], names[2], names[3], names[4], names[5]},
                                [](const std::vector<double>& v) {
                                  return 1000.0 * std::sqrt(std::pow(v[0] - v[1], 2) +
                                                            std::pow(v[2] - v[3], 2) +
                                                            std::pow(v[4] - v[5], 2));
                                });
    error.curves.push_back(std::move(curve));
  }
  // filled column by column: mass and the left hand, then the errors and the right hand
  for (Panel& panel : sides[kLeft]) figure.panels.push_back(std::move(panel));
  AddPanel(std::move(error), &figure);
  for (Panel& panel : sides[kRight]) figure.panels.push_back(std::move(panel));
  if (figure.panels.size() == 1) figure.rows = 1;  // no hands (the biped): the mass alone
  return figure;
}

// what every panel of a figure marks: the log's pushes and the scenario's payload events
struct Marks {
  std::vector<PushWindow> pushes;
  std::vector<PayloadMark> payloads;
};

// the log's time span; none without time values
std::optional<TimeWindow> LogSpan(const CsvTable& log) {
  const std::vector<double>* t = log.Column("t_s");
  if (t == nullptr) return std::nullopt;
  double t0 = std::numeric_limits<double>::infinity();
  double t1 = -t0;
  for (double v : *t) {
    if (!std::isfinite(v)) continue;
    t0 = std::min(t0, v);
    t1 = std::max(t1, v);
  }
  if (!(t0 <= t1)) return std::nullopt;
  return TimeWindow{t0, t1};
}

// the y range of a panel over the rows with t in [x0, x1]: the union of its data curves'
// robust ranges and its constants, with margins; none when no curve has known samples
std::optional<std::array<double, 2>> PanelRange(const Panel& panel,
                                                const std::vector<double>* time, double x0,
                                                double x1) {
  if (time == nullptr) return std::nullopt;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  bool any = false;
  std::vector<double> window;
  for (const Curve& curve : panel.curves) {
    if (curve.on_flags || curve.y.empty() || curve.samples.size() != time->size()) continue;
    window.clear();
    for (size_t r = 0; r < time->size(); ++r) {
      if ((*time)[r] >= x0 && (*time)[r] <= x1) window.push_back(curve.samples[r]);
    }
    // measured contact curves without their touchdown spikes; the others whole
    const std::optional<std::array<double, 2>> range =
        curve.touchdown_spikes ? RobustRange(window) : RobustRange(window, 1, 0.0, 100.0);
    if (!range) continue;
    lo = std::min(lo, (*range)[0]);
    hi = std::max(hi, (*range)[1]);
    any = true;
  }
  if (!any) return std::nullopt;
  for (const Curve& curve : panel.curves) {
    if (!curve.y.empty() || !curve.sets_range) continue;
    lo = std::min(lo, curve.constant);
    hi = std::max(hi, curve.constant);
  }
  // a flat curve (flat within the script's 6 significant digits, FormatNumber) still gets
  // a visible span around its value
  double span = hi - lo;
  if (span < std::max(1e-9, 1e-5 * std::max(std::abs(lo), std::abs(hi)))) {
    span = std::max(1e-3, 0.2 * std::abs(hi));
  }
  return std::array<double, 2>{lo - kMarginBelow * span, hi + panel.margin_above * span};
}

void WriteFigure(const Figure& figure, const std::string& title, const PlotOptions& options,
                 const CsvTable* table, const Marks& marks, std::ostringstream* out) {
  const int n = static_cast<int>(figure.panels.size());
  const int cols = figure.rows > 0 ? (n + figure.rows - 1) / figure.rows : (n <= 3 ? 1 : 2);
  const int rows = figure.rows > 0 ? figure.rows : (n + cols - 1) / cols;
  const int height = rows <= 3 ? options.height_px : options.height_px * rows / 3;
  std::ostringstream& s = *out;
  s << "\n# ---- " << figure.file << ": " << figure.title << "\n";
  s << "eval sprintf(\"set terminal %s size %d,%d\", hector_terminal, " << options.width_px << ", "
    << height << ")\n";
  s << "set output " << Quote(figure.file) << "\n";
  // x range: the figure's window, else the whole log
  const std::optional<TimeWindow> span =
      figure.window ? figure.window
                    : (table != nullptr ? LogSpan(*table) : std::optional<TimeWindow>{});
  const double x0 = span ? span->t0 : -std::numeric_limits<double>::infinity();
  const double x1 = span ? span->t1 : std::numeric_limits<double>::infinity();
  if (figure.window) {
    s << "set xrange [" << FormatNumber(x0) << ":" << FormatNumber(x1) << "]\n";
  }
  // the marks inside the x range, on every panel: pushes shaded, payload events as lines
  std::vector<const PushWindow*> pushes;
  for (const PushWindow& p : marks.pushes) {
    if (p.t1 < x0 || p.t0 > x1) continue;
    pushes.push_back(&p);
    s << "set object " << pushes.size() << " rect from " << FormatNumber(std::max(p.t0, x0))
      << ", graph 0 to " << FormatNumber(std::min(p.t1, x1))
      << ", graph 1 behind fc rgb \"#f2b84b\" fs transparent solid 0.35 noborder\n";
  }
  struct Event {
    double t;
    std::string label;
  };
  std::vector<Event> events;
  for (const PayloadMark& p : marks.payloads) {
    const std::string mass = FormatNumber(p.mass) + " kg";
    if (p.t_pick >= x0 && p.t_pick <= x1) events.push_back({p.t_pick, "pick " + mass});
    if (p.t_drop >= x0 && p.t_drop <= x1) events.push_back({p.t_drop, "drop " + mass});
  }
  for (size_t i = 0; i < events.size(); ++i) {
    s << "set arrow " << i + 1 << " from first " << FormatNumber(events[i].t)
      << ", graph 0 to first " << FormatNumber(events[i].t) << ", graph 1 nohead back ls "
      << kStylePayload << "\n";
  }
  s << "set multiplot layout " << rows << "," << cols << " columnsfirst title "
    << Quote(title + ": " + figure.title) << " font \",14\"\n";
  const std::vector<double>* time = table != nullptr ? table->Column("t_s") : nullptr;
  for (int i = 0; i < n; ++i) {
    const Panel& panel = figure.panels[static_cast<size_t>(i)];
    // the marks' labels and legend entries on the first panel only
    const bool first_panel = i == 0;
    if (first_panel) {
      int label = 0;
      for (const PushWindow* p : pushes) {
        s << "set label " << ++label << " " << Quote(PushLabel(*p)) << " at first "
          << FormatNumber(std::max(p->t0, x0))
          << ", graph 0.05 left offset 0.3,0 font \",8\" tc rgb \"#9a5b00\" front\n";
      }
      for (const Event& e : events) {
        s << "set label " << ++label << " " << Quote(e.label) << " at first "
          << FormatNumber(e.t)
          << ", graph 0.12 left offset 0.3,0 font \",8\" tc rgb \"#2a7f2a\" front\n";
      }
    }
    // time label under the bottom panel of each column only
    const bool bottom = i % rows == rows - 1 || i == n - 1;
    s << (bottom ? "set xlabel \"t [s]\"\n" : "unset xlabel\n");
    s << "set title " << Quote(panel.title) << "\n";
    s << "set ylabel " << Quote(panel.ylabel) << "\n";
    // y range from the data in the x range, robust to touchdown spikes
    const std::optional<std::array<double, 2>> range = PanelRange(panel, time, x0, x1);
    if (range) {
      s << "set yrange [" << FormatNumber((*range)[0]) << ":" << FormatNumber((*range)[1])
        << "]\n";
    }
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
    if (first_panel && !pushes.empty()) {
      s << ", \\\n     keyentry with boxes ls " << kStylePush << " title \"push\"";
    }
    if (first_panel && !events.empty()) {
      s << ", \\\n     keyentry with lines ls " << kStylePayload << " title \"payload\"";
    }
    s << "\n";
    if (first_panel && (!pushes.empty() || !events.empty())) s << "unset label\n";
    if (range) s << "set autoscale y\n";
    if (flags) s << "set autoscale y2\n";
  }
  s << "unset multiplot\n";
  if (!pushes.empty()) s << "unset object\n";
  if (!events.empty()) s << "unset arrow\n";
  // back to the whole log for the next figure (xfix alone keeps a set range)
  if (figure.window) s << "set autoscale x\nset autoscale xfix\n";
  s << "set output\n";
}

// the script for the log's columns with data, with the values when table is not null
PlotScript BuildScript(const std::vector<std::string>& columns, const CsvTable* table,
                       const std::string& title, const PlotOptions& options) {
  const LogData log(columns, table);
  PlotScript script;
  if (!log.Has("t_s")) return script;
  std::ostringstream s;
  s << "# HECTOR run figures (src/hector/scenario/plots.cc), drawn from log.csv.\n"
       "# Edit and rerun in this folder: gnuplot plots.gp\n"
       "set encoding utf8\n"
       "set datafile separator comma\n"
       "# pngcairo when available (Debian gnuplot-nox has it), else libgd png\n"
       "hector_terminal = strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0 ? "
       "\"pngcairo noenhanced font 'Sans,10'\" : \"png noenhanced\"\n"
       "# colours: left/x/MPC, right/y, z, reference, command, peak, 90 % of peak\n"
       "set style line 1 lc rgb \"#0072bd\" lw 2\n"
       "set style line 2 lc rgb \"#d95319\" lw 2\n"
       "set style line 3 lc rgb \"#77ac30\" lw 2\n"
       "set style line 4 lc rgb \"#000000\" lw 1.5 dt 2\n"
       "set style line 5 lc rgb \"#7e2f8e\" lw 1.5 dt 4\n"
       "set style line 6 lc rgb \"#c00000\" lw 1.5 dt 2\n"
       "set style line 7 lc rgb \"#909090\" lw 1 dt 3\n"
       "# VIO dropout shading, left and right slip marks\n"
       "set style line 10 lc rgb \"#e0a0a0\" lw 0\n"
       "set style line 11 lc rgb \"#0072bd\" pt 7 ps 0.4\n"
       "set style line 12 lc rgb \"#d95319\" pt 7 ps 0.4\n"
       "# measured ground force or moment (beside the MPC's), push window, payload event\n"
       "set style line 13 lc rgb \"#d95319\" lw 1.2\n"
       "set style line 14 lc rgb \"#f2b84b\"\n"
       "set style line 15 lc rgb \"#2a7f2a\" lw 1.5 dt 2\n"
       "set style fill transparent solid 0.35 noborder\n"
       "set grid xtics ytics lt 1 lc rgb \"#dddddd\" lw 1\n"
       "# legends in one row at the top of each panel, above the curves (headroom of the\n"
       "# y range)\n"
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
  Marks marks;
  std::optional<TimeWindow> detail = options.detail_window;
  if (table != nullptr) {
    marks.pushes = PushWindows(*table);
    detail = DetailWindow(*table, options);
  }
  marks.payloads = options.payloads;
  const Figure figures[] = {ComFigure(log),      ForcesFigure(log, detail),
                            TorquesFigure(log, options), YawFigure(log),
                            AttitudeFigure(log), ExternalForceFigure(log),
                            EstimatorFigure(log),  PayloadFigure(log, options)};
  for (const Figure& figure : figures) {
    if (figure.panels.empty()) continue;
    WriteFigure(figure, title, options, table, marks, &s);
    script.figures.push_back(figure.file);
  }
  script.text = s.str();
  return script;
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

PlotOptions PlotOptionsFor(const model::RobotModel& robot, const ScenarioConfig& scenario) {
  PlotOptions options = PlotOptionsFor(robot, scenario.name);
  if (scenario.plot_window) {
    options.detail_window = TimeWindow{(*scenario.plot_window)[0], (*scenario.plot_window)[1]};
  }
  for (const PayloadConfig& p : scenario.payloads) {
    options.payloads.push_back({p.t_pick, p.t_drop, p.mass});
  }
  return options;
}

std::vector<PushWindow> PushWindows(const CsvTable& log) {
  std::vector<PushWindow> out;
  const std::vector<double>* t = log.Column("t_s");
  const std::vector<double>* f[3] = {log.Column("push_fx_W_N"), log.Column("push_fy_W_N"),
                                     log.Column("push_fz_W_N")};
  if (t == nullptr || f[0] == nullptr || f[1] == nullptr || f[2] == nullptr) return out;
  bool open = false;
  for (size_t r = 0; r < t->size(); ++r) {
    Vec3 force((*f[0])[r], (*f[1])[r], (*f[2])[r]);
    if (!force.allFinite()) force.setZero();
    const bool pushing = force.norm() > 1e-9;
    if (pushing && !open) {
      out.push_back({(*t)[r], (*t)[r], force});
      open = true;
    }
    if (open) {
      out.back().t1 = (*t)[r];
      if (force.norm() > out.back().peak_W.norm()) out.back().peak_W = force;
    }
    if (!pushing) open = false;
  }
  return out;
}

std::string PushLabel(const PushWindow& push) {
  const double norm = push.peak_W.norm();
  std::string direction;
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (std::abs(push.peak_W(i)) > 0.3 * norm) {
      direction += push.peak_W(i) > 0.0 ? '+' : '-';
      direction += axes[i];
    }
  }
  char buffer[48];
  std::snprintf(buffer, sizeof(buffer), "push %.0f N %s", norm, direction.c_str());
  return buffer;
}

std::optional<TimeWindow> DetailWindow(const CsvTable& log, const PlotOptions& options) {
  if (options.detail_window) return options.detail_window;
  const std::optional<TimeWindow> span = LogSpan(log);
  if (!span) return std::nullopt;
  const double length = std::min(options.detail_window_s, span->t1 - span->t0);
  if (!(length > 0.0)) return std::nullopt;
  // the first push or payload event in the log, else the middle of the run
  double event = std::numeric_limits<double>::infinity();
  for (const PushWindow& p : PushWindows(log)) event = std::min(event, p.t0);
  for (const PayloadMark& p : options.payloads) {
    for (double t : {p.t_pick, p.t_drop}) {
      if (t >= span->t0 && t <= span->t1) event = std::min(event, t);
    }
  }
  double t0 = std::isfinite(event) ? event - kDetailLead : 0.5 * (span->t0 + span->t1 - length);
  t0 = std::floor(t0 * 10.0 + 1e-6) / 10.0;  // on a 0.1 s grid
  t0 = std::clamp(t0, span->t0, span->t1 - length);
  return TimeWindow{t0, t0 + length};
}

std::optional<std::array<double, 2>> RobustRange(std::span<const double> samples,
                                                 int spike_width, double low_percentile,
                                                 double high_percentile) {
  std::vector<double> finite;
  finite.reserve(samples.size());
  for (double v : samples) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  if (finite.empty()) return std::nullopt;
  // running median over spike_width samples (shorter at the ends)
  const int half = std::max(0, spike_width / 2);
  const int n = static_cast<int>(finite.size());
  std::vector<double> filtered(finite.size());
  std::vector<double> around;
  for (int i = 0; i < n; ++i) {
    const int begin = std::max(0, i - half);
    const int end = std::min(n, i + half + 1);
    around.assign(finite.begin() + begin, finite.begin() + end);
    auto middle = around.begin() + static_cast<std::ptrdiff_t>(around.size() / 2);
    std::nth_element(around.begin(), middle, around.end());
    filtered[static_cast<size_t>(i)] = *middle;
  }
  // percentiles of the filtered samples (nearest rank)
  std::sort(filtered.begin(), filtered.end());
  const auto at = [&](double percentile) {
    const double q = std::clamp(percentile, 0.0, 100.0) / 100.0;
    return filtered[static_cast<size_t>(std::llround(q * (n - 1)))];
  };
  return std::array<double, 2>{at(low_percentile), at(high_percentile)};
}

std::string PlotTitle(const PlotOptions& options, const std::string& run_dir) {
  if (!options.title.empty()) return options.title;
  fs::path path = fs::path(run_dir).lexically_normal();
  if (!path.has_filename()) path = path.parent_path();
  const std::string folder = path.filename().string();
  return folder.empty() || folder == "." ? std::string("run") : folder;
}

PlotScript BuildPlotScript(const CsvTable& log, const std::string& title,
                           const PlotOptions& options) {
  return BuildScript(ColumnsWithData(log), &log, title, options);
}

PlotScript BuildPlotScript(const std::vector<std::string>& columns, const std::string& title,
                           const PlotOptions& options) {
  return BuildScript(columns, nullptr, title, options);
}

std::vector<std::string> WritePlots(const std::string& run_dir, const PlotOptions& options,
                                    std::string* error) {
  const fs::path dir(run_dir);
  const std::string log_path = (dir / "log.csv").string();
  std::string read_error;
  const CsvTable table = ReadCsvTable(log_path, &read_error);
  if (ColumnsWithData(table).empty()) {
    SetError(error, read_error.empty() ? log_path + ": no column with data" : read_error);
    return {};
  }
  const PlotScript script = BuildPlotScript(table, PlotTitle(options, run_dir), options);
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
