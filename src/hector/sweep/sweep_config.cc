#include "hector/sweep/sweep_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string_view>

#include "hector/common/error.h"
#include "hector/io/json_writer.h"
#include "hector/io/yaml_util.h"
#include "hector/scenario/runner.h"
#include "hector/scenario/trials.h"

namespace hector::sweep {
namespace {

using io::detail::Fail;
using io::detail::ReadContext;

std::string NumberText(double value) { return io::JsonWriter::FormatNumber(value); }

// the keys of a mapping must be among `allowed`
void CheckKeys(const YAML::Node& node, const std::vector<std::string>& allowed,
               const std::string& prefix, const ReadContext& ctx) {
  if (!node.IsMap()) {
    Fail(ctx, node, 0, prefix.empty() ? "(top level)" : prefix,
         "expected a mapping, got " + io::detail::Describe(node));
  }
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    bool known = false;
    for (const std::string& a : allowed) known = known || a == key;
    if (!known) {
      std::string reason = "unknown key";
      const std::string hint = io::detail::ClosestName(key, allowed);
      if (!hint.empty()) reason += " (did you mean '" + hint + "'?)";
      Fail(ctx, item.first, 0, prefix + key, reason);
    }
  }
}

double ReadNumber(const YAML::Node& node, const std::string& key, const ReadContext& ctx) {
  double value = 0.0;
  if (!node.IsScalar() || !io::detail::ParseDouble(node.Scalar(), &value) ||
      !std::isfinite(value)) {
    Fail(ctx, node, 0, key, "expected a finite number, got " + io::detail::Describe(node));
  }
  return value;
}

std::vector<double> ReadNumbers(const YAML::Node& node, const std::string& key,
                                const ReadContext& ctx) {
  if (!node.IsSequence()) {
    Fail(ctx, node, 0, key, "expected a list of numbers, got " + io::detail::Describe(node));
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < node.size(); ++i) {
    values.push_back(ReadNumber(node[i], key + "[" + std::to_string(i) + "]", ctx));
  }
  return values;
}

Distribution ReadDistribution(const YAML::Node& node, const std::string& key,
                              const ReadContext& ctx) {
  Distribution d;
  if (node.IsScalar()) {
    d.kind = Distribution::Kind::kConstant;
    d.choices = {node.Scalar()};
    return d;
  }
  CheckKeys(node, {"uniform", "integer", "choice"}, key + ".", ctx);
  if (node.size() != 1) {
    Fail(ctx, node, 0, key, "give exactly one of uniform: [lo, hi], integer: [lo, hi], "
                            "choice: [a, b, ...]");
  }
  const auto item = *node.begin();
  const std::string kind = item.first.as<std::string>();
  const std::string sub = key + "." + kind;
  if (kind == "choice") {
    d.kind = Distribution::Kind::kChoice;
    if (!item.second.IsSequence() || item.second.size() == 0) {
      Fail(ctx, item.second, 0, sub, "expected a non-empty list of scalars");
    }
    for (std::size_t i = 0; i < item.second.size(); ++i) {
      if (!item.second[i].IsScalar()) {
        Fail(ctx, item.second[i], 0, sub + "[" + std::to_string(i) + "]", "expected a scalar");
      }
      d.choices.push_back(item.second[i].Scalar());
    }
    return d;
  }
  const std::vector<double> range = ReadNumbers(item.second, sub, ctx);
  if (range.size() != 2) Fail(ctx, item.second, 0, sub, "expected [lo, hi]");
  d.lo = range[0];
  d.hi = range[1];
  if (kind == "uniform") {
    d.kind = Distribution::Kind::kUniform;
    if (!(d.lo < d.hi)) Fail(ctx, item.second, 0, sub, "needs lo < hi");
  } else {
    d.kind = Distribution::Kind::kInteger;
    if (d.lo != std::floor(d.lo) || d.hi != std::floor(d.hi) || d.lo > d.hi ||
        std::abs(d.lo) > 1e15 || std::abs(d.hi) > 1e15) {
      Fail(ctx, item.second, 0, sub, "needs integers lo <= hi");
    }
  }
  return d;
}

// a distribution whose values must all be numbers in [lo, hi]
void CheckNumeric(const Distribution& d, const YAML::Node& node, const std::string& key,
                  double lo, double hi, const ReadContext& ctx) {
  auto check = [&](double v) {
    if (!(v >= lo && v <= hi)) {
      Fail(ctx, node, 0, key,
           "values must lie in [" + NumberText(lo) + ", " + NumberText(hi) + "], got " +
               NumberText(v));
    }
  };
  if (d.kind == Distribution::Kind::kUniform || d.kind == Distribution::Kind::kInteger) {
    check(d.lo);
    check(d.hi);
    return;
  }
  for (const std::string& c : d.choices) {
    double v = 0.0;
    if (!io::detail::ParseDouble(c, &v)) Fail(ctx, node, 0, key, "'" + c + "' is not a number");
    check(v);
  }
}

double DrawNumber(const Distribution& d, TrialRng* rng) {
  double v = 0.0;
  const std::string text = d.Draw(rng);
  const bool ok = io::detail::ParseDouble(text, &v);
  HECTOR_DEMAND(ok);
  return v;
}

std::string Fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

// the top-level key of an override "a.b[1].c=..."
std::string OverrideKey(const std::string& assignment) {
  return assignment.substr(0, assignment.find('='));
}

}  // namespace

