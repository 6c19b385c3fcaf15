#include "hector/scenario/command_script.h"

#include <algorithm>

#include "hector/common/error.h"

namespace hector::scenario {

Command CommandAt(const std::vector<CommandEntry>& entries, double t) {
  Command c;
  // last entry with entry.t <= t
  int active = -1;
  for (int i = 0; i < static_cast<int>(entries.size()); ++i) {
    if (entries[i].t <= t) active = i;
    else break;
  }
  if (active < 0) return c;
  const CommandEntry& e = entries[active];
  c.vx = e.vx;
  c.vy = e.vy;
  c.yaw_rate = e.yaw_rate;
  c.height = e.height;
  // the gait of the latest entry that names one
  for (int i = active; i >= 0; --i) {
    if (entries[i].gait) {
      c.gait = entries[i].gait;
      break;
    }
  }
  if (e.ramp_s > 0.0 && t < e.t + e.ramp_s) {
    const double s = (t - e.t) / e.ramp_s;
    Command prev;
    if (active > 0) {
      const CommandEntry& p = entries[active - 1];
      prev.vx = p.vx;
      prev.vy = p.vy;
      prev.yaw_rate = p.yaw_rate;
      prev.height = p.height;
    }
    c.vx = prev.vx + s * (e.vx - prev.vx);
    c.vy = prev.vy + s * (e.vy - prev.vy);
    c.yaw_rate = prev.yaw_rate + s * (e.yaw_rate - prev.yaw_rate);
    if (prev.height > 0.0 && e.height > 0.0) c.height = prev.height + s * (e.height - prev.height);
  }
  return c;
}

void QuinticBlend(double u, double* s, double* ds_du) {
  u = std::clamp(u, 0.0, 1.0);
  const double u2 = u * u;
  *s = u2 * u * (10.0 - 15.0 * u + 6.0 * u2);
  *ds_du = 30.0 * u2 * (1.0 - 2.0 * u + u2);
}

HandTarget HandTargetAt(const std::vector<CommandEntry>& entries, int arm,
                        const Vec3& p_nominal_B, double t) {
  HandTarget target;
  target.p_BE = p_nominal_B;
  // the segment in effect: from p_from at t_from to p_to over ramp
  Vec3 p_from = p_nominal_B, p_to = p_nominal_B;
  double t_from = 0.0, ramp = 0.0;
  const auto position_at = [&](double time, Vec3* p, Vec3* v) {
    if (ramp <= 0.0 || time >= t_from + ramp) {
      *p = p_to;
      v->setZero();
      return;
    }
    double s = 0.0, ds = 0.0;
    QuinticBlend((time - t_from) / ramp, &s, &ds);
    *p = p_from + s * (p_to - p_from);
    *v = (ds / ramp) * (p_to - p_from);
  };
  for (const CommandEntry& e : entries) {
    if (e.t > t) break;
    const std::optional<Vec3>& p = arm == kLeft ? e.hands.left : e.hands.right;
    if (!p) continue;
    // the new segment starts where the target is at the entry's time
    Vec3 v_unused;
    position_at(e.t, &p_from, &v_unused);
    p_to = *p;
    t_from = e.t;
    ramp = e.hands.ramp_s.value_or(e.ramp_s);
    target.scripted = true;
  }
  position_at(t, &target.p_BE, &target.v_BE);
  return target;
}

void ValidateCommandScript(const std::vector<CommandEntry>& entries, const std::string& file) {
  for (std::size_t i = 1; i < entries.size(); ++i) {
    if (entries[i].t < entries[i - 1].t) {
      throw ConfigError(file, 0, "control.commands[" + std::to_string(i) + "].t",
                        "entries must be sorted by t (" + std::to_string(entries[i].t) +
                            " comes after " + std::to_string(entries[i - 1].t) + ")");
    }
  }
}

}  // namespace hector::scenario
