#!/bin/sh
# Where each floor drive puts the clock's window: scenes/window-psi19.toml (Psi = 19,
# N = 400, 50 000 time units, seed 1) under five drives and a few V_b each, then
# `granclock analyze` on every run. Run files go to out/window/, the table to
# out/window/table.txt (state, period, n_1l range, flux of each species from each side).
# Runs already there are kept, so the script can be stopped and started again.
#   nice bench/window-scan.sh [build/granclock]
set -eu
granclock=${1:-./build/granclock}
out=out/window
mkdir -p "$out"

# scan DRIVE AMPLITUDE V_B...
scan() {
    kind=$1
    amplitude=$2
    shift 2
    for vb in "$@"; do
        run="$out/$kind-A$amplitude-vb$vb.h5"
        [ -f "$run" ] && continue
        amplitude_key=""
        [ "$kind" = zero-amplitude ] || amplitude_key="--set drive.amplitude=$amplitude"
        # shellcheck disable=SC2086 # amplitude_key and scene_duration: zero or two words
        "$granclock" run scenes/window-psi19.toml --set drive.kind="$kind" $amplitude_key \
            --set drive.vb="$vb" ${scene_duration:-} --out "$run" >"$run.log" 2>&1
    done
}

scan zero-amplitude 0 0.40 0.45 0.50 0.55 0.60 0.72
scan saw-tooth 1 0.40 0.45 0.50 0.55 0.60 0.72
scan saw-tooth 5 0.40 0.45 0.50 0.55 0.60 0.72
scan sinusoidal 0.1 0.64 0.72 0.78 0.85 0.92 1.00 1.15 1.30 1.45
scan sinusoidal 1 0.64 0.72 0.78 0.85 0.92 1.00 1.15 1.30 1.45

# The OSC period at each window's centre, over 150 000 time units (ten or more periods).
out=out/window/long
mkdir -p "$out"
scene_duration="--set output.duration=150000"
scan zero-amplitude 0 0.50
scan saw-tooth 1 0.50
scan saw-tooth 5 0.475
scan sinusoidal 0.1 0.85
scan sinusoidal 1 0.85
out=out/window

for run in "$out"/*.h5 "$out"/long/*.h5; do
    printf '%s\t' "$(basename "$run" .h5)"
    "$granclock" analyze "$run"
done >"$out/table.txt"
echo "wrote $out/table.txt"