std::string Distribution::Draw(TrialRng* rng) const {
  const double u = rng->Uniform();
  switch (kind) {
    case Kind::kConstant:
      return choices.front();
    case Kind::kUniform:
      return NumberText(lo + u * (hi - lo));
    case Kind::kInteger: {
      const double n = hi - lo + 1.0;
      return NumberText(lo + std::min(std::floor(u * n), n - 1.0));
    }
    case Kind::kChoice: {
      const std::size_t n = choices.size();
      return choices[std::min(static_cast<std::size_t>(u * static_cast<double>(n)), n - 1)];
    }
  }
  return {};
}

double GaitTiming::PhaseTime(double phase, double after_s) const {
  const double n = std::ceil(after_s / period_s - phase - 1e-12);
  return start_s + (std::max(n, 0.0) + phase) * period_s;
}

void CheckSweepKey(const std::string& key, const std::string& file, int line,
                   const std::string& key_name) {
  const std::string top = key.substr(0, key.find_first_of(".["));
  for (std::string_view tuning : scenario::kTuningSections) {
    if (top == tuning) {
      throw ConfigError(file, line, key_name,
                        "'" + key + "' is controller tuning (" + std::string(tuning) +
                            "): a sweep varies the plant and the task, never the controller");
    }
  }
  if (top == "trials" || top == "use_fixture") {
    throw ConfigError(file, line, key_name, "'" + key + "' cannot be set by a sweep");
  }
}

scenario::RunConfig LoadBaseScenario(const std::string& base,
                                     const std::vector<std::string>& overrides,
                                     const std::string& file) {
  scenario::LoadOptions load;
  load.overrides = overrides;
  try {
    return scenario::LoadRunConfig(base, load);
  } catch (const ConfigError& e) {
    throw ConfigError(file, 0, e.key().empty() ? "set" : e.key(),
                      "the base scenario rejects an override: " + e.reason());
  }
}

GaitTiming BaseGaitTiming(const std::string& base, const std::vector<std::string>& overrides,
                          const std::string& file, const std::string& what) {
  const scenario::RunConfig config = LoadBaseScenario(base, overrides, file);
  for (const scenario::CommandEntry& e : config.scenario.control.commands) {
    if (e.gait && *e.gait != gait::GaitId::kStanding) {
      GaitTiming timing;
      timing.start_s = e.t + config.gaits.start_delay;
      timing.period_s = config.gaits.Get(*e.gait).period;
      return timing;
    }
  }
  throw ConfigError(file, 0, what,
                    "the base scenario " + base + " never starts a walking gait (no command "
                    "entry with gait: walk or step_in_place), so a gait phase has no time");
}

