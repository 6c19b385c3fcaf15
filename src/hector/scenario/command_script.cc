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
