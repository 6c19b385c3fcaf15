#include "hector/sweep/sweep_summary.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "hector/common/error.h"
#include "hector/io/json_writer.h"
#include "hector/io/yaml_util.h"

namespace hector::sweep {
namespace {

constexpr double kZ95 = 1.959963984540054;  // two-sided 95 % normal quantile

std::string Num(double v) { return io::JsonWriter::FormatNumber(v); }

double ScalarNumber(const YAML::Node& node) {
  double v = std::nan("");
  if (node.IsScalar()) io::detail::ParseDouble(node.Scalar(), &v);
  return v;
}

void WriteRate(const RateCount& c, io::JsonWriter* json) {
  const WilsonInterval w = c.interval();
  json->Key("n").Value(c.n);
  json->Key("passed").Value(c.passed);
  json->Key("rate").Value(c.rate());
  json->Key("wilson95").BeginArray().Value(w.lo).Value(w.hi).EndArray();
}

std::string Percent(double f) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f %%", 100.0 * f);
  return buf;
}

std::string RateLine(const RateCount& c) {
  const WilsonInterval w = c.interval();
  char buf[128];
  std::snprintf(buf, sizeof(buf), "%d/%d  %6.1f %%  [%5.1f, %5.1f] %%", c.passed, c.n,
                100.0 * c.rate(), 100.0 * w.lo, 100.0 * w.hi);
  return buf;
}

}  // namespace

WilsonInterval Wilson95(int passed, int n) {
  if (n <= 0) return {};
  const double p = static_cast<double>(passed) / n;
  const double z2 = kZ95 * kZ95;
  const double denominator = 1.0 + z2 / n;
  const double center = (p + z2 / (2.0 * n)) / denominator;
  const double half = kZ95 * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denominator;
  // at k = 0 and k = n an end is exactly 0 or 1 (center and half cancel, up to rounding)
  return {passed == 0 ? 0.0 : std::max(0.0, center - half),
          passed == n ? 1.0 : std::min(1.0, center + half)};
}

const char* TrialStatusName(TrialStatus status) {
  switch (status) {
    case TrialStatus::kOk: return "ok";
    case TrialStatus::kError: return "error";
    case TrialStatus::kTimeout: return "timeout";
    case TrialStatus::kCrash: return "crash";
  }
  return "?";
}

std::string TrialRecordJson(const TrialRecord& r) {
  io::JsonWriter json(0);
  json.BeginObject();
  json.Key("trial").Value(r.trial);
  json.Key("values").BeginObject();
  for (const DrawnValue& v : r.values) {
    json.Key(v.name);
    if (v.number) {
      json.Value(*v.number);
    } else {
      json.Value(v.text);
    }
  }
  json.EndObject();
  json.Key("status").Value(TrialStatusName(r.status));
  json.Key("passed").Value(r.passed);
  json.Key("failures").BeginArray();
  for (const std::string& f : r.failures) json.Value(f);
  json.EndArray();
  json.Key("metrics").BeginObject();
  for (const auto& [name, value] : r.metrics) json.Key(name).Value(value);
  json.EndObject();
  json.Key("wall_time_s").Value(r.wall_time_s);
  json.Key("exit_code").Value(r.exit_code);
  json.Key("signal").Value(r.signal);
  json.Key("message").Value(r.message);
  json.EndObject();
  return json.str();
}

