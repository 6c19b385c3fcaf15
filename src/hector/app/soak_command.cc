#include "hector/app/soak_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hector/app/exit_code.h"
#include "hector/common/error.h"
#include "hector/hw/soak.h"
#include "hector/control/fsm/fsm.h"
#include "hector/io/json_writer.h"
#include "hector/scenario/runner.h"

namespace hector::app {
namespace {

// one injected fault of a soak event record; t_event: the event's time
void WriteFaultJson(const hw::SoakFaultRecord& f, double t_event, io::JsonWriter* json) {
  json->BeginObject();
  json->Key("kind").Value(f.kind >= 0 ? hw::SoakFaultName(static_cast<hw::SoakFault>(f.kind))
                                      : "none");
  json->Key("t_s").Value(f.t_s);
  json->Key("before_event_s").Value(t_event - f.t_s);
  json->Key("direction").Value(f.direction == 0 ? "states" : f.direction == 1 ? "commands"
                                                                              : "both");
  json->Key("joint").Value(f.joint);
  json->Key("count").Value(f.count);
  json->Key("duration_s").Value(f.duration_s);
  json->EndObject();
}
namespace fs = std::filesystem;

struct SoakArgs {
  std::string scenario = std::string(HECTOR_SOURCE_DIR) + "/scenarios/stand.yaml";
  std::vector<std::string> overrides;
  std::string out_dir;
  double duration_s = 60.0;
  int seed = 1;
  bool quiet = false;
};

void Soak(const SoakArgs& args) {
  scenario::LoadOptions load;
  load.overrides = args.overrides;
  const scenario::RunConfig config = scenario::LoadRunConfig(args.scenario, load);
  if (args.duration_s <= 0.0) throw ConfigError("--duration", 0, "duration", "must be > 0 s");
  const fs::path out = args.out_dir.empty() ? fs::path("out") / "soak" : fs::path(args.out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw ConfigError(out.string(), 0, "--out", "cannot create folder: " + ec.message());
  hw::SoakOptions options;
  options.duration_s = args.duration_s;
  options.seed = args.seed;
  const hw::SoakCounts c = hw::RunSoak(config, options, args.quiet ? nullptr : stdout);
  const bool passed = hw::SoakPassed(c);

  io::JsonWriter json;
  json.BeginObject();
  json.Key("scenario").Value(config.scenario.name);
  json.Key("seed").Value(args.seed);
  json.Key("simulated_s").Value(c.simulated_s);
  json.Key("wall_s").Value(c.wall_s);
  json.Key("passed").Value(passed);
  json.Key("controller_bad_commands").Value(c.controller_bad_commands);
  json.Key("unsafe_reaching_plant").Value(c.unsafe_reaching_plant);
  json.Key("long_outages").Value(c.long_outages);
  json.Key("long_outages_undamped").Value(c.long_outages_undamped);
  json.Key("injected_bad_commands").Value(c.injected_bad_commands);
  json.Key("robot_rejected").Value(c.robot_rejected);
  json.Key("robot_clamped").Value(c.robot_clamped);
  json.Key("watchdog_trips").Value(c.watchdog_trips);
  json.Key("falls").Value(c.falls);
  json.Key("dampings").Value(c.dampings);
  json.Key("resets").Value(c.resets);
  json.Key("recoveries").Value(c.recoveries);
  json.Key("recovery_median_s").Value(c.recovery_median_s);
  json.Key("recovery_max_s").Value(c.recovery_max_s);
  json.Key("faults").BeginObject();
  for (int k = 0; k < hw::kNumSoakFaults; ++k) {
    json.Key(hw::SoakFaultName(static_cast<hw::SoakFault>(k))).Value(c.faults[k]);
  }
  json.EndObject();
  json.Key("events_after_fault").BeginObject();
  for (int k = 0; k < hw::kNumSoakFaults; ++k) {
    json.Key(hw::SoakFaultName(static_cast<hw::SoakFault>(k))).Value(c.events_after[k]);
  }
  json.EndObject();
  json.Key("events").BeginArray();
  for (const hw::SoakEvent& e : c.events) {
    json.BeginObject();
    json.Key("t_s").Value(e.t_s);
    json.Key("kind").Value(e.fell ? "fall" : "damping");
    json.Key("controller_cause")
        .Value(std::string(control::DampingCauseName(
            static_cast<control::DampingCause>(e.controller_cause))));
    json.Key("robot_watchdog").Value(e.robot_watchdog);
    json.Key("phase").Value(e.walking ? "walking" : "standing");
    json.Key("trunk_height_m").Value(e.trunk_height_m);
    json.Key("roll").Value(e.roll);
    json.Key("pitch").Value(e.pitch);
    json.Key("last_fault");
    WriteFaultJson(e.last_fault, e.t_s, &json);
    json.Key("earlier_faults").BeginArray();
    for (const hw::SoakFaultRecord& f : e.earlier_faults) {
      if (f.kind >= 0) WriteFaultJson(f, e.t_s, &json);
    }
    json.EndArray();
    json.EndObject();
  }
  json.EndArray();
  json.Key("state_link");
  hw::WriteLinkStatsJson(c.state_link, &json);
  json.Key("command_link");
  hw::WriteLinkStatsJson(c.command_link, &json);
  json.EndObject();
  const std::string path = (out / "soak.json").string();
  json.WriteFile(path);

  std::int64_t faults = 0;
  for (std::int64_t f : c.faults) faults += f;
  std::printf("soak %s: %s (%.0f s simulated in %.0f s wall, %lld faults)\n",
              config.scenario.name.c_str(), passed ? "PASS" : "FAIL", c.simulated_s, c.wall_s,
              static_cast<long long>(faults));
  std::printf("  bad commands sent by the controller %lld, unsafe commands at the plant %lld, "
              "long outages not damped in time %lld of %lld\n",
              static_cast<long long>(c.controller_bad_commands),
              static_cast<long long>(c.unsafe_reaching_plant),
              static_cast<long long>(c.long_outages_undamped),
              static_cast<long long>(c.long_outages));
  std::printf("  injected bad commands %lld (robot rejected %lld), falls %lld, dampings %lld, "
              "resets %lld, recovered %lld (median %.2f s, max %.2f s)\n",
              static_cast<long long>(c.injected_bad_commands),
              static_cast<long long>(c.robot_rejected), static_cast<long long>(c.falls),
              static_cast<long long>(c.dampings), static_cast<long long>(c.resets),
              static_cast<long long>(c.recoveries), c.recovery_median_s, c.recovery_max_s);
  std::printf("  states: %llu accepted, %llu lost, %llu dup, %llu reordered, %llu corrupted; "
              "commands: %llu accepted, %llu lost, %llu dup, %llu reordered, %llu corrupted\n",
              static_cast<unsigned long long>(c.state_link.accepted),
              static_cast<unsigned long long>(c.state_link.lost),
              static_cast<unsigned long long>(c.state_link.duplicated),
              static_cast<unsigned long long>(c.state_link.reordered),
              static_cast<unsigned long long>(c.state_link.corrupted),
              static_cast<unsigned long long>(c.command_link.accepted),
              static_cast<unsigned long long>(c.command_link.lost),
              static_cast<unsigned long long>(c.command_link.duplicated),
              static_cast<unsigned long long>(c.command_link.reordered),
              static_cast<unsigned long long>(c.command_link.corrupted));
  std::printf("  counts: %s\n", path.c_str());
  std::fflush(stdout);
  SetExitCode(passed ? 0 : 1);
}

}  // namespace

void AddSoakCommand(CLI::App* app) {
  auto args = std::make_shared<SoakArgs>();
  CLI::App* cmd = app->add_subcommand(
      "soak", "Fault-injection soak of the UDP link on loopback, lockstep (docs/hw_link.md): "
              "walking and standing, one fault per second of every kind; exit 0 when no bad "
              "command was sent or reached the plant and every long outage ended in damping");
  cmd->add_option("scenario", args->scenario,
                  "Scenario YAML for robot, terrain and configs (default scenarios/stand.yaml)");
  cmd->add_option("--duration", args->duration_s, "Simulated seconds (default 60)");
  cmd->add_option("--seed", args->seed, "Fault RNG seed (default 1)");
  cmd->add_option("--set", args->overrides, "Override a key (repeatable)");
  cmd->add_option("--out", args->out_dir, "Output folder (default out/soak)");
  cmd->add_flag("--quiet", args->quiet, "No progress lines");
  cmd->callback([args] { Soak(*args); });
}

}  // namespace hector::app
