#include "hector/sweep/capacity.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hector/common/error.h"
#include "hector/io/json_writer.h"
#include "hector/io/subprocess.h"
#include "hector/io/yaml_util.h"
#include "hector/scenario/runner.h"
#include "hector/scenario/trials.h"
#include "hector/sweep/sweep_runner.h"
#include "hector/sweep/worker_pool.h"

namespace fs = std::filesystem;

namespace hector::sweep {
namespace {

using io::detail::Fail;
using io::detail::ReadContext;

std::string Fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

double Number(const YAML::Node& node, const std::string& key, double lo, double hi,
              const ReadContext& ctx) {
  double v = 0.0;
  if (!node.IsScalar() || !io::detail::ParseDouble(node.Scalar(), &v) || !(v >= lo && v <= hi)) {
    Fail(ctx, node, 0, key,
         "expected a number in [" + io::JsonWriter::FormatNumber(lo) + ", " +
             io::JsonWriter::FormatNumber(hi) + "], got " + io::detail::Describe(node));
  }
  return v;
}

std::vector<double> Numbers(const YAML::Node& node, const std::string& key, double lo,
                            double hi, const ReadContext& ctx) {
  if (!node.IsSequence()) Fail(ctx, node, 0, key, "expected a list of numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < node.size(); ++i) {
    v.push_back(Number(node[i], key + "[" + std::to_string(i) + "]", lo, hi, ctx));
  }
  return v;
}

// folder of one probe: curve c, direction d
std::string RunName(std::size_t c, std::size_t d) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "c%zu_d%zu", c, d);
  return buf;
}

std::string Label(const std::optional<double>& phase) {
  return phase ? "phase " + io::JsonWriter::FormatNumber(*phase) : std::string("standing");
}

}  // namespace

CapacityConfig LoadCapacityFile(const std::string& path) {
  const YAML::Node root = io::ParseYamlFile(path);
  ReadContext ctx;
  ctx.file = path;
  if (!root.IsMap()) Fail(ctx, root, 1, "(top level)", "expected a mapping");
  const std::vector<std::string> allowed = {
      "name", "description", "base", "set", "timeout_s", "direction_step_deg", "duration",
      "start", "phases", "phase_after_s", "body", "impulse_max", "tolerance", "marks"};
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string reason = "unknown key";
      const std::string hint = io::detail::ClosestName(key, allowed);
      if (!hint.empty()) reason += " (did you mean '" + hint + "'?)";
      Fail(ctx, item.first, 0, key, reason);
    }
  }
  CapacityConfig c;
  c.file = path;
  if (!root["name"] || !root["name"].IsScalar()) Fail(ctx, root, 1, "name", "missing required key");
  c.name = root["name"].Scalar();
  if (!root["base"] || !root["base"].IsScalar()) Fail(ctx, root, 1, "base", "missing required key");
  const fs::path base = fs::path(path).parent_path() / root["base"].Scalar();
  if (!fs::is_regular_file(base)) {
    Fail(ctx, root["base"], 0, "base", "scenario file " + base.string() + " not found");
  }
  c.base = base.lexically_normal().string();
  if (const YAML::Node set = root["set"]) {
    if (!set.IsSequence()) Fail(ctx, set, 0, "set", "expected a list of key=value");
    for (std::size_t i = 0; i < set.size(); ++i) {
      const std::string key = "set[" + std::to_string(i) + "]";
      if (!set[i].IsScalar() || set[i].Scalar().find('=') == std::string::npos) {
        Fail(ctx, set[i], 0, key, "expected key=value");
      }
      const std::string assignment = set[i].Scalar();
      const std::string k = assignment.substr(0, assignment.find('='));
      CheckSweepKey(k, path, io::detail::NodeLine(set[i]), key);
      if (k.rfind("disturbances", 0) == 0) {
        Fail(ctx, set[i], 0, key, "the capacity search sets the disturbances itself");
      }
      c.set.push_back(assignment);
    }
  }
  if (root["timeout_s"]) c.timeout_s = Number(root["timeout_s"], "timeout_s", 1e-3, 1e7, ctx);
  if (root["direction_step_deg"]) {
    c.direction_step_deg = Number(root["direction_step_deg"], "direction_step_deg", 1, 360, ctx);
  }
  if (root["duration"]) c.duration = Number(root["duration"], "duration", 1e-3, 100, ctx);
  if (root["start"].IsDefined() == root["phases"].IsDefined()) {
    Fail(ctx, root, 1, "start", "give exactly one of start (s) and phases (gait cycle)");
  }
  if (root["start"]) c.start = Number(root["start"], "start", 0, 1e5, ctx);
  if (root["phases"]) {
    c.phases = Numbers(root["phases"], "phases", 0, 1, ctx);
    for (std::size_t i = 0; i < c.phases.size(); ++i) {
      if (c.phases[i] >= 1.0) Fail(ctx, root["phases"][i], 0, "phases", "a phase is in [0, 1)");
    }
    if (c.phases.empty()) Fail(ctx, root["phases"], 0, "phases", "give at least one phase");
  }
  if (root["phase_after_s"]) {
    c.phase_after_s = Number(root["phase_after_s"], "phase_after_s", 0, 1e5, ctx);
  }
  if (root["body"]) c.body = root["body"].Scalar();
  if (root["impulse_max"]) c.impulse_max = Number(root["impulse_max"], "impulse_max", 1e-3, 1e3, ctx);
  if (root["tolerance"]) c.tolerance = Number(root["tolerance"], "tolerance", 1e-4, 1e3, ctx);
  if (root["marks"]) c.marks = Numbers(root["marks"], "marks", 0, 1e3, ctx);
  // a trial set in the base scenario is cleared: one run per probe
  if (scenario::HasTrials(LoadBaseScenario(c.base, c.set, path).scenario)) {
    c.set.insert(c.set.begin(), {"trials.key=", "trials.values=[]"});
  }
  if (!c.phases.empty()) c.gait = BaseGaitTiming(c.base, c.set, path, "phases");
  // one probe must load
  LoadBaseScenario(c.base,
                   ProbeOverrides(c, 0.0, c.impulse_max,
                                  c.phases.empty() ? std::nullopt : std::optional(c.phases[0])),
                   path);
  return c;
}

