#!/usr/bin/env python3
"""The README's table of the measured outflow through the hole against the flux model's.

For each run, from `granclock flux RUN --json`: the model's D, each species' outflow out
of one compartment per unit time, measured and modelled (averaged over both
compartments: the passages, and the model's flux at the populations of each moment, over
the time spent there), the one constant c that best maps the model onto the measured
(and the constants for each species alone), and the deviance per degree of freedom of
that fit.

    bench/flux-table.py build/granclock "zero-amplitude 0.50=out/window/zero-amplitude-A0-vb0.50.h5" ...
"""
import json
import subprocess
import sys


def row(granclock, label, run):
    out = subprocess.run([granclock, "flux", run, "--json"], capture_output=True, text=True,
                         check=True).stdout
    flux = json.loads(out)
    time = sum(b["time"] for b in flux["bins"])
    measured = [sum(b["crossings"][s] for b in flux["bins"]) / time for s in (0, 1)]
    model = [sum(b["model_crossings"][s] for b in flux["bins"]) / time for s in (0, 1)]
    c = flux["scale"]
    return (f"| {label} | {flux['D']:.1f} | {measured[0]:.3f} / {model[0]:.3f} | "
            f"{measured[1]:.4f} / {model[1]:.4f} | {c['common']:.3f} ({c['small']:.3f}, "
            f"{c['large']:.3f}) | {c['deviance_per_dof']:.0f} |")


def main():
    if len(sys.argv) < 3 or any("=" not in a for a in sys.argv[2:]):
        sys.exit(__doc__)
    print("| run | D | small F_1 measured / model | large F_2 measured / model | "
          "c (small alone, large alone) | deviance per dof |")
    print("|---|---|---|---|---|---|")
    for argument in sys.argv[2:]:
        label, run = argument.rsplit("=", 1)  # labels may hold "A = 1"
        print(row(sys.argv[1], label, run))


if __name__ == "__main__":
    main()