TrialRecord ParseTrialRecord(const std::string& line, const std::string& file,
                             int line_number) {
  TrialRecord r;
  try {
    const YAML::Node node = YAML::Load(line);
    if (!node.IsMap() || !node["trial"] || !node["status"] || !node["passed"]) {
      throw ConfigError(file, line_number, "", "not a trial record (trial, status, passed)");
    }
    r.trial = node["trial"].as<int>();
    for (const auto& item : node["values"]) {
      DrawnValue v;
      v.name = item.first.as<std::string>();
      v.text = item.second.Scalar();
      double number = 0.0;
      // strings stay strings: a quoted JSON string has the tag "!"
      if (item.second.Tag() != "!" && io::detail::ParseDouble(v.text, &number)) {
        v.number = number;
        v.text = Num(number);
      }
      r.values.push_back(v);
    }
    const std::string status = node["status"].as<std::string>();
    bool known = false;
    for (TrialStatus s : {TrialStatus::kOk, TrialStatus::kError, TrialStatus::kTimeout,
                          TrialStatus::kCrash}) {
      if (status == TrialStatusName(s)) {
        r.status = s;
        known = true;
      }
    }
    if (!known) throw ConfigError(file, line_number, "status", "unknown status '" + status + "'");
    r.passed = node["passed"].as<bool>();
    for (const auto& f : node["failures"]) r.failures.push_back(f.as<std::string>());
    for (const auto& item : node["metrics"]) {
      r.metrics.emplace_back(item.first.as<std::string>(), ScalarNumber(item.second));
    }
    r.wall_time_s = ScalarNumber(node["wall_time_s"]);
    if (node["exit_code"]) r.exit_code = node["exit_code"].as<int>();
    if (node["signal"]) r.signal = node["signal"].as<int>();
    if (node["message"]) r.message = node["message"].as<std::string>();
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, line_number, "", std::string("bad trial record: ") + e.what());
  }
  return r;
}

std::vector<TrialRecord> ReadTrialsJsonl(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, 0, "", "cannot read the trial records (trials.jsonl)");
  std::vector<TrialRecord> records;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    records.push_back(ParseTrialRecord(line, path, number));
  }
  return records;
}

std::string ShardSpec::text() const {
  return std::to_string(index) + "/" + std::to_string(count);
}

ShardSpec ParseShard(const std::string& text, const std::string& option) {
  const std::size_t slash = text.find('/');
  int index = 0;
  int count = 0;
  bool overflow = false;
  if (slash == std::string::npos ||
      !io::detail::ParseInt(text.substr(0, slash), &index, &overflow) ||
      !io::detail::ParseInt(text.substr(slash + 1), &count, &overflow) || count < 1 ||
      index < 0 || index >= count) {
    throw ConfigError("", 0, option, "expected I/N with 0 <= I < N, got '" + text + "'");
  }
  return {index, count};
}

SweepSummary Summarize(const std::string& name, int trials, const ShardSpec& shard,
                       const std::vector<BinSpec>& bins, const std::vector<TrialRecord>& records) {
  SweepSummary s;
  s.name = name;
  s.trials = trials;
  s.shard = shard;
  std::vector<const TrialRecord*> by_trial(static_cast<std::size_t>(trials), nullptr);
  for (const TrialRecord& r : records) {
    HECTOR_DEMAND(r.trial >= 0 && r.trial < trials);
    by_trial[static_cast<std::size_t>(r.trial)] = &r;
  }
  std::map<std::string, int> statuses;
  std::map<std::string, int> failures;
  // bin rows in a fixed order: edges in order, distinct values sorted
  std::vector<std::map<std::string, RateCount>> distinct(bins.size());
  std::vector<std::map<std::string, std::pair<double, RateCount>>> distinct_numeric(bins.size());
  s.bins.resize(bins.size());
  for (std::size_t b = 0; b < bins.size(); ++b) {
    s.bins[b].value = bins[b].value;
    for (std::size_t e = 0; e + 1 < bins[b].edges.size(); ++e) {
      const bool last = e + 2 == bins[b].edges.size();
      BinRow row;
      row.label.append("[").append(Num(bins[b].edges[e])).append(", ");
      row.label.append(Num(bins[b].edges[e + 1])).append(last ? "]" : ")");
      s.bins[b].rows.push_back(row);
    }
  }
  for (int k = 0; k < trials; ++k) {
    if (!shard.Contains(k)) continue;
    ++s.expected;
    const TrialRecord* r = by_trial[static_cast<std::size_t>(k)];
    if (r == nullptr) {
      s.missing.push_back(k);
      continue;
    }
    ++s.overall.n;
    if (r->passed) ++s.overall.passed;
    ++statuses[TrialStatusName(r->status)];
    for (const std::string& f : r->failures) ++failures[f];
    for (std::size_t b = 0; b < bins.size(); ++b) {
      const DrawnValue* v = nullptr;
      for (const DrawnValue& dv : r->values) {
        if (dv.name == bins[b].value) v = &dv;
      }
      if (v == nullptr) continue;
      RateCount* c = nullptr;
      if (!bins[b].edges.empty()) {
        const std::vector<double>& edges = bins[b].edges;
        if (v->number && *v->number >= edges.front() && *v->number <= edges.back()) {
          std::size_t e = static_cast<std::size_t>(
              std::upper_bound(edges.begin(), edges.end(), *v->number) - edges.begin());
          e = std::min(e, edges.size() - 1) - 1;
          c = &s.bins[b].rows[e].count;
        } else {
          c = &distinct[b]["outside the edges"];
        }
      } else if (v->number) {
        auto& entry = distinct_numeric[b][v->text];
        entry.first = *v->number;
        c = &entry.second;
      } else {
        c = &distinct[b][v->text];
      }
      ++c->n;
      if (r->passed) ++c->passed;
    }
  }
  for (std::size_t b = 0; b < bins.size(); ++b) {
    std::vector<std::pair<double, BinRow>> numeric;
    for (const auto& [label, entry] : distinct_numeric[b]) {
      numeric.push_back({entry.first, {label, entry.second}});
    }
    std::sort(numeric.begin(), numeric.end(),
              [](const auto& a, const auto& c) { return a.first < c.first; });
    for (const auto& [value, row] : numeric) s.bins[b].rows.push_back(row);
    for (const auto& [label, count] : distinct[b]) s.bins[b].rows.push_back({label, count});
  }
  for (const auto& [name_, count] : statuses) s.statuses.emplace_back(name_, count);
  for (const auto& [reason, count] : failures) s.failures.emplace_back(reason, count);
  std::stable_sort(s.failures.begin(), s.failures.end(),
                   [](const auto& a, const auto& c) { return a.second > c.second; });
  return s;
}

