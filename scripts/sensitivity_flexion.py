#!/usr/bin/env python3
"""Sensitivity of the flexion experiment's headline results to the choices the paper leaves open.

Runs data/scenarios/flexion.xml (nonlinear discs) once as shipped and once per variation below,
each variation changing one scenario attribute, and prints a Markdown table of Δlordosis,
Δflexion, t_SET, t_sim (t_end - t_SET) and the upright and end L4/5 F_z (docs/validation.md,
"Sensitivity"). Every run is a real `spinesim run` of a modified copy of the scenario.

    scripts/sensitivity_flexion.py [--jobs 2] [--out results/sensitivity] > table.md
"""
import argparse
import concurrent.futures
import copy
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# (label, element path in the scenario, attribute, value, plausible range / source)
VARIATIONS = [
    ("λ-control k_p", "muscles/lambda", "kp", "5", "1-10 per l_CE,opt (EHTM example 3)"),
    ("λ-control k_p", "muscles/lambda", "kp", "20", ""),
    ("λ-control k_d", "muscles/lambda", "kd", "0.25", "0.1-1 s (EHTM example 1 s)"),
    ("λ-control k_d", "muscles/lambda", "kd", "1.0", ""),
    ("feedback delay", "muscles/lambda", "delay", "0.02", "0-30 ms spinal reflex latency"),
    ("base leg STIM", "muscles/stim[@target='legs']", "value", "0.02", "0.02-0.1 co-contraction"),
    ("base leg STIM", "muscles/stim[@target='legs']", "value", "0.08", ""),
    ("activation model", "muscles", "activation", "hatze", "Hatze ν = 3 (Kistemaker 2006) vs first order"),
    ("disc rotational damping d_rot", "discs", "damping_rot", "0.1", "0.02-1 s/rad (paper: none)"),
    ("disc rotational damping d_rot", "discs", "damping_rot", "0.3", ""),
    ("foot layout", "contact", "layout", "heel-ball-toe", "Günther & Ruder 2003 vs gait2392"),
    ("initial state", "initial", "muscles", "equilibrium", "paper: l_CE = l_CE,opt"),
]


def write_variant(base_tree, path, attr, value, out_xml):
    tree = copy.deepcopy(base_tree)
    el = tree.getroot().find(path)
    if el is None:
        raise SystemExit(f"sensitivity_flexion.py: no element '{path}' in the base scenario")
    el.set(attr, value)
    if path == "initial" and attr == "muscles" and value == "equilibrium":
        # today's equilibrium start: spine balanced with its muscles, contacts preloaded
        el.set("spine_equilibrium", "gravity")
        el.set("contact_preload", "true")
    tree.write(out_xml, encoding="UTF-8", xml_declaration=True)


def run(exe, scenario, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "log.txt"), "w") as log:
        rc = subprocess.call([exe, "run", scenario, "--out", out_dir, "--quiet"], stdout=log, stderr=log)
    try:
        with open(os.path.join(out_dir, "summary.json")) as f:
            return rc, json.load(f)
    except (OSError, ValueError):
        return rc, None


def row(label, value, summary):
    if summary is None:
        return f"| {label} | {value} | run failed | | | | | |"
    r = summary.get("results", {})
    t_set = r.get("t_set_s")
    t_sim = summary["t_end_s"] - t_set if t_set is not None else float("nan")
    end = summary.get("end_reason", "?")
    return (f"| {label} | {value} | {r.get('delta_lordosis_deg', float('nan')):.2f} | "
            f"{r.get('delta_flexion_deg', float('nan')):.2f} | {t_set if t_set is not None else float('nan'):.3f} | "
            f"{t_sim:.3f} ({end}) | {r.get('L4L5_Fz_upright_N', float('nan')):.0f} | "
            f"{r.get('L4L5_Fz_end_N', float('nan')):.0f} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "sensitivity"))
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "spinesim"))
    ap.add_argument("--scenario", default=os.path.join(ROOT, "data", "scenarios", "flexion.xml"))
    a = ap.parse_args()
    base = ET.parse(a.scenario)
    os.makedirs(a.out, exist_ok=True)
    cases = [("as shipped", "", None, None, None, "")] + [(l, p, at, v, v, src) for (l, p, at, v, src) in VARIATIONS]
    jobs = []
    for i, (label, path, attr, value, _, _) in enumerate(cases):
        d = os.path.join(a.out, f"case{i:02d}")
        os.makedirs(d, exist_ok=True)
        xml = os.path.join(d, "scenario.xml")
        if attr is None:
            base.write(xml, encoding="UTF-8", xml_declaration=True)
        else:
            write_variant(base, path, attr, value, xml)
        jobs.append((xml, d))
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        results = list(pool.map(lambda j: run(a.exe, *j), jobs))
    print("| choice | value | Δlordosis (deg) | Δflexion (deg) | t_SET (s) | t_sim (s) | L4/5 F_z upright (N) | L4/5 F_z end (N) |")
    print("|---|---|---|---|---|---|---|---|")
    for (label, path, attr, value, _, src), (rc, summary) in zip(cases, results):
        shown = "base" if attr is None else f"{attr}={value}" + (f" ({src})" if src else "")
        print(row(label, shown, summary))
    print("| paper (nl) | | -17.68 | 27.00 | 0.24 | 0.62 | 942 | 1681 |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
