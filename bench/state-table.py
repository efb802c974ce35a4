#!/usr/bin/env python3
"""A Markdown table of the states `granclock analyze` gives a set of runs.

Each run file's name gives its row and its column, through a regular expression with the
named groups `row` and `col`; each cell is what `granclock analyze --json` says of that
run, in words: the state, and for an oscillation its period with its standard error and
the full oscillations it was measured over. Rows are sorted by number; columns come in
the order --columns gives (those not named are left out), else in the order of the runs.
So the tables in the README are what the program prints, and are made again by one
command:

    bench/state-table.py build/granclock 'triangle-A(?P<col>[0-9.]+)-vb(?P<row>[0-9.]+)\\.h5' \\
        out/window/triangle-*.h5
"""
import argparse
import json
import os
import re
import subprocess
import sys


def describe(summary, min_periods):
    """One cell: the state in words, as granclock analyze gives it. An oscillation gets
    its period T with its standard error and the full oscillations seen (k of the
    min_periods needed, when too few); an undetermined or wide HOM run the 5th to 95th
    percentiles of the smoothed n_1l."""
    state = summary["state"]
    small = summary["small"]
    period, error = summary["period"], summary["period_error"]
    periods = summary["oscillations"]
    spread = f"{small['low_left']:.2f}..{small['high_left']:.2f}"
    timing = f"T = {period:,.0f}".replace(",", " ")
    if error > 0:
        timing += f" ± {error:,.0f}".replace(",", " ")
    if state in ("OSC", "d-OSC"):
        return f"{state} ({periods}), {timing}"
    if summary["looks_like"]:
        return f"{summary['looks_like']}-like ({periods} of {min_periods}), {timing}"
    if state == "undetermined":
        return f"undetermined ({spread})"
    if state == "HOM" and small["high_left"] - small["low_left"] > 0.15:
        return f"HOM ({spread})"
    return state


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("granclock", help="the granclock executable")
    parser.add_argument("pattern", help="regular expression with groups 'row' and 'col'")
    parser.add_argument("runs", nargs="+", help="run files (.h5)")
    parser.add_argument("--min-periods", type=int, default=15)
    parser.add_argument("--columns", help="the columns to show, in order, comma-separated")
    args = parser.parse_args()
    wanted = args.columns.split(",") if args.columns else None

    cells, rows, cols = {}, set(), []
    for run in args.runs:
        match = re.fullmatch(args.pattern, os.path.basename(run))
        if not match:
            continue
        out = subprocess.run(
            [args.granclock, "analyze", run, "--json", "--min-periods", str(args.min_periods)],
            check=True, capture_output=True, text=True).stdout
        row, col = match["row"], match["col"]
        if wanted and col not in wanted:
            continue
        cells[row, col] = describe(json.loads(out), args.min_periods)
        rows.add(row)
        if col not in cols:
            cols.append(col)
    if not cells:
        sys.exit(f"state-table: no run file matches {args.pattern}")

    def number_or_text(value):
        try:
            return (0, float(value))
        except ValueError:
            return (1, value)

    rows = sorted(rows, key=number_or_text)
    if wanted:
        cols = [c for c in wanted if c in cols]
    print("| | " + " | ".join(cols) + " |")
    print("|---" * (len(cols) + 1) + "|")
    for row in rows:
        print(f"| {row} | " + " | ".join(cells.get((row, c), "") for c in cols) + " |")


if __name__ == "__main__":
    main()