std::vector<std::string> ProbeOverrides(const CapacityConfig& config, double direction_deg,
                                        double impulse, std::optional<double> phase) {
  std::vector<std::string> o = config.set;
  const double t = phase ? config.gait.PhaseTime(*phase, config.phase_after_s) : *config.start;
  const double force = impulse / config.duration;
  const double angle = direction_deg * M_PI / 180.0;
  o.push_back("disturbances=[{t: " + Fmt(t) + ", duration: " + Fmt(config.duration) +
              ", body: " + config.body + ", force: [" + Fmt(force * std::cos(angle)) + ", " +
              Fmt(force * std::sin(angle)) + ", 0]}]");
  return o;
}

std::optional<double> NextProbe(const CapacityConfig& config, const CapacityPoint& point) {
  if (point.runs == 0) return config.impulse_max;
  if (point.censored || point.failed - point.survived <= config.tolerance) return std::nullopt;
  return 0.5 * (point.survived + point.failed);
}

void RecordProbe(double impulse, bool survived, const CapacityConfig& config,
                 CapacityPoint* point) {
  ++point->runs;
  if (survived) {
    point->survived = std::max(point->survived, impulse);
    if (impulse >= config.impulse_max) {
      point->censored = true;
      point->failed = config.impulse_max;
    }
  } else {
    point->failed = std::min(point->failed, impulse);
  }
}

std::string CapacityPlotScript(const CapacityConfig& config,
                               const std::vector<CapacityCurve>& curves,
                               const std::string& stem) {
  double r_max = 0.0;
  for (const CapacityCurve& c : curves) {
    for (const CapacityPoint& p : c.points) r_max = std::max(r_max, p.failed);
  }
  for (double m : config.marks) r_max = std::max(r_max, m);
  r_max = std::max(1.0, std::ceil(1.1 * r_max));
  std::ostringstream s;
  s << "hector_terminal = strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0 ? \"pngcairo\" : \"png\"\n"
    << "eval sprintf(\"set terminal %s size 900,900\", hector_terminal)\n"
    << "set output '" << stem << ".png'\n"
    << "set title \"" << config.name << ": largest " << io::JsonWriter::FormatNumber(config.duration)
    << " s push impulse survived [N s] per direction\\n(0 deg = +x forward, 90 deg = +y "
       "left; bisection tolerance "
    << io::JsonWriter::FormatNumber(config.tolerance) << " N s)\" noenhanced\n"
    << "set polar\nset angles degrees\nset theta top ccw\nset size square\n"
    << "unset border\nunset xtics\nunset ytics\nset grid polar 15\n"
    << "set rrange [0:" << r_max << "]\nset trange [0:360]\n"
    << "set xrange [-" << r_max << ":" << r_max << "]\nset yrange [-" << r_max << ":" << r_max
    << "]\nset rtics axis scale 0.5\nset ttics 0,45\nset key outside bottom center horizontal\n"
    << "set samples 361\n";
  s << "plot ";
  for (std::size_t i = 0; i < curves.size(); ++i) {
    s << "'" << stem << ".dat' index " << i << " using 1:2 with linespoints lw 2 pt 7 ps 0.8 title '"
      << curves[i].label << "' noenhanced, ";
  }
  for (double m : config.marks) {
    s << io::JsonWriter::FormatNumber(m) << " with lines dt 2 lw 1.5 lc rgb 'gray30' title 'SPEC "
      << io::JsonWriter::FormatNumber(m) << " N s', ";
  }
  std::string text = s.str();
  text.resize(text.size() - 2);
  return text + "\n";
}

