#!/usr/bin/env python3
"""The tables of docs/flux-assumptions.md, from runs that kept height profiles.

For each run: the flux model's assumptions as `granclock assumptions RUN --json` measures
them; the outflow through the hole against each step from the paper's model to pure
measurement; and the state the simulator shows (`granclock analyze`) beside the attractor
of the paper's flux model and of the model with the temperature law fitted to the run
(`granclock model` on the run's scene, with the law as model.* keys).

    bench/assumption-table.py build/granclock out/assumptions/*.h5
"""
import json
import math
import os
import subprocess
import sys


def run_json(granclock, *args):
    out = subprocess.run([granclock, *args], capture_output=True, text=True, check=True).stdout
    return json.loads(out)


def value(estimate):
    return estimate["value"] if estimate["value"] is not None else float("nan")


def law_keys(law):
    keys = []
    for i, species in enumerate(("small", "large")):
        keys += ["--set", f"model.{species}_temperature_scale={law['scale'][i]:.6g}",
                 "--set", f"model.{species}_temperature_exponent={law['exponent'][i]:.6g}"]
    return keys


def model_state(granclock, scene, vb, extra=()):
    # The model's own drive: V_b as the run's, every other key as the run's scene.
    model = run_json(granclock, "model", scene, "--vb", str(vb), "--json", *extra)
    a = model["attractor"]
    state = a["state"] + (" (damped)" if a["damped"] else "")
    if a["period"]:
        state += f", T = {a['period']:.0f}"
    return state


def hopf_vb(granclock, scene):
    """V_b of the paper's model's Hopf point of O, from a scan over the simulated range."""
    scan = run_json(granclock, "model", scene, "--scan", "vb=0.20:1.00:0.02", "--json")
    p = scan["parameters"]
    D, e, h = scan["hopf_D"], p["restitution"], p["hole_bottom"]
    floor_speed = math.sqrt(16 * math.pi * h * (1 - e * e) ** 2 / D)
    return f"{floor_speed / 2:.3f}"


def simulator_state(granclock, run):
    a = run_json(granclock, "analyze", run, "--json")
    if a["state"] != "undetermined" or not a.get("looks_like"):
        return a["state"]
    return f"{a['looks_like']}-like ({a['oscillations']} of 15)"


def label(run):
    return os.path.basename(run).removesuffix(".h5")


def assumption_row(run, report):
    # The compartment holding more large spheres: a clustered run leaves the other without.
    sides = report["compartments"]
    side = max(sides, key=lambda c: value(c["species"]["large"]["whole"]["population"]))
    small, large = side["species"]["small"], side["species"]["large"]
    states = report["states"]
    ratio = sorted(s["mixture"]["value"] / s["model"] for s in states)
    return (f"| {label(run)} | {value(side['equipartition_whole']):.2f} | "
            f"{value(small['barometric']['fitted_temperature']):.1f} / "
            f"{value(small['barometric']['kinetic_temperature']):.1f} | "
            f"{value(large['barometric']['fitted_temperature']):.0f} / "
            f"{value(large['barometric']['kinetic_temperature']):.0f} | "
            f"{value(small['barometric']['hole_share']):.3f} / "
            f"{value(small['barometric']['barometric_hole_share']):.3f} | "
            f"{value(small['hole']['anisotropy']):.2f} / {value(large['hole']['anisotropy']):.2f} | "
            f"{value(small['hole']['kurtosis_xyz'][0]):.2f} / "
            f"{value(large['hole']['kurtosis_xyz'][0]):.2f} | "
            f"{ratio[0]:.3f} to {ratio[-1]:.3f} |")


def outflow_row(run, report):
    cells = " | ".join(f"{r['scale']:.2f}, {r['deviance_per_dof']:.1f}" for r in report["outflow"])
    return f"| {label(run)} | {cells} |"


def state_row(granclock, run, report, scene):
    vb = report["vb"]
    law = report["temperature_law"]
    fitted = ", ".join(f"{law['scale'][i]:.2f} T^{law['exponent'][i]:.2f}" for i in (0, 1))
    return (f"| {label(run)} | {simulator_state(granclock, run)} | "
            f"{model_state(granclock, scene, vb)} | {fitted} | "
            f"{model_state(granclock, scene, vb, law_keys(law))} |")


def main():
    granclock, runs = sys.argv[1], sys.argv[2:]
    scene = "scenes/window-psi19.toml"
    reports = {run: run_json(granclock, "assumptions", run, "--json") for run in runs}
    print("| run | T_small / T_large | small: T from n(z) / kinetic | large: T from n(z) / "
          "kinetic | small in the hole's band: measured / barometric | T_z / T_x in the band, "
          "small / large | kurtosis of v_x, small / large | T mixture / T model |")
    print("|---|---|---|---|---|---|---|---|")
    for run in runs:
        print(assumption_row(run, reports[run]))
    print()
    print("| run | " + " | ".join(r["model"] for r in next(iter(reports.values()))["outflow"]) +
          " |")
    print("|---|---|---|---|---|---|")
    for run in runs:
        print(outflow_row(run, reports[run]))
    print()
    print(f"The paper's model has its Hopf point at V_b = {hopf_vb(granclock, scene)}.")
    print()
    print("| run | simulator | the paper's model | fitted law T_small, T_large | the model with "
          "the fitted law |")
    print("|---|---|---|---|---|")
    for run in runs:
        print(state_row(granclock, run, reports[run], scene))


if __name__ == "__main__":
    main()
