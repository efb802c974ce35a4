#!/bin/sh
# Where each floor drive puts the clock's window: scenes/window-psi19.toml (Psi = 19,
# N = 400, 50 000 time units, seed 1) under every drive and a few V_b each, then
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
triangle_vbs="0.50 0.56 0.60 0.64 0.68 0.72 0.76 0.80 0.84 0.88 0.92 1.00"
# shellcheck disable=SC2086 # the list of V_b
for amplitude in 1 0.3 0.1 0; do scan triangle $amplitude $triangle_vbs; done

# The OSC period at each window's centre, over 300 000 time units (15 periods of up to
# 16 000 in the 240 000 analysed).
out=out/window/long
mkdir -p "$out"
scene_duration="--set output.duration=300000"
scan zero-amplitude 0 0.50
scan saw-tooth 1 0.50
scan saw-tooth 5 0.475
scan sinusoidal 0.1 0.85
scan sinusoidal 1 0.85
scan triangle 1 0.60 0.64
scan triangle 0.1 0.64
scan triangle 0 0.64
out=out/window

for run in "$out"/*.h5 "$out"/long/*.h5; do
    printf '%s\t' "$(basename "$run" .h5)"
    "$granclock" analyze "$run"
done >"$out/table.txt"
# The README's tables: one column a drive, as analyze names each run's state.
pattern='(?P<col>[a-z-]+-A[0-9.]+)-vb(?P<row>[0-9.]+)\.h5'
columns=zero-amplitude-A0,saw-tooth-A1,saw-tooth-A5,sinusoidal-A0.1,sinusoidal-A1
columns=$columns,triangle-A1,triangle-A0.3,triangle-A0.1,triangle-A0
for dir in "$out" "$out/long"; do
    python3 bench/state-table.py "$granclock" "$pattern" --columns "$columns" "$dir"/*.h5 \
        >"$dir/table.md"
done
echo "wrote $out/table.txt, $out/table.md and $out/long/table.md"