CapacityResult RunCapacity(const CapacityConfig& config, const CapacityRunOptions& options) {
  HECTOR_DEMAND(!options.worker_argv.empty());
  const fs::path out(options.out_dir);
  std::error_code ec;
  fs::create_directories(out / "runs", ec);
  if (ec) throw ConfigError(options.out_dir, 0, "--out", "cannot create: " + ec.message());
  CapacityResult result;
  // curves and directions
  std::vector<std::optional<double>> phases;
  if (config.phases.empty()) {
    phases.push_back(std::nullopt);
  } else {
    for (double p : config.phases) phases.push_back(p);
  }
  const int directions = static_cast<int>(std::ceil(360.0 / config.direction_step_deg - 1e-9));
  for (const std::optional<double>& phase : phases) {
    CapacityCurve curve;
    curve.label = Label(phase);
    curve.phase = phase;
    for (int d = 0; d < directions; ++d) {
      CapacityPoint p;
      p.direction_deg = d * config.direction_step_deg;
      p.failed = config.impulse_max;
      curve.points.push_back(p);
    }
    result.curves.push_back(curve);
  }
  // bisection rounds: one probe of every unfinished point per round, run in parallel
  for (int round = 0;; ++round) {
    struct Probe {
      CapacityPoint* point;
      double impulse;
    };
    std::vector<Probe> probes;
    std::vector<WorkerJob> jobs;
    std::vector<std::string> dirs;
    for (std::size_t c = 0; c < result.curves.size(); ++c) {
      CapacityCurve& curve = result.curves[c];
      for (std::size_t d = 0; d < curve.points.size(); ++d) {
        CapacityPoint& p = curve.points[d];
        const std::optional<double> impulse = NextProbe(config, p);
        if (!impulse) continue;
        const fs::path run_dir = out / "runs" / RunName(c, d);
        fs::remove_all(run_dir, ec);
        fs::create_directories(run_dir, ec);
        WorkerJob job;
        job.argv = options.worker_argv;
        job.argv.insert(job.argv.end(),
                        {config.base, "--out", run_dir.string(), "--no-plots", "--quiet"});
        for (const std::string& o : ProbeOverrides(config, p.direction_deg, *impulse, curve.phase)) {
          job.argv.insert(job.argv.end(), {"--set", o});
        }
        job.log_path = (run_dir / "worker.log").string();
        jobs.push_back(job);
        probes.push_back({&p, *impulse});
        dirs.push_back(run_dir.string());
      }
    }
    if (probes.empty()) break;
    RunWorkerJobs(jobs, std::max(1, options.jobs), config.timeout_s,
                  [&](std::size_t i, const WorkerOutcome& outcome) {
                    TrialDraw draw;
                    const TrialRecord r = RecordFromRun(draw, outcome, dirs[i]);
                    RecordProbe(probes[i].impulse, r.passed, config, probes[i].point);
                  });
    if (options.on_round) options.on_round(round, static_cast<int>(probes.size()));
  }
  fs::remove_all(out / "runs", ec);
  // capacity.json and capacity.dat
  result.json_path = (out / "capacity.json").string();
  WriteCapacityJson(config, result.curves, result.json_path);
  std::ofstream(out / "capacity.dat") << CapacityData(result.curves);
  std::ofstream(out / "capacity.gp") << CapacityPlotScript(config, result.curves);
  const io::ProcessResult gnuplot = io::RunProcess({"gnuplot", "capacity.gp"}, out.string());
  if (gnuplot.exit_status == 0 && fs::is_regular_file(out / "capacity.png")) {
    result.plot_path = (out / "capacity.png").string();
  } else {
    result.plot_error = "gnuplot failed: " + gnuplot.output;
  }
  return result;
}