SweepConfig LoadSweepFile(const std::string& path) {
  const YAML::Node root = io::ParseYamlFile(path);
  ReadContext ctx;
  ctx.file = path;
  CheckKeys(root, {"name", "description", "base", "trials", "seed", "timeout_s", "set", "push",
                   "draws", "bins"},
            "", ctx);
  SweepConfig c;
  c.file = path;
  auto required = [&](const char* key) {
    if (!root[key]) Fail(ctx, root, 1, key, "missing required key");
    return root[key];
  };
  const YAML::Node name = required("name");
  if (!name.IsScalar() || name.Scalar().empty()) Fail(ctx, name, 0, "name", "expected a name");
  c.name = name.Scalar();
  const YAML::Node base = required("base");
  if (!base.IsScalar()) Fail(ctx, base, 0, "base", "expected a scenario file path");
  const std::filesystem::path base_path =
      std::filesystem::path(path).parent_path() / base.Scalar();
  if (!std::filesystem::is_regular_file(base_path)) {
    Fail(ctx, base, 0, "base", "scenario file " + base_path.string() + " not found");
  }
  c.base = base_path.lexically_normal().string();
  const double trials = ReadNumber(required("trials"), "trials", ctx);
  if (trials < 1 || trials > 1e8 || trials != std::floor(trials)) {
    Fail(ctx, root["trials"], 0, "trials", "expected a whole number in [1, 1e8]");
  }
  c.trials = static_cast<int>(trials);
  if (root["seed"]) {
    const double seed = ReadNumber(root["seed"], "seed", ctx);
    if (seed < 0 || seed > 9e15 || seed != std::floor(seed)) {
      Fail(ctx, root["seed"], 0, "seed", "expected a whole number >= 0");
    }
    c.seed = static_cast<std::uint64_t>(seed);
  }
  if (root["timeout_s"]) {
    c.timeout_s = ReadNumber(root["timeout_s"], "timeout_s", ctx);
    if (!(c.timeout_s > 0)) Fail(ctx, root["timeout_s"], 0, "timeout_s", "must be > 0");
  }
  if (const YAML::Node set = root["set"]) {
    if (!set.IsSequence()) Fail(ctx, set, 0, "set", "expected a list of key=value");
    for (std::size_t i = 0; i < set.size(); ++i) {
      const std::string key = "set[" + std::to_string(i) + "]";
      if (!set[i].IsScalar() || set[i].Scalar().find('=') == std::string::npos) {
        Fail(ctx, set[i], 0, key, "expected key=value");
      }
      CheckSweepKey(OverrideKey(set[i].Scalar()), path, io::detail::NodeLine(set[i]), key);
      c.set.push_back(set[i].Scalar());
    }
  }
  // the push
  if (const YAML::Node push = root["push"]) {
    CheckKeys(push, {"direction_deg", "impulse", "force", "duration", "start", "phase",
                     "phase_after_s", "body"},
              "push.", ctx);
    PushDraws& p = c.push;
    p.enabled = true;
    if (!push["direction_deg"]) Fail(ctx, push, 0, "push.direction_deg", "missing required key");
    p.direction_deg = ReadDistribution(push["direction_deg"], "push.direction_deg", ctx);
    CheckNumeric(p.direction_deg, push["direction_deg"], "push.direction_deg", -360, 720, ctx);
    if (push["impulse"].IsDefined() == push["force"].IsDefined()) {
      Fail(ctx, push, 0, "push", "give exactly one of impulse (N s) and force (N)");
    }
    if (push["impulse"]) {
      p.impulse = ReadDistribution(push["impulse"], "push.impulse", ctx);
      CheckNumeric(*p.impulse, push["impulse"], "push.impulse", 0, 1e3, ctx);
    } else {
      p.force = ReadDistribution(push["force"], "push.force", ctx);
      CheckNumeric(*p.force, push["force"], "push.force", 0, 1e4, ctx);
    }
    p.duration.choices = {"0.1"};
    if (push["duration"]) {
      p.duration = ReadDistribution(push["duration"], "push.duration", ctx);
      CheckNumeric(p.duration, push["duration"], "push.duration", 1e-3, 100, ctx);
    }
    if (push["start"].IsDefined() == push["phase"].IsDefined()) {
      Fail(ctx, push, 0, "push", "give exactly one of start (s) and phase (gait cycle)");
    }
    if (push["start"]) {
      p.start = ReadDistribution(push["start"], "push.start", ctx);
      CheckNumeric(*p.start, push["start"], "push.start", 0, 1e5, ctx);
    } else {
      p.phase = ReadDistribution(push["phase"], "push.phase", ctx);
      CheckNumeric(*p.phase, push["phase"], "push.phase", 0, 1, ctx);
    }
    if (push["phase_after_s"]) {
      p.phase_after_s = ReadNumber(push["phase_after_s"], "push.phase_after_s", ctx);
      if (p.phase_after_s < 0) Fail(ctx, push["phase_after_s"], 0, "push.phase_after_s", ">= 0");
    }
    if (push["body"]) {
      if (!push["body"].IsScalar()) Fail(ctx, push["body"], 0, "push.body", "expected a name");
      p.body = push["body"].Scalar();
    }
  }
  // generic draws
  if (const YAML::Node draws = root["draws"]) {
    if (!draws.IsSequence()) Fail(ctx, draws, 0, "draws", "expected a list of {key, ...}");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < draws.size(); ++i) {
      const std::string where = "draws[" + std::to_string(i) + "]";
      const YAML::Node d = draws[i];
      CheckKeys(d, {"key", "uniform", "integer", "choice", "value"}, where + ".", ctx);
      if (!d["key"] || !d["key"].IsScalar()) Fail(ctx, d, 0, where + ".key", "missing key");
      KeyDraw kd;
      kd.key = d["key"].Scalar();
      CheckSweepKey(kd.key, path, io::detail::NodeLine(d["key"]), where + ".key");
      if (kd.key.rfind("disturbances", 0) == 0 && c.push.enabled) {
        Fail(ctx, d["key"], 0, where + ".key", "the push block already sets disturbances");
      }
      if (!seen.insert(kd.key).second) Fail(ctx, d["key"], 0, where + ".key", "drawn twice");
      YAML::Node dist(YAML::NodeType::Map);
      int kinds = 0;
      for (const char* kind : {"uniform", "integer", "choice"}) {
        if (d[kind]) {
          dist[kind] = d[kind];
          ++kinds;
        }
      }
      if (d["value"]) {
        kd.distribution = ReadDistribution(d["value"], where + ".value", ctx);
        ++kinds;
      } else if (kinds == 1) {
        kd.distribution = ReadDistribution(dist, where, ctx);
      }
      if (kinds != 1) {
        Fail(ctx, d, 0, where, "give exactly one of uniform, integer, choice, value");
      }
      c.draws.push_back(kd);
    }
  }
  // a trial set in the base scenario (trials: block) is cleared: the sweep draws instead
  if (scenario::HasTrials(LoadBaseScenario(c.base, c.set, path).scenario)) {
    c.set.insert(c.set.begin(), {"trials.key=", "trials.values=[]"});
  }
  // the walking gait's timing for phase pushes
  if (c.push.phase) c.gait = BaseGaitTiming(c.base, c.set, path, "push.phase");
  // bins name drawn values
  std::vector<std::string> names;
  if (c.push.enabled) {
    names = {"push.direction_deg", c.push.impulse ? "push.impulse" : "push.force",
             "push.duration", c.push.start ? "push.start" : "push.phase"};
  }
  for (const KeyDraw& d : c.draws) names.push_back(d.key);
  if (const YAML::Node bins = root["bins"]) {
    if (!bins.IsSequence()) Fail(ctx, bins, 0, "bins", "expected a list of {value, edges}");
    for (std::size_t i = 0; i < bins.size(); ++i) {
      const std::string where = "bins[" + std::to_string(i) + "]";
      CheckKeys(bins[i], {"value", "edges"}, where + ".", ctx);
      BinSpec b;
      if (!bins[i]["value"] || !bins[i]["value"].IsScalar()) {
        Fail(ctx, bins[i], 0, where + ".value", "missing the name of a drawn value");
      }
      b.value = bins[i]["value"].Scalar();
      bool known = false;
      for (const std::string& n : names) known = known || n == b.value;
      if (!known) {
        std::string reason = "'" + b.value + "' is not a drawn value";
        const std::string hint = io::detail::ClosestName(b.value, names);
        if (!hint.empty()) reason += " (did you mean '" + hint + "'?)";
        Fail(ctx, bins[i]["value"], 0, where + ".value", reason);
      }
      if (bins[i]["edges"]) {
        b.edges = ReadNumbers(bins[i]["edges"], where + ".edges", ctx);
        bool increasing = b.edges.size() >= 2;
        for (std::size_t k = 1; k < b.edges.size(); ++k) {
          increasing = increasing && b.edges[k] > b.edges[k - 1];
        }
        if (!increasing) {
          Fail(ctx, bins[i]["edges"], 0, where + ".edges", "needs at least 2 increasing edges");
        }
      }
      c.bins.push_back(b);
    }
  }
  // trial 0 must load: keys and values the base scenario accepts
  LoadBaseScenario(c.base, DrawTrial(c, 0).overrides, path);
  return c;
}

