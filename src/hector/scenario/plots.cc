#include "hector/scenario/plots.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

extern char** environ;

namespace hector::scenario {
namespace {

namespace fs = std::filesystem;

// leg joints in the order of the log, without side prefix (SPEC section 3)
constexpr const char* kLegJoints[] = {"hip_yaw", "hip_roll", "thigh", "knee", "ankle"};
constexpr const char* kArmJoints[] = {"shoulder_yaw", "shoulder_pitch", "elbow"};
constexpr const char* kSides[] = {"left", "right"};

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

// One curve of a panel: a column of log.csv against t_s, or a constant.
struct Curve {
  std::string y;  // gnuplot using-expression for y: "\"name\"" or "(expression)"; empty: constant
  double constant = 0.0;
  std::string title;  // empty: notitle
  int style = kStyleLeft;
};

struct Panel {
  std::string title;
  std::string ylabel;
  std::vector<Curve> curves;
};

struct Figure {
  std::string file;
  std::string title;
  std::vector<Panel> panels;
  int rows = 0;  // panels per column (filled column by column); 0: from the panel count
};

std::string Trim(const std::string& s) {
  size_t begin = 0;
  size_t end = s.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(s[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(s[end - 1]))) --end;
  return s.substr(begin, end - begin);
}

std::vector<std::string> SplitComma(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(Trim(field));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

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

// the string value of a top-level-looking "key": "value" pair in JSON text; empty if absent
std::string JsonStringValue(const std::string& text, const std::string& key) {
  const std::string quoted = "\"" + key + "\"";
  size_t at = 0;
  while ((at = text.find(quoted, at)) != std::string::npos) {
    size_t p = at + quoted.size();
    while (p < text.size() && std::isspace(static_cast<unsigned char>(text[p]))) ++p;
    if (p >= text.size() || text[p] != ':') {
      at = p;
      continue;
    }
    ++p;
    while (p < text.size() && std::isspace(static_cast<unsigned char>(text[p]))) ++p;
    if (p >= text.size() || text[p] != '"') return "";
    ++p;
    std::string value;
    while (p < text.size() && text[p] != '"') {
      if (text[p] == '\\' && p + 1 < text.size()) {
        ++p;
        switch (text[p]) {
          case 'n': value += ' '; break;
          case 't': value += ' '; break;
          case 'u': value += '?'; p += 4; break;
          default: value += text[p]; break;
        }
      } else {
        value += text[p];
      }
      ++p;
    }
    return value;
  }
  return "";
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
      const std::string s = kSides[side];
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
        const std::string s = kSides[side];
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

// (c) commanded (before saturation) joint torques with the peak limits
Figure TorquesFigure(const ColumnSet& cols, const PlotOptions& options) {
  const bool commanded = cols.HasPrefix("tau_cmd_");
  const std::string prefix = commanded ? "tau_cmd_" : "tau_";
  Figure figure{"torques.png",
                commanded ? "commanded joint torques (before saturation)" : "applied joint torques",
                {}};
  for (const char* joint : kLegJoints) {
    const std::string j = joint;
    Panel panel{j, "torque [N m]", {}};
    for (int side = 0; side < 2; ++side) {
      const std::string s = kSides[side];
      AddColumnCurve(cols, prefix + s + "_" + j + "_Nm", s, side == 0 ? kStyleLeft : kStyleRight,
                     &panel);
    }
    if (!HasData(panel)) continue;
    AddTorqueLimits(j == "knee" ? options.knee_peak_torque : options.peak_torque, options, &panel);
    figure.panels.push_back(std::move(panel));
  }
  const int num_leg_panels = static_cast<int>(figure.panels.size());
  for (const char* joint : kArmJoints) {
    const std::string j = joint;
    Panel panel{j, "torque [N m]", {}};
    for (int side = 0; side < 2; ++side) {
      const std::string s = kSides[side];
      AddColumnCurve(cols, prefix + s + "_" + j + "_Nm", s, side == 0 ? kStyleLeft : kStyleRight,
                     &panel);
    }
    if (!HasData(panel)) continue;
    AddTorqueLimits(options.peak_torque, options, &panel);
    figure.panels.push_back(std::move(panel));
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
      s << " with lines ls " << curve.style << " "
        << (curve.title.empty() ? std::string("notitle") : "title " + Quote(curve.title));
    }
    s << "\n";
  }
  s << "unset multiplot\nset output\n";
}

// Runs program with args in dir; returns the exit status (or -1 when it could not start) and
// the combined stdout/stderr in *output.
int RunProcess(const std::string& program, const std::vector<std::string>& args,
               const std::string& dir, std::string* output) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) {
    *output = std::string("pipe: ") + std::strerror(errno);
    return -1;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawn_error = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (spawn_error != 0) {
    close(pipe_fds[0]);
    *output = std::strerror(spawn_error);
    return -1;
  }
  char buffer[4096];
  for (;;) {
    const ssize_t got = read(pipe_fds[0], buffer, sizeof(buffer));
    if (got > 0) {
      output->append(buffer, static_cast<size_t>(got));
    } else if (got < 0 && errno == EINTR) {
      continue;
    } else {
      break;
    }
  }
  close(pipe_fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace

std::vector<std::string> ReadCsvHeader(const std::string& csv_path, std::string* error) {
  std::ifstream in(csv_path);
  if (!in) {
    SetError(error, csv_path + ": cannot open: " + std::strerror(errno));
    return {};
  }
  std::string line;
  if (!std::getline(in, line) || Trim(line).empty()) {
    SetError(error, csv_path + ": no header line");
    return {};
  }
  return SplitComma(Trim(line));
}

std::vector<std::string> ReadCsvColumnsWithData(const std::string& csv_path, std::string* error) {
  const std::vector<std::string> header = ReadCsvHeader(csv_path, error);
  if (header.empty()) return {};
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);
  std::vector<bool> found(header.size(), false);
  size_t num_found = 0;
  while (num_found < header.size() && std::getline(in, line)) {
    size_t column = 0;
    size_t begin = 0;
    while (column < header.size() && begin <= line.size()) {
      size_t end = line.find(',', begin);
      if (end == std::string::npos) end = line.size();
      if (!found[column] && end > begin) {
        // strtod stops at the comma
        const char* field = line.c_str() + begin;
        char* parse_end = nullptr;
        const double value = std::strtod(field, &parse_end);
        if (parse_end != field && std::isfinite(value)) {
          found[column] = true;
          ++num_found;
        }
      }
      ++column;
      begin = end + 1;
    }
  }
  std::vector<std::string> out;
  for (size_t i = 0; i < header.size(); ++i) {
    if (found[i]) out.push_back(header[i]);
  }
  return out;
}

std::string ScenarioTitle(const std::string& run_dir) {
  std::ifstream in(fs::path(run_dir) / "metrics.json");
  if (in) {
    std::stringstream text;
    text << in.rdbuf();
    const std::string name = Trim(JsonStringValue(text.str(), "scenario"));
    if (!name.empty()) return name;
  }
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
                            YawFigure(cols), AttitudeFigure(cols), ExternalForceFigure(cols)};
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
  const PlotScript script = BuildPlotScript(columns, ScenarioTitle(run_dir), options);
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
  std::string output;
  const int status = RunProcess(options.gnuplot, {"plots.gp"}, dir.string(), &output);
  std::vector<std::string> written;
  for (const std::string& file : script.figures) {
    std::error_code ec;
    const fs::path png = dir / file;
    if (fs::exists(png, ec) && fs::file_size(png, ec) > 0) written.push_back(png.string());
  }
  if (status < 0) {
    SetError(error, "cannot run '" + options.gnuplot + "' (" + output +
                        "); install gnuplot (Debian: apt-get install gnuplot-nox), then run "
                        "`gnuplot plots.gp` in " + dir.string());
  } else if (status != 0 || written.size() != script.figures.size()) {
    SetError(error, "gnuplot " + script_path.string() + " exited with status " +
                        std::to_string(status) + ", wrote " + std::to_string(written.size()) +
                        " of " + std::to_string(script.figures.size()) + " figures: " +
                        Trim(output));
  }
  return written;
}

std::vector<std::string> WritePlots(const std::string& run_dir, std::string* error) {
  return WritePlots(run_dir, PlotOptions{}, error);
}

}  // namespace hector::scenario
