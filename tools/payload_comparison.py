#!/usr/bin/env python3
"""The MPC's payload models side by side (issue #15 item 3, docs/payloads.md).

Runs each scenario with mpc.payload_model = external_force | combined_body | off, each with
the external-wrench observer at its default (controller.external_wrench.use from
config/controller.yaml) and off, and prints one Markdown table row per run:
  CoM error: the true robot CoM against the controller's CoM reference (first MPC step),
             horizontal, RMS and max over the held window,
  attitude:  RMS and max of the true trunk roll and pitch over the same window,
  torques:   the largest commanded |tau| / peak (before saturation), the share of ticks with a
             saturated joint, and the RMS of the largest leg torque fraction,
  fall:      the time of the first scenario fall (ground truth), or "-".
The held window starts 0.5 s after the first pick and ends at the run's end or its fall.
Only the standard library (csv, json, subprocess).

Usage: tools/payload_comparison.py HECTOR_BINARY OUT_DIR SCENARIO.yaml [SCENARIO.yaml ...]
       [-- extra hector run arguments]
Example: tools/payload_comparison.py build/hector out/payload_cmp scenarios/carry_8kg.yaml \
             scenarios/varying_load.yaml
"""
import csv
import json
import math
import os
import subprocess
import sys

MODELS = ["external_force", "combined_body", "off"]
OBSERVER = [("default", []), ("off", ["--set", "controller.external_wrench.use=off"])]


def first_pick(rows):
    for r in rows:
        if float(r["payload_true_kg"]) > 0.0:
            return float(r["t_s"])
    return 0.0


def summarize(folder):
    with open(os.path.join(folder, "metrics.json")) as f:
        metrics = json.load(f)
    with open(os.path.join(folder, "log.csv")) as f:
        rows = list(csv.DictReader(f))
    m = metrics.get("metrics", metrics)
    fall = m.get("fall_time_s", -1)
    t0 = first_pick(rows) + 0.5
    t1 = fall if fall is not None and fall > 0 else float("inf")
    win = [r for r in rows if t0 <= float(r["t_s"]) < t1]
    com, att, legs = [], [], []
    leg_names = [k for k in rows[0] if k.startswith("tau_cmd_") and "shoulder" not in k
                 and "elbow" not in k]
    for r in win:
        if r["com_ref_x_m"] not in ("nan", ""):
            com.append(math.hypot(float(r["com_x_m"]) - float(r["com_ref_x_m"]),
                                  float(r["com_y_m"]) - float(r["com_ref_y_m"])))
        att.append(math.hypot(float(r["roll_rad"]), float(r["pitch_rad"])))
        legs.append(max(abs(float(r[k])) for k in leg_names))

    def rms(v):
        return math.sqrt(sum(x * x for x in v) / len(v)) if v else float("nan")

    return {
        "com_rms": rms(com), "com_max": max(com) if com else float("nan"),
        "att_rms": rms(att), "att_max": max(att) if att else float("nan"),
        "tau_frac": m.get("max_torque_fraction", float("nan")),
        "sat": m.get("saturation_fraction", float("nan")),
        "leg_tau_rms": rms(legs),
        "fall": fall,
    }


def main():
    args = sys.argv[1:]
    extra = []
    if "--" in args:
        extra = args[args.index("--") + 1:]
        args = args[:args.index("--")]
    if len(args) < 3:
        sys.exit(__doc__)
    binary, out, scenarios = args[0], args[1], args[2:]
    print("| scenario | payload_model | observer | CoM err RMS / max [mm] | "
          "roll-pitch RMS / max [mrad] | max tau/peak | saturated ticks | "
          "leg max-tau RMS [N m] | fall [s] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for scenario in scenarios:
        name = os.path.splitext(os.path.basename(scenario))[0]
        for model in MODELS:
            for obs_name, obs_args in OBSERVER:
                folder = os.path.join(out, f"{name}_{model}_obs_{obs_name}")
                cmd = [binary, "run", scenario, "--out", folder, "--no-plots", "--quiet",
                       "--set", f"mpc.payload_model={model}"] + obs_args + extra
                rc = subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode
                if rc not in (0, 1):
                    sys.exit(f"{' '.join(cmd)}: exit {rc}")
                s = summarize(folder)
                fall = f"{s['fall']:.2f}" if s["fall"] is not None and s["fall"] > 0 else "-"
                print(f"| {name} | {model} | {obs_name} | "
                      f"{1e3 * s['com_rms']:.1f} / {1e3 * s['com_max']:.1f} | "
                      f"{1e3 * s['att_rms']:.1f} / {1e3 * s['att_max']:.1f} | "
                      f"{s['tau_frac']:.2f} | {100 * s['sat']:.2f} % | "
                      f"{s['leg_tau_rms']:.1f} | {fall} |", flush=True)


if __name__ == "__main__":
    main()
