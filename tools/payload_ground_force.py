#!/usr/bin/env python3
"""The measured vertical ground force rise per pick (issue #15 "Done when", docs/payloads.md).

Runs each scenario with `hector run` (full length, plots off) and prints one Markdown table
row per pick from its metrics.json (metrics.payloads[i].ground_force, scenario/metrics.h
PickForceRise): the plant's total vertical contact force on both feet averaged over a window
before the pick and one after it, the rise, m_o g (m_o the plant's held mass averaged over
the after window) and their ratio, the scene's mean vertical contact force on the held
payload over the after window (support: a package still touching its table; rise + support
= m_o g when the robot carries the rest), and the grasp offset (the payload's centre from the
hands' midpoint at the pick, B). A scenario with trials (carry_2p5kg: slat layouts) gives
one row per trial. Only the standard library (json, subprocess).

Usage: tools/payload_ground_force.py HECTOR_BINARY OUT_DIR SCENARIO.yaml [SCENARIO.yaml ...]
       [-- extra hector run arguments]
Example: tools/payload_ground_force.py build/hector out/ground_force scenarios/carry_8kg.yaml
"""
import json
import os
import subprocess
import sys


def fmt(v, digits=2):
    return "-" if v is None else f"{v:.{digits}f}"


def window(w):
    return "-" if w[0] is None else f"[{w[0]:.2f}, {w[1]:.2f})"


def rows_of(name, folder):
    """Markdown rows of one run folder (or of each trial_* folder under it)."""
    trials = sorted(d for d in os.listdir(folder) if d.startswith("trial_"))
    if trials:
        out = []
        for t in trials:
            out += rows_of(f"{name} {t}", os.path.join(folder, t))
        return out
    with open(os.path.join(folder, "metrics.json")) as f:
        metrics = json.load(f)
    m = metrics["metrics"]
    out = []
    for i, p in enumerate(m["payloads"]):
        g = p.get("ground_force")
        if not p["picked"] or g is None:
            out.append(f"| {name} | {i} | not picked | | | | | | | | |")
            continue
        offset = p["grasp_offset_B_m"]
        off = "-" if offset[0] is None else "(" + ", ".join(f"{1000 * v:.0f}" for v in offset) + ")"
        out.append(
            f"| {name} | {i} | {window(g['window_before_s'])} / {window(g['window_after_s'])} | "
            f"{fmt(g['held_mass_kg'])} | {fmt(g['fz_before_N'], 1)} | {fmt(g['fz_after_N'], 1)} | "
            f"{fmt(g['rise_N'], 1)} | {fmt(g['m_o_g_N'], 1)} | {fmt(g['rise_over_m_o_g'], 3)} | "
            f"{fmt(g['payload_support_after_N'], 1)} | {off} |")
    return out


def main(argv):
    if "--" in argv:
        cut = argv.index("--")
        args, extra = argv[:cut], argv[cut + 1:]
    else:
        args, extra = argv, []
    if len(args) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    hector, out_dir, scenarios = args[0], args[1], args[2:]
    print("| scenario | pick | windows before / after [s] | m_o [kg] | Fz before [N] | "
          "Fz after [N] | rise [N] | m_o g [N] | rise / m_o g | support [N] | "
          "grasp offset B [mm] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for path in scenarios:
        name = os.path.splitext(os.path.basename(path))[0]
        folder = os.path.join(out_dir, name)
        # the runs' own output (verdict lines) to stderr: stdout is the table
        subprocess.run([hector, "run", path, "--no-plots", "--quiet", "--out", folder] + extra,
                       check=False, stdout=sys.stderr)
        for row in rows_of(name, folder):
            print(row, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