void WriteCapacityJson(const CapacityConfig& config, const std::vector<CapacityCurve>& curves,
                       const std::string& path) {
  io::JsonWriter json;
  json.BeginObject();
  json.Key("name").Value(config.name);
  json.Key("base").Value(config.base);
  json.Key("push_duration_s").Value(config.duration);
  json.Key("impulse_max_Ns").Value(config.impulse_max);
  json.Key("tolerance_Ns").Value(config.tolerance);
  json.Key("direction_convention").Value("deg in W from +x (forward) towards +y (left)");
  json.Key("marks_Ns").Value(std::span<const double>(config.marks));
  json.Key("ablations").BeginArray();
  for (const std::string& a : config.ablations) json.Value(a);
  json.EndArray();
  json.Key("curves").BeginArray();
  for (const CapacityCurve& curve : curves) {
    json.BeginObject();
    json.Key("label").Value(curve.label);
    if (curve.phase) {
      json.Key("phase").Value(*curve.phase);
      json.Key("push_start_s").Value(config.gait.PhaseTime(*curve.phase, config.phase_after_s));
    } else {
      json.Key("push_start_s").Value(*config.start);
    }
    json.Key("points").BeginArray();
    for (const CapacityPoint& p : curve.points) {
      json.BeginObject();
      json.Key("direction_deg").Value(p.direction_deg);
      json.Key("capacity_Ns").Value(p.capacity());
      json.Key("failed_Ns").Value(p.failed);
      json.Key("censored").Value(p.censored);
      json.Key("runs").Value(p.runs);
      json.EndObject();
    }
    json.EndArray();
    json.EndObject();
  }
  json.EndArray();
  json.EndObject();
  json.WriteFile(path);
}

std::string CapacityData(const std::vector<CapacityCurve>& curves) {
  std::ostringstream dat;
  for (const CapacityCurve& curve : curves) {
    dat << "# " << curve.label << ": direction_deg capacity_Ns failed_Ns\n";
    for (const CapacityPoint& p : curve.points) {
      dat << Fmt(p.direction_deg) << " " << Fmt(p.capacity()) << " " << Fmt(p.failed) << "\n";
    }
    // close the curve
    if (!curve.points.empty()) {
      dat << Fmt(curve.points.front().direction_deg + 360.0) << " "
          << Fmt(curve.points.front().capacity()) << " " << Fmt(curve.points.front().failed)
          << "\n";
    }
    dat << "\n\n";
  }
  return dat.str();
}

CapacityRecord ReadCapacityJson(const std::string& dir) {
  const std::string path = (fs::path(dir) / "capacity.json").string();
  if (!fs::is_regular_file(path)) {
    throw ConfigError(path, 0, "capacity.json", "missing (not a capacity folder)");
  }
  const YAML::Node root = io::ParseYamlFile(path);
  ReadContext ctx;
  ctx.file = path;
  const auto need = [&](const YAML::Node& node, const std::string& key) {
    const YAML::Node v = node[key];
    if (!v) Fail(ctx, node, 0, key, "missing");
    return v;
  };
  CapacityRecord r;
  r.config.file = path;
  const YAML::Node name = need(root, "name");
  if (!name.IsScalar()) Fail(ctx, name, 0, "name", "expected a string");
  r.config.name = name.Scalar();
  r.config.duration = Number(need(root, "push_duration_s"), "push_duration_s", 1e-6, 1e6, ctx);
  r.config.impulse_max = Number(need(root, "impulse_max_Ns"), "impulse_max_Ns", 0.0, 1e9, ctx);
  r.config.tolerance = Number(need(root, "tolerance_Ns"), "tolerance_Ns", 0.0, 1e9, ctx);
  r.config.marks = Numbers(need(root, "marks_Ns"), "marks_Ns", 0.0, 1e9, ctx);
  const YAML::Node ablations = need(root, "ablations");
  if (!ablations.IsSequence()) Fail(ctx, ablations, 0, "ablations", "expected a list");
  for (std::size_t i = 0; i < ablations.size(); ++i) {
    r.config.ablations.push_back(ablations[i].Scalar());
  }
  const YAML::Node curves = need(root, "curves");
  if (!curves.IsSequence() || curves.size() == 0) {
    Fail(ctx, curves, 0, "curves", "expected a non-empty list");
  }
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const std::string key = "curves[" + std::to_string(c) + "]";
    CapacityCurve curve;
    const YAML::Node label = need(curves[c], "label");
    curve.label = label.Scalar();
    if (curves[c]["phase"]) {
      curve.phase = Number(curves[c]["phase"], key + ".phase", 0.0, 1.0, ctx);
    }
    const YAML::Node points = need(curves[c], "points");
    if (!points.IsSequence()) Fail(ctx, points, 0, key + ".points", "expected a list");
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::string pk = key + ".points[" + std::to_string(i) + "]";
      CapacityPoint p;
      p.direction_deg =
          Number(need(points[i], "direction_deg"), pk + ".direction_deg", -360.0, 720.0, ctx);
      p.survived = Number(need(points[i], "capacity_Ns"), pk + ".capacity_Ns", 0.0, 1e9, ctx);
      p.failed = Number(need(points[i], "failed_Ns"), pk + ".failed_Ns", 0.0, 1e9, ctx);
      p.censored = need(points[i], "censored").as<bool>(false);
      p.runs = static_cast<int>(Number(need(points[i], "runs"), pk + ".runs", 0.0, 1e9, ctx));
      curve.points.push_back(p);
    }
    r.curves.push_back(curve);
  }
  return r;
}