TrialDraw DrawTrial(const SweepConfig& config, int trial) {
  TrialDraw t;
  t.trial = trial;
  t.overrides = config.set;
  TrialRng rng(config.seed, static_cast<std::uint64_t>(trial));
  auto record = [&](const std::string& name, const std::string& text) {
    DrawnValue v;
    v.name = name;
    v.text = text;
    double number = 0.0;
    if (io::detail::ParseDouble(text, &number)) v.number = number;
    t.values.push_back(v);
  };
  const PushDraws& p = config.push;
  if (p.enabled) {
    const double direction_deg = DrawNumber(p.direction_deg, &rng);
    record("push.direction_deg", NumberText(direction_deg));
    const double magnitude = DrawNumber(p.impulse ? *p.impulse : *p.force, &rng);
    record(p.impulse ? "push.impulse" : "push.force", NumberText(magnitude));
    const double duration = DrawNumber(p.duration, &rng);
    record("push.duration", NumberText(duration));
    double start = 0.0;
    if (p.start) {
      start = DrawNumber(*p.start, &rng);
      record("push.start", NumberText(start));
    } else {
      const double phase = DrawNumber(*p.phase, &rng);
      record("push.phase", NumberText(phase));
      start = config.gait.PhaseTime(phase, p.phase_after_s);
    }
    // SPEC section 10: a wrench at the trunk CoM in W; impulse = force x duration
    const double force = p.impulse ? magnitude / duration : magnitude;
    const double angle = direction_deg * M_PI / 180.0;
    t.overrides.push_back("disturbances=[{t: " + Fmt(start) + ", duration: " + Fmt(duration) +
                          ", body: " + p.body + ", force: [" + Fmt(force * std::cos(angle)) +
                          ", " + Fmt(force * std::sin(angle)) + ", 0]}]");
  }
  for (const KeyDraw& d : config.draws) {
    const std::string text = d.distribution.Draw(&rng);
    record(d.key, text);
    t.overrides.push_back(d.key + "=" + text);
  }
  return t;
}

}  // namespace hector::sweep