std::string SummaryJson(const SweepSummary& s) {
  io::JsonWriter json;
  json.BeginObject();
  json.Key("sweep").Value(s.name);
  json.Key("trials").Value(s.trials);
  json.Key("shard").Value(s.shard.text());
  json.Key("expected").Value(s.expected);
  json.Key("complete").Value(s.missing.empty());
  json.Key("missing").BeginArray();
  for (int k : s.missing) json.Value(k);
  json.EndArray();
  WriteRate(s.overall, &json);
  json.Key("statuses").BeginObject();
  for (const auto& [name, count] : s.statuses) json.Key(name).Value(count);
  json.EndObject();
  json.Key("failures").BeginObject();
  for (const auto& [reason, count] : s.failures) json.Key(reason).Value(count);
  json.EndObject();
  json.Key("bins").BeginArray();
  for (const BinTable& t : s.bins) {
    json.BeginObject();
    json.Key("value").Value(t.value);
    json.Key("rows").BeginArray();
    for (const BinRow& row : t.rows) {
      json.BeginObject();
      json.Key("bin").Value(row.label);
      WriteRate(row.count, &json);
      json.EndObject();
    }
    json.EndArray();
    json.EndObject();
  }
  json.EndArray();
  json.EndObject();
  return json.str();
}

std::string SummaryText(const SweepSummary& s) {
  std::ostringstream out;
  const WilsonInterval w = s.overall.interval();
  out << "sweep " << s.name << (s.shard.count > 1 ? " shard " + s.shard.text() : "") << ": "
      << s.overall.passed << "/" << s.overall.n << " passed, " << Percent(s.overall.rate())
      << " (95 % Wilson interval " << Percent(w.lo) << " to " << Percent(w.hi) << ")\n";
  if (!s.missing.empty()) {
    out << "  missing: " << s.missing.size() << " of " << s.expected << " trials not run\n";
  }
  out << "  status:";
  for (const auto& [name, count] : s.statuses) out << " " << name << " " << count;
  out << "\n";
  if (!s.failures.empty()) {
    out << "  failures:";
    for (const auto& [reason, count] : s.failures) out << " " << reason << " " << count << ";";
    out << "\n";
  }
  for (const BinTable& t : s.bins) {
    out << "  by " << t.value << ":\n";
    for (const BinRow& row : t.rows) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "    %-22s ", row.label.c_str());
      out << buf << RateLine(row.count) << "\n";
    }
  }
  return out.str();
}

}  // namespace hector::sweep