CapacityResult PlotCapacityOverlay(const std::vector<std::string>& dirs,
                                   const std::vector<std::string>& labels,
                                   const std::string& out_dir) {
  if (dirs.size() < 2) throw ConfigError("", 0, "overlay", "give at least two capacity folders");
  if (!labels.empty() && labels.size() != dirs.size()) {
    throw ConfigError("", 0, "--label",
                      "give one label per folder (" + std::to_string(dirs.size()) + "), got " +
                          std::to_string(labels.size()));
  }
  CapacityResult result;
  CapacityConfig plot;
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    const CapacityRecord r = ReadCapacityJson(dirs[k]);
    if (k == 0) {
      plot = r.config;
    } else {
      if (r.config.duration != plot.duration) {
        throw ConfigError(r.config.file, 0, "push_duration_s",
                          "differs from " + plot.file + "'s: the curves are not comparable");
      }
      for (double m : r.config.marks) {
        if (std::find(plot.marks.begin(), plot.marks.end(), m) == plot.marks.end()) {
          plot.marks.push_back(m);
        }
      }
      plot.tolerance = std::max(plot.tolerance, r.config.tolerance);
    }
    std::string base = labels.empty() ? std::string() : labels[k];
    if (base.empty()) {
      for (const std::string& a : r.config.ablations) base += (base.empty() ? "" : ", ") + a;
      if (base.empty()) base = "as configured";
    }
    for (CapacityCurve curve : r.curves) {
      const std::vector<CapacityCurve>& first = result.curves;
      if (!first.empty() && curve.points.size() != first.front().points.size()) {
        throw ConfigError(r.config.file, 0, "curves",
                          "other directions than " + dirs.front() + "'s");
      }
      for (std::size_t i = 0; !first.empty() && i < curve.points.size(); ++i) {
        if (std::abs(curve.points[i].direction_deg - first.front().points[i].direction_deg) >
            1e-9) {
          throw ConfigError(r.config.file, 0, "curves",
                            "other directions than " + dirs.front() + "'s");
        }
      }
      curve.label = r.curves.size() > 1 ? base + ", " + curve.label : base;
      result.curves.push_back(curve);
    }
  }
  const fs::path out(out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw ConfigError(out_dir, 0, "--out", "cannot create: " + ec.message());
  std::ofstream(out / "capacity_overlay.dat") << CapacityData(result.curves);
  std::ofstream(out / "capacity_overlay.gp")
      << CapacityPlotScript(plot, result.curves, "capacity_overlay");
  const io::ProcessResult gnuplot =
      io::RunProcess({"gnuplot", "capacity_overlay.gp"}, out.string());
  if (gnuplot.exit_status == 0 && fs::is_regular_file(out / "capacity_overlay.png")) {
    result.plot_path = (out / "capacity_overlay.png").string();
  } else {
    result.plot_error = "gnuplot failed: " + gnuplot.output;
  }
  return result;
}

}  // namespace hector::sweep
