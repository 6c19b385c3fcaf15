#include "hector/scenario/plots.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hector/scenario/log_reader.h"
#include "hector/sim/model_loader.h"
#include "hector/sim/mujoco_util.h"

namespace hector::scenario {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
const char* kJoints[] = {"left_hip_yaw",      "left_hip_roll",       "left_thigh",
                         "left_knee",         "left_ankle",          "right_hip_yaw",
                         "right_hip_roll",    "right_thigh",         "right_knee",
                         "right_ankle",       "left_shoulder_yaw",   "left_shoulder_pitch",
                         "left_elbow",        "right_shoulder_yaw",  "right_shoulder_pitch",
                         "right_elbow"};

bool OnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (!dir.empty() && access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  }
  return false;
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("hector_plots_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Column names of the runner's log (SPEC section 12), with or without the MPC columns and the
// state estimator's columns (closed_loop.cc; a ground-truth run logs est_* as the truth it
// read but no VIO age or slip flags).
std::vector<std::string> LogColumns(bool with_mpc, bool with_estimator = false) {
  std::vector<std::string> c = {"t_s"};
  for (const char* a : {"x", "y", "z"}) c.push_back(std::string("com_") + a + "_m");
  for (const char* a : {"x", "y", "z"}) c.push_back(std::string("com_v") + a + "_mps");
  for (const char* a : {"x", "y", "z"}) c.push_back(std::string("trunk_") + a + "_m");
  for (const char* a : {"roll_rad", "pitch_rad", "yaw_rad"}) c.push_back(a);
  for (const char* a : {"x", "y", "z"}) c.push_back(std::string("w") + a + "_B_radps");
  for (const char* s : {"left", "right"}) {
    for (const char* a : {"x", "y", "z"}) c.push_back(std::string(s) + "_foot_" + a + "_m");
    c.push_back(std::string(s) + "_contact");
    for (const char* a : {"x", "y", "z"}) c.push_back(std::string(s) + "_grf_" + a + "_N");
  }
  for (const char* a : {"cmd_vx_mps", "cmd_vy_mps", "cmd_yaw_rate_radps"}) c.push_back(a);
  for (const char* j : kJoints) c.push_back(std::string("q_") + j + "_rad");
  for (const char* j : kJoints) c.push_back(std::string("qd_") + j + "_radps");
  for (const char* j : kJoints) c.push_back(std::string("tau_cmd_") + j + "_Nm");
  for (const char* j : kJoints) c.push_back(std::string("tau_") + j + "_Nm");
  if (with_mpc) {
    for (const char* a : {"x", "y", "z"}) c.push_back(std::string("com_ref_") + a + "_m");
    for (const char* a : {"x", "y", "z"}) c.push_back(std::string("com_ref_v") + a + "_mps");
    c.push_back("yaw_ref_rad");
    c.push_back("yaw_rate_W_radps");
    for (const char* s : {"left", "right"}) {
      for (const char* a : {"x", "y", "z"}) c.push_back(std::string("mpc_") + s + "_F" + a + "_N");
      for (const char* a : {"x", "y", "z"}) c.push_back(std::string("mpc_") + s + "_M" + a + "_Nm");
    }
    c.push_back("mpc_solve_us");
    c.push_back("fsm_state");
  }
  for (const char* a : {"x", "y", "z"}) c.push_back(std::string("trunk_v") + a + "_W_mps");
  for (const char* a : {"x", "y", "z"}) c.push_back(std::string("est_trunk_") + a + "_m");
  for (const char* a : {"x", "y", "z"}) c.push_back(std::string("est_trunk_v") + a + "_W_mps");
  for (const char* a : {"roll", "pitch", "yaw"}) c.push_back(std::string("est_") + a + "_rad");
  c.push_back("vio_fresh");
  if (with_estimator) {
    c.push_back("est_vio_age_s");
    c.push_back("est_left_slip");
    c.push_back("est_right_slip");
  }
  return c;
}

// A synthetic walk-and-turn log: forward walking at 0.6 m/s from t = 2 s, yaw rate 1 rad/s
// from t = 4 s to t = 9 s (yaw wraps past pi), alternating stance every 0.3 s.
double Value(const std::string& name, double t) {
  const double vx = t < 2.0 ? 0.0 : 0.6;
  const double yaw_rate = (t > 4.0 && t < 9.0) ? 1.0 : 0.0;
  const double yaw_unwrapped = std::clamp(t - 4.0, 0.0, 5.0);
  const double phase = std::fmod(t, 0.6) / 0.6;  // left stance in [0, 0.5)
  const bool walking = t >= 2.0;
  const bool left_stance = !walking || phase < 0.5;
  const bool right_stance = !walking || phase >= 0.5;
  const double stance_bump = std::sin(kPi * std::fmod(phase, 0.5) * 2.0);
  auto fz = [&](bool stance) { return stance ? (walking ? 160.0 + 30.0 * stance_bump : 80.0) : 0.0; };
  if (name == "t_s") return t;
  if (name == "com_x_m" || name == "com_ref_x_m") {
    return (walking ? 0.6 * (t - 2.0) : 0.0) + (name == "com_x_m" ? 0.01 * std::sin(9 * t) : 0.0);
  }
  if (name == "com_y_m") return 0.02 * std::sin(kPi * t / 0.6);
  if (name == "com_ref_y_m") return 0.0;
  if (name == "com_z_m") return 0.468 + 0.004 * std::sin(2 * kPi * t / 0.3);
  if (name == "com_ref_z_m") return 0.468;
  if (name == "com_vx_mps") return vx + 0.05 * std::sin(2 * kPi * t / 0.3);
  if (name == "com_ref_vx_mps" || name == "cmd_vx_mps") return vx;
  if (name == "com_vy_mps") return 0.1 * std::cos(kPi * t / 0.6);
  if (name == "com_vz_mps") return 0.02 * std::cos(2 * kPi * t / 0.3);
  if (name == "roll_rad") return 0.02 * std::sin(kPi * t / 0.6);
  if (name == "pitch_rad") return 0.01 * std::sin(2 * kPi * t / 0.3) + 0.005;
  if (name == "yaw_rad") return std::remainder(yaw_unwrapped, 2 * kPi);
  if (name == "yaw_ref_rad") return std::remainder(yaw_unwrapped + 0.02, 2 * kPi);
  if (name == "wz_B_radps" || name == "yaw_rate_W_radps") return yaw_rate + 0.1 * std::sin(20 * t);
  if (name == "cmd_yaw_rate_radps") return yaw_rate;
  if (name == "left_grf_z_N") return fz(left_stance) + 3.0 * std::sin(50 * t);
  if (name == "right_grf_z_N") return fz(right_stance) + 3.0 * std::sin(50 * t);
  if (name == "mpc_left_Fz_N") return fz(left_stance);
  if (name == "mpc_right_Fz_N") return fz(right_stance);
  if (name.find("_Fx_N") != std::string::npos || name.find("grf_x") != std::string::npos) {
    return (name.find("left") != std::string::npos ? left_stance : right_stance) ? 10.0 * std::cos(kPi * phase) : 0.0;
  }
  if (name.find("_My_Nm") != std::string::npos) {
    return (name.find("left") != std::string::npos ? left_stance : right_stance) ? 2.0 * stance_bump : 0.0;
  }
  if (name.find("tau_cmd_") == 0 || name.find("tau_") == 0) {
    const double amplitude = name.find("knee") != std::string::npos ? 45.0 : 20.0;
    const double shift = name.find("right") != std::string::npos ? kPi : 0.0;
    const double v = amplitude * std::sin(2 * kPi * t / 0.6 + shift);
    return name.find("tau_cmd_") == 0 ? v : std::clamp(v, -33.5, 33.5);
  }
  if (name == "mpc_solve_us") return 30.0;
  // the estimate: the truth plus a drift that grows in the VIO dropout from t = 6 s to 8 s
  const bool dropout = t >= 6.0 && t < 8.0;
  const double drift = 0.05 * std::clamp(t - 6.0, 0.0, 2.0);
  if (name.find("est_") == 0 && name != "est_vio_age_s" && name.find("_slip") == std::string::npos) {
    const std::string truth = name.substr(4);
    return Value(truth == "trunk_vx_W_mps" ? "com_vx_mps" : truth, t) + drift;
  }
  if (name == "trunk_x_m") return Value("com_x_m", t);
  if (name == "trunk_z_m") return 0.52 + 0.004 * std::sin(2 * kPi * t / 0.3);
  if (name == "trunk_vx_W_mps") return Value("com_vx_mps", t);
  if (name == "vio_fresh") return !dropout && std::fmod(t, 0.04) < 0.01 ? 1.0 : 0.0;
  if (name == "est_vio_age_s") return dropout ? t - 6.0 : std::fmod(t, 0.04);
  if (name == "est_left_slip") return t > 3.0 && t < 3.2 ? 1.0 : 0.0;
  if (name == "est_right_slip") return t > 5.0 && t < 5.1 ? 1.0 : 0.0;
  return 0.0;
}

// nan_estimator: the estimator's VIO age and slip columns hold NaN (a ground-truth run)
void WriteLog(const fs::path& dir, bool with_mpc, bool nan_mpc = false, bool nan_estimator = false) {
  const std::vector<std::string> columns = LogColumns(with_mpc, true);
  std::ofstream out(dir / "log.csv");
  for (size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << "\n";
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.01 * k;
    for (size_t i = 0; i < columns.size(); ++i) {
      const bool mpc = columns[i].find("mpc_") == 0 || columns[i].find("_ref") != std::string::npos;
      char buffer[32];
      const bool estimator =
          columns[i] == "est_vio_age_s" || columns[i].find("_slip") != std::string::npos;
      if ((nan_mpc && mpc) || (nan_estimator && estimator)) {
        std::snprintf(buffer, sizeof(buffer), "nan");
      } else {
        std::snprintf(buffer, sizeof(buffer), "%.9g", Value(columns[i], t));
      }
      out << (i ? "," : "") << buffer;
    }
    out << "\n";
  }
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// the plot options of the repository's humanoid: its peak torques from the MJCF
PlotOptions HumanoidOptions(const std::string& title) {
  return PlotOptionsFor(sim::LoadRobotModel(sim::ModelPath("hector_humanoid.xml")), title);
}

TEST(PlotsTest, OptionsCarryTheModelsPeakTorques) {
  const model::RobotModel robot = sim::LoadRobotModel(sim::ModelPath("hector_humanoid.xml"));
  const PlotOptions options = PlotOptionsFor(robot, "walk");
  EXPECT_EQ(options.title, "walk");
  ASSERT_EQ(options.torque_limits.size(), static_cast<size_t>(robot.num_joints()));
  for (int j = 0; j < robot.num_joints(); ++j) {
    EXPECT_EQ(options.torque_limits[j].joint, model::JointOf(robot, j).joint_name);
    EXPECT_EQ(options.torque_limits[j].peak, model::JointLimitsOf(robot, j).tau_max);
  }
}

TEST(PlotsTest, TorqueLimitLinesAreTheOptionsNotAConstant) {
  // a stronger knee in the options is what the knee panel draws; joints without an entry get
  // no limit lines
  PlotOptions options;
  options.torque_limits = {{"left_knee", 60.0}, {"right_knee", 60.0}};
  const PlotScript script = BuildPlotScript(LogColumns(false), "x", options);
  EXPECT_TRUE(Contains(script.text, "knee (peak ±60 N m)"));
  EXPECT_TRUE(Contains(script.text, "54 with lines"));  // 90 % of 60
  EXPECT_FALSE(Contains(script.text, "33.5"));
  EXPECT_FALSE(Contains(script.text, "hip_yaw (peak"));
  EXPECT_TRUE(Contains(script.text, "set title \"hip_yaw\""));
}

TEST(PlotsTest, ScriptUsesMpcColumnsWhenPresent) {
  const PlotScript script = BuildPlotScript(LogColumns(true), "walk", HumanoidOptions("walk"));
  EXPECT_EQ(script.figures, (std::vector<std::string>{"com.png", "forces.png", "torques.png",
                                                       "yaw.png", "attitude.png"}));
  EXPECT_TRUE(Contains(script.text, "\"com_ref_x_m\""));
  EXPECT_TRUE(Contains(script.text, "\"mpc_left_Fz_N\""));
  EXPECT_TRUE(Contains(script.text, "\"mpc_right_Mz_Nm\""));
  EXPECT_TRUE(Contains(script.text, "\"yaw_rate_W_radps\""));
  EXPECT_TRUE(Contains(script.text, "unwrap(column(\"yaw_ref_rad\"))"));
  EXPECT_TRUE(Contains(script.text, "\"tau_cmd_left_knee_Nm\""));
  EXPECT_TRUE(Contains(script.text, "\"tau_cmd_right_elbow_Nm\""));
  EXPECT_TRUE(Contains(script.text, "51.9 with lines"));
  EXPECT_TRUE(Contains(script.text, "knee (peak ±51.9 N m)"));
  EXPECT_TRUE(Contains(script.text, "-33.5 with lines"));
  EXPECT_TRUE(Contains(script.text, "walk: CoM position (W) and velocity"));
}

TEST(PlotsTest, ScriptFallsBackToMeasuredForcesAndComputedYawRate) {
  const PlotScript script = BuildPlotScript(LogColumns(false), "stand", PlotOptions{});
  EXPECT_EQ(script.figures.size(), 5u);
  EXPECT_FALSE(Contains(script.text, "mpc_"));
  EXPECT_FALSE(Contains(script.text, "com_ref"));
  EXPECT_TRUE(Contains(script.text, "\"left_grf_z_N\""));
  EXPECT_TRUE(Contains(script.text, "measured ground reaction forces"));
  // yaw rate as (R_WB w_B).z from the Euler angles and the body rate
  EXPECT_TRUE(Contains(script.text, "cos(column(\"roll_rad\"))*cos(column(\"pitch_rad\"))"
                                    "*column(\"wz_B_radps\")"));
}

TEST(PlotsTest, ScriptDrawsTheEstimatorFigureOnlyForEstimatorRuns) {
  const PlotScript script = BuildPlotScript(LogColumns(true, true), "walk", PlotOptions{});
  EXPECT_EQ(script.figures, (std::vector<std::string>{"com.png", "forces.png", "torques.png",
                                                       "yaw.png", "attitude.png",
                                                       "estimator.png"}));
  EXPECT_TRUE(Contains(script.text, "walk: state estimate against ground truth (W)"));
  for (const char* column : {"est_trunk_x_m", "trunk_z_m", "est_trunk_vy_W_mps",
                             "trunk_vz_W_mps", "est_pitch_rad"}) {
    EXPECT_TRUE(Contains(script.text, std::string("\"") + column + "\"")) << column;
  }
  EXPECT_TRUE(Contains(script.text, "unwrap(column(\"est_yaw_rad\"))"));
  // the dropouts shaded on a fixed second axis, the slip flags as marks
  EXPECT_TRUE(Contains(script.text, "(column(\"est_vio_age_s\") > 0.05 ? 1 : 0) axes x1y2"));
  EXPECT_TRUE(Contains(script.text, "set y2range [0:1]"));
  EXPECT_TRUE(Contains(script.text, "column(\"est_right_slip\") > 0.5"));
  // a ground-truth run logs est_* (the truth it read) but no VIO age: no estimator figure
  const PlotScript truth = BuildPlotScript(LogColumns(true, false), "walk", PlotOptions{});
  EXPECT_EQ(truth.figures.size(), 5u);
  EXPECT_FALSE(Contains(truth.text, "estimator.png"));
  EXPECT_FALSE(Contains(truth.text, "est_"));
  // the VIO age alone (no estimate columns) has nothing to draw
  EXPECT_TRUE(BuildPlotScript({"t_s", "est_vio_age_s"}, "x", PlotOptions{}).figures.empty());
}

TEST(PlotsTest, ScriptLeavesOutFiguresWithoutColumns) {
  const PlotScript script =
      BuildPlotScript({"t_s", "roll_rad", "pitch_rad", "tau_cmd_left_knee_Nm"}, "x", PlotOptions{});
  EXPECT_EQ(script.figures, (std::vector<std::string>{"torques.png", "attitude.png"}));
  EXPECT_TRUE(BuildPlotScript({"roll_rad"}, "x", PlotOptions{}).figures.empty());
}

TEST(PlotsTest, TitleFromOptionsOrFolder) {
  const fs::path dir = FreshDir("title_folder");
  PlotOptions options;
  EXPECT_EQ(PlotTitle(options, dir.string()), "hector_plots_test_title_folder");
  EXPECT_EQ(PlotTitle(options, dir.string() + "/"), "hector_plots_test_title_folder");
  EXPECT_EQ(PlotTitle(options, "."), "run");
  options.title = "turn \"fast\"";
  EXPECT_EQ(PlotTitle(options, dir.string()), "turn \"fast\"");
}

TEST(PlotsTest, MissingGnuplotIsAnErrorNotACrash) {
  const fs::path dir = FreshDir("no_gnuplot");
  WriteLog(dir, true);
  PlotOptions options;
  options.gnuplot = "/nonexistent/hector-gnuplot";
  std::string error;
  EXPECT_TRUE(WritePlots(dir.string(), options, &error).empty());
  EXPECT_TRUE(Contains(error, "gnuplot")) << error;
  // the script is still there for a later run
  EXPECT_TRUE(fs::exists(dir / "plots.gp"));
}

TEST(PlotsTest, MissingLogIsAnError) {
  const fs::path dir = FreshDir("no_log");
  std::string error;
  EXPECT_TRUE(WritePlots(dir.string(), &error).empty());
  EXPECT_TRUE(Contains(error, "log.csv")) << error;
}

// the synthetic walk-and-turn log of Value() as a table, rows every 0.01 s over [0, 10] s
CsvTable SyntheticTable(const std::vector<std::string>& columns) {
  CsvTable table;
  table.columns = columns;
  table.values.resize(columns.size());
  for (int k = 0; k <= 1000; ++k) {
    for (size_t i = 0; i < columns.size(); ++i) table.values[i].push_back(Value(columns[i], 0.01 * k));
  }
  return table;
}

std::vector<double>& ColumnOf(CsvTable* table, const std::string& name) {
  const int i = table->Find(name);
  EXPECT_GE(i, 0) << name;
  return table->values[static_cast<size_t>(std::max(i, 0))];
}

// the walk log with the columns of the plant's push and the measured contact moments; a push
// of `force` (W) from t0 to t1 (the rows in [t0, t1))
CsvTable PushTable(double t0, double t1, const Vec3& force) {
  std::vector<std::string> columns = LogColumns(true);
  for (const char* a : {"x", "y", "z"}) columns.push_back(std::string("push_f") + a + "_W_N");
  for (const char* s : {"left", "right"}) {
    for (const char* a : {"x", "y", "z"}) columns.push_back(std::string(s) + "_grm_" + a + "_Nm");
  }
  CsvTable table = SyntheticTable(columns);
  const std::vector<double>& t = ColumnOf(&table, "t_s");
  for (int i = 0; i < 3; ++i) {
    std::vector<double>& f = ColumnOf(&table, std::string("push_f") + "xyz"[i] + "_W_N");
    for (size_t r = 0; r < t.size(); ++r) f[r] = t[r] >= t0 - 1e-9 && t[r] < t1 - 1e-9 ? force(i) : 0.0;
  }
  return table;
}

// the section of the script that draws `file` (from its "# ---- file" line to the next)
std::string FigureSection(const std::string& text, const std::string& file) {
  const size_t begin = text.find("# ---- " + file);
  if (begin == std::string::npos) return "";
  const size_t end = text.find("# ---- ", begin + 1);
  return text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

// the y range set for the panel titled `title` in a section of the script; {NaN, NaN} if none
std::array<double, 2> YRangeOf(const std::string& section, const std::string& title) {
  const double nan = std::nan("");
  const size_t at = section.find("set title \"" + title + "\"\n");
  if (at == std::string::npos) return {nan, nan};
  const size_t plot = section.find("\nplot ", at);
  const size_t range = section.find("set yrange [", at);
  if (range == std::string::npos || range > plot) return {nan, nan};
  double lo = nan;
  double hi = nan;
  std::sscanf(section.c_str() + range, "set yrange [%lf:%lf]", &lo, &hi);
  return {lo, hi};
}

size_t CountOf(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(PlotsTest, RobustRangeIgnoresShortSpikesButKeepsSustainedExcursions) {
  // a stance force of 160 +- 30 N with two touchdown spikes of 2 samples to 900 N
  std::vector<double> fz;
  for (int k = 0; k < 300; ++k) fz.push_back(160.0 + 30.0 * std::sin(0.1 * k));
  fz[50] = fz[51] = 900.0;
  fz[200] = fz[201] = 900.0;
  fz[120] = std::nan("");  // NaN samples are skipped
  const auto range = RobustRange(fz);
  ASSERT_TRUE(range.has_value());
  EXPECT_LT((*range)[1], 200.0);
  EXPECT_GT((*range)[1], 185.0);
  EXPECT_LT((*range)[0], 135.0);
  EXPECT_GT((*range)[0], 125.0);
  // a fall: the last 0.3 s (30 of 300 samples) at 0.1 m is part of the range
  std::vector<double> z(300, 0.5);
  for (int k = 270; k < 300; ++k) z[static_cast<size_t>(k)] = 0.1;
  EXPECT_NEAR((*RobustRange(z))[0], 0.1, 1e-12);
  EXPECT_FALSE(RobustRange(std::vector<double>(5, std::nan(""))).has_value());
  EXPECT_FALSE(RobustRange(std::vector<double>{}).has_value());
}

TEST(PlotsTest, TouchdownSpikesDoNotSetThePanelsYRange) {
  CsvTable table = PushTable(0.0, 0.0, Vec3::Zero());
  std::vector<double>& fz = ColumnOf(&table, "left_grf_z_N");
  // a 20 ms spike to 2000 N at each of a few touchdowns in the detail window
  for (int row : {520, 521, 580, 581, 640, 641}) fz[static_cast<size_t>(row)] = 2000.0;
  PlotOptions options;
  options.detail_window = TimeWindow{5.0, 7.0};
  const PlotScript script = BuildPlotScript(table, "spike", options);
  const std::string forces = FigureSection(script.text, "forces.png");
  const std::array<double, 2> range = YRangeOf(forces, "left foot Fz");
  // the stance force peaks at 190 N: the range holds it, with room for the legend, not 2000 N
  EXPECT_GT(range[1], 190.0);
  EXPECT_LT(range[1], 400.0);
  EXPECT_LT(range[0], 0.0);  // swing: 0 N
}

TEST(PlotsTest, PushWindowsAreReadFromTheLogAndMarkedOnEveryFigure) {
  const CsvTable table = PushTable(2.0, 2.1, Vec3(30.0, 0.0, 0.0));
  const std::vector<PushWindow> pushes = PushWindows(table);
  ASSERT_EQ(pushes.size(), 1u);
  EXPECT_NEAR(pushes[0].t0, 2.0, 1e-9);
  EXPECT_NEAR(pushes[0].t1, 2.1, 1e-9);  // the first row without the push
  EXPECT_EQ(PushLabel(pushes[0]), "push 30 N +x");
  EXPECT_EQ(PushLabel({0.0, 1.0, Vec3(20.0, -20.0, 0.0)}), "push 28 N +x-y");
  const PlotScript script = BuildPlotScript(table, "push", PlotOptions{});
  ASSERT_FALSE(script.figures.empty());
  EXPECT_EQ(CountOf(script.text, "set object 1 rect"), script.figures.size());
  for (const std::string& file : script.figures) {
    const std::string section = FigureSection(script.text, file);
    EXPECT_TRUE(Contains(section, "set object 1 rect from 2, graph 0 to 2.1, graph 1 behind"))
        << file;
    EXPECT_TRUE(Contains(section, "\"push 30 N +x\" at first 2,")) << file;
    EXPECT_TRUE(Contains(section, "keyentry with boxes ls 14 title \"push\"")) << file;
    EXPECT_TRUE(Contains(section, "unset object")) << file;
  }
  // no push in the log: no marks
  const PlotScript calm = BuildPlotScript(PushTable(0.0, 0.0, Vec3::Zero()), "calm", PlotOptions{});
  EXPECT_FALSE(Contains(calm.text, "set object"));
  EXPECT_FALSE(Contains(calm.text, "keyentry"));
}

TEST(PlotsTest, PayloadPickAndDropAreMarkedOnEveryFigure) {
  PlotOptions options;
  options.payloads = {{3.0, 8.0, 2.5}, {20.0, 30.0, 1.0}};  // the second is after the log
  const PlotScript script = BuildPlotScript(PushTable(0.0, 0.0, Vec3::Zero()), "carry", options);
  for (const std::string& file : script.figures) {
    const std::string section = FigureSection(script.text, file);
    if (file == "forces.png") {
      // the detail window starts 0.5 s before the pick and is 3 s long: no drop in it
      EXPECT_TRUE(Contains(section, "set xrange [2.5:5.5]")) << section.substr(0, 400);
      EXPECT_TRUE(Contains(section, "set arrow 1 from first 3, graph 0 to first 3, graph 1"));
      EXPECT_FALSE(Contains(section, "drop 2.5 kg"));
      continue;
    }
    EXPECT_TRUE(Contains(section, "set arrow 1 from first 3, graph 0 to first 3, graph 1")) << file;
    EXPECT_TRUE(Contains(section, "set arrow 2 from first 8, graph 0 to first 8, graph 1")) << file;
    EXPECT_FALSE(Contains(section, "set arrow 3")) << file;
    EXPECT_TRUE(Contains(section, "\"pick 2.5 kg\"")) << file;
    EXPECT_TRUE(Contains(section, "\"drop 2.5 kg\"")) << file;
    EXPECT_TRUE(Contains(section, "title \"payload\"")) << file;
  }
}

TEST(PlotsTest, TheWindowLimitsTheForceFiguresXAndYRanges) {
  CsvTable table = PushTable(0.0, 0.0, Vec3::Zero());
  // 1000 N on the left foot for the first second, outside the window
  std::vector<double>& fz = ColumnOf(&table, "mpc_left_Fz_N");
  for (int row = 0; row < 100; ++row) fz[static_cast<size_t>(row)] = 1000.0;
  PlotOptions options;
  options.detail_window = TimeWindow{4.0, 7.0};
  const PlotScript script = BuildPlotScript(table, "walk", options);
  const std::string forces = FigureSection(script.text, "forces.png");
  EXPECT_TRUE(Contains(forces, "set xrange [4:7]"));
  EXPECT_TRUE(Contains(forces, "t in [4, 7] s"));
  // the next figures span the run again ("set autoscale xfix" alone keeps the range)
  EXPECT_TRUE(Contains(forces, "set autoscale x\nset autoscale xfix\n"));
  EXPECT_LT(YRangeOf(forces, "left foot Fz")[1], 400.0);
  // the overview figures span the whole run: the 1000 N is in no other figure's window, and
  // no other figure sets an x range
  for (const std::string& file : script.figures) {
    if (file == "forces.png") continue;
    EXPECT_FALSE(Contains(FigureSection(script.text, file), "set xrange")) << file;
  }
  // measured moments beside the MPC's, per foot, in the same panel
  for (const char* column : {"mpc_left_My_Nm", "left_grm_y_Nm", "mpc_right_Mz_Nm",
                             "right_grm_z_Nm", "right_grf_x_N"}) {
    EXPECT_TRUE(Contains(forces, std::string("\"") + column + "\"")) << column;
  }
  const size_t my = forces.find("set title \"left foot My\"");
  ASSERT_NE(my, std::string::npos);
  const std::string my_plot = forces.substr(my, forces.find("set title", my + 1) - my);
  EXPECT_TRUE(Contains(my_plot, "\"mpc_left_My_Nm\" with lines ls 1 title \"MPC\""));
  EXPECT_TRUE(Contains(my_plot, "\"left_grm_y_Nm\" with lines ls 13 title \"measured\""));
}

TEST(PlotsTest, TheDefaultDetailWindowIsThreeSecondsAtTheFirstPushElseMidRun) {
  PlotOptions options;
  const std::optional<TimeWindow> at_push =
      DetailWindow(PushTable(2.0, 2.1, Vec3(30.0, 0.0, 0.0)), options);
  ASSERT_TRUE(at_push.has_value());
  EXPECT_NEAR(at_push->t0, 1.5, 1e-9);
  EXPECT_NEAR(at_push->t1, 4.5, 1e-9);
  const std::optional<TimeWindow> mid = DetailWindow(PushTable(0.0, 0.0, Vec3::Zero()), options);
  ASSERT_TRUE(mid.has_value());
  EXPECT_NEAR(mid->t0, 3.5, 1e-9);  // the log spans [0, 10] s
  EXPECT_NEAR(mid->t1, 6.5, 1e-9);
  // a push near the end: the window is shifted back into the log
  const std::optional<TimeWindow> late =
      DetailWindow(PushTable(9.5, 9.6, Vec3(0.0, 40.0, 0.0)), options);
  EXPECT_NEAR(late->t0, 7.0, 1e-9);
  EXPECT_NEAR(late->t1, 10.0, 1e-9);
  // the options' window wins
  options.detail_window = TimeWindow{1.0, 2.0};
  EXPECT_NEAR(DetailWindow(PushTable(2.0, 2.1, Vec3(30.0, 0.0, 0.0)), options)->t1, 2.0, 1e-12);
}

TEST(PlotsTest, VelocityIsDrawnInTheCommandsYawFrame) {
  // heading +y (yaw pi/2), walking at 0.6 m/s forward: v_W = (0, 0.6), v_Y = (0.6, 0)
  std::vector<std::string> columns = {"t_s", "yaw_rad", "com_vx_mps", "com_vy_mps", "cmd_vx_mps"};
  CsvTable table;
  table.columns = columns;
  table.values.resize(columns.size());
  for (int k = 0; k <= 200; ++k) {
    const double row[] = {0.01 * k, kPi / 2, 0.0, 0.6, 0.6};
    for (size_t i = 0; i < columns.size(); ++i) table.values[i].push_back(row[i]);
  }
  const PlotScript script = BuildPlotScript(table, "heading_y", PlotOptions{});
  const std::string com = FigureSection(script.text, "com.png");
  const std::string vx = "CoM velocity vx in the yaw frame Y (the command's frame)";
  EXPECT_TRUE(Contains(com, "set ylabel \"vx_Y [m/s]\""));
  EXPECT_TRUE(Contains(com, "(cos(column(\"yaw_rad\"))*column(\"com_vx_mps\") + "
                            "sin(column(\"yaw_rad\"))*column(\"com_vy_mps\"))"));
  const std::array<double, 2> vx_range = YRangeOf(com, vx);
  EXPECT_LT(vx_range[0], 0.6);
  EXPECT_GT(vx_range[1], 0.6);
  // vy_Y is 0 (the range is around 0, not around the world-frame 0.6 m/s)
  const std::array<double, 2> vy_range =
      YRangeOf(com, "CoM velocity vy in the yaw frame Y (the command's frame)");
  EXPECT_LT(vy_range[1], 0.1);
  EXPECT_GT(vy_range[0], -0.1);
}

TEST(PlotsTest, OptionsOfAScenarioCarryItsWindowAndPayloads) {
  const model::RobotModel robot = sim::LoadRobotModel(sim::ModelPath("hector_humanoid.xml"));
  ScenarioConfig scenario;
  scenario.name = "carry";
  scenario.plot_window = std::array<double, 2>{2.0, 4.5};
  PayloadConfig payload;
  payload.t_pick = 1.0;
  payload.t_drop = 6.0;
  payload.mass = 4.0;
  scenario.payloads.push_back(payload);
  const PlotOptions options = PlotOptionsFor(robot, scenario);
  EXPECT_EQ(options.title, "carry");
  ASSERT_TRUE(options.detail_window.has_value());
  EXPECT_EQ(options.detail_window->t0, 2.0);
  EXPECT_EQ(options.detail_window->t1, 4.5);
  ASSERT_EQ(options.payloads.size(), 1u);
  EXPECT_EQ(options.payloads[0].t_pick, 1.0);
  EXPECT_EQ(options.payloads[0].t_drop, 6.0);
  EXPECT_EQ(options.payloads[0].mass, 4.0);
  EXPECT_EQ(options.torque_limits.size(), static_cast<size_t>(robot.num_joints()));
}

void ExpectFigures(const fs::path& dir, const std::vector<std::string>& written,
                   bool estimator) {
  std::vector<std::string> names = {"com.png", "forces.png", "torques.png", "yaw.png",
                                    "attitude.png"};
  if (estimator) names.push_back("estimator.png");
  ASSERT_EQ(written.size(), names.size());
  EXPECT_EQ(fs::exists(dir / "estimator.png"), estimator);
  for (const std::string& name : names) {
    const fs::path png = dir / name;
    ASSERT_TRUE(fs::exists(png)) << png;
    // a blank 1200x800 PNG is about 5 kB; curves, labels and legends make it much larger
    EXPECT_GT(fs::file_size(png), 20000u) << png;
    std::ifstream in(png, std::ios::binary);
    char magic[8] = {};
    in.read(magic, 8);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << png;
  }
}

TEST(PlotsTest, RendersPngFiguresWithMpcColumns) {
  ASSERT_TRUE(OnPath("gnuplot")) << "gnuplot is not on PATH (setup.sh installs gnuplot-nox)";
  const fs::path dir = FreshDir("render_mpc");
  WriteLog(dir, true);
  std::string error;
  const std::vector<std::string> written =
      WritePlots(dir.string(), HumanoidOptions("walk_turn_synthetic"), &error);
  EXPECT_TRUE(error.empty()) << error;
  ExpectFigures(dir, written, true);
}

TEST(PlotsTest, RendersPngFiguresWithoutMpcColumns) {
  ASSERT_TRUE(OnPath("gnuplot")) << "gnuplot is not on PATH (setup.sh installs gnuplot-nox)";
  // no MPC columns at all: measured forces, yaw rate computed from w_B and roll/pitch; a
  // ground-truth run (VIO age and slip flags NaN): no estimator figure
  const fs::path dir = FreshDir("render_plain");
  WriteLog(dir, false, false, true);
  std::string error;
  const std::vector<std::string> written = WritePlots(dir.string(), &error);
  EXPECT_TRUE(error.empty()) << error;
  ExpectFigures(dir, written, false);
}

// the walk log with the payload columns of closed_loop.cc: 2.5 kg held from 3 s to 8 s (plant
// and schedule), the estimate rising to it over 0.5 s, the hands 2 cm off their targets in x
CsvTable PayloadTable() {
  std::vector<std::string> columns = LogColumns(true);
  const std::vector<std::string> payload = {"payload_true_kg", "payload_scheduled_kg",
                                            "payload_mass_est_kg"};
  columns.insert(columns.end(), payload.begin(), payload.end());
  for (const char* side : {"left", "right"}) {
    for (const char* a : {"x", "y", "z"}) {
      columns.push_back(std::string("hand_") + side + "_" + a + "_B_m");
      columns.push_back(std::string("hand_") + side + "_target_" + a + "_B_m");
    }
  }
  CsvTable table = SyntheticTable(columns);
  const std::vector<double>& t = ColumnOf(&table, "t_s");
  for (size_t r = 0; r < t.size(); ++r) {
    const bool held = t[r] >= 3.0 && t[r] < 8.0;
    ColumnOf(&table, "payload_true_kg")[r] = held ? 2.5 : 0.0;
    ColumnOf(&table, "payload_scheduled_kg")[r] = held ? 2.5 : 0.0;
    ColumnOf(&table, "payload_mass_est_kg")[r] = held ? 2.5 * std::min((t[r] - 3.0) / 0.5, 1.0) : 0.0;
    for (int side = 0; side < 2; ++side) {
      const std::string s = side == 0 ? "left" : "right";
      const double y = side == 0 ? 0.12 : -0.12;
      const double x = 0.1 + 0.1 * std::sin(t[r]);
      ColumnOf(&table, "hand_" + s + "_target_x_B_m")[r] = x;
      ColumnOf(&table, "hand_" + s + "_x_B_m")[r] = x - 0.02;
      ColumnOf(&table, "hand_" + s + "_target_y_B_m")[r] = y;
      ColumnOf(&table, "hand_" + s + "_y_B_m")[r] = y;
      ColumnOf(&table, "hand_" + s + "_target_z_B_m")[r] = -0.2;
      ColumnOf(&table, "hand_" + s + "_z_B_m")[r] = -0.21;
    }
  }
  return table;
}

TEST(PlotsTest, PayloadFigureDrawsTheMassesAndTheHandsAgainstTheirTargets) {
  PlotOptions options = HumanoidOptions("carry");
  options.payloads = {{3.0, 8.0, 2.5}};
  const PlotScript script = BuildPlotScript(PayloadTable(), "carry", options);
  ASSERT_NE(std::find(script.figures.begin(), script.figures.end(), "payload.png"),
            script.figures.end());
  const std::string section = FigureSection(script.text, "payload.png");
  // two columns: the mass and the left hand per axis, the tracking errors and the right hand
  EXPECT_TRUE(Contains(section, "set multiplot layout 4,2")) << section.substr(0, 600);
  EXPECT_TRUE(Contains(section, "set ylabel \"m_o [kg]\""));
  for (const char* title : {"true (plant)", "scheduled", "estimated"}) {
    EXPECT_TRUE(Contains(section, std::string("title \"") + title + "\"")) << title;
  }
  EXPECT_TRUE(Contains(section, "using \"t_s\":\"payload_scheduled_kg\""));
  for (const char* a : {"x", "y", "z"}) {
    EXPECT_TRUE(Contains(section, std::string("set ylabel \"") + a + "_B [m]\"")) << a;
    for (const char* side : {"left", "right"}) {
      const std::string s = std::string("hand_") + side + "_";
      EXPECT_TRUE(Contains(section, "\"" + s + a + "_B_m\"")) << s << a;
      EXPECT_TRUE(Contains(section, "\"" + s + "target_" + a + "_B_m\"")) << s << a;
    }
  }
  EXPECT_EQ(CountOf(section, "title \"target\""), 6u);
  EXPECT_TRUE(Contains(section, "set title \"left hand x (B, from the trunk origin)\""));
  EXPECT_TRUE(Contains(section, "set title \"right hand z (B, from the trunk origin)\""));
  // the tracking error: the hands are 2 cm off their targets in x and 1 cm in z
  const double off = 1000.0 * std::hypot(0.02, 0.01);
  const std::array<double, 2> error =
      YRangeOf(section, "hand tracking error |p_BE - p_BE,target|");
  EXPECT_LT(error[0], off);
  EXPECT_GT(error[1], off);
  EXPECT_LT(error[1], 1.5 * off);
  // the mass panel's range spans 0 to the held 2.5 kg
  const std::array<double, 2> range = YRangeOf(section, "payload mass");
  EXPECT_LT(range[0], 0.0);
  EXPECT_GT(range[1], 2.5);
  // the pick and drop marked
  EXPECT_TRUE(Contains(section, "\"pick 2.5 kg\""));
  // the torques: the arm joints hold the payload, their y range is their torques and 0 (the
  // synthetic 20 N m amplitude), not the 33.5 N m peak; the legs keep the peak in range
  const std::string torques = FigureSection(script.text, "torques.png");
  const std::array<double, 2> elbow = YRangeOf(torques, "elbow, holds the payload (peak ±33.5 N m)");
  EXPECT_GT(elbow[1], 20.0);
  EXPECT_LT(elbow[1], 33.5);
  EXPECT_GT(YRangeOf(torques, "thigh (peak ±33.5 N m)")[1], 33.5);
  // without payloads (none in the scenario, none held in the log): no payload figure
  CsvTable unloaded = PayloadTable();
  for (const char* name : {"payload_true_kg", "payload_scheduled_kg"}) {
    for (double& v : ColumnOf(&unloaded, name)) v = 0.0;
  }
  const PlotScript plain = BuildPlotScript(unloaded, "stand", HumanoidOptions("stand"));
  EXPECT_EQ(std::find(plain.figures.begin(), plain.figures.end(), "payload.png"),
            plain.figures.end());
  // held in the log but not in the options (a run folder without its config): drawn
  const PlotScript from_log = BuildPlotScript(PayloadTable(), "carry", HumanoidOptions("carry"));
  EXPECT_NE(std::find(from_log.figures.begin(), from_log.figures.end(), "payload.png"),
            from_log.figures.end());
}

TEST(PlotsTest, RendersThePayloadFigure) {
  ASSERT_TRUE(OnPath("gnuplot")) << "gnuplot is not on PATH (setup.sh installs gnuplot-nox)";
  const fs::path dir = FreshDir("render_payload");
  const CsvTable table = PayloadTable();
  {
    std::ofstream out(dir / "log.csv");
    for (size_t i = 0; i < table.columns.size(); ++i) out << (i ? "," : "") << table.columns[i];
    out << "\n";
    for (size_t r = 0; r < table.values.front().size(); ++r) {
      for (size_t i = 0; i < table.columns.size(); ++i) {
        char buffer[32];
        std::snprintf(buffer, sizeof(buffer), "%.9g", table.values[i][r]);
        out << (i ? "," : "") << buffer;
      }
      out << "\n";
    }
  }
  PlotOptions options = HumanoidOptions("carry_synthetic");
  options.payloads = {{3.0, 8.0, 2.5}};
  std::string error;
  const std::vector<std::string> written = WritePlots(dir.string(), options, &error);
  EXPECT_TRUE(error.empty()) << error;
  const fs::path png = dir / "payload.png";
  EXPECT_NE(std::find(written.begin(), written.end(), png.string()), written.end());
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 20000u);
}

}  // namespace
}  // namespace hector::scenario
