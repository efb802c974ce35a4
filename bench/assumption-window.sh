#!/usr/bin/env bash
# The runs behind docs/flux-assumptions.md: the Fig. 2 mixture (scenes/window-psi19.toml)
# with height profiles, under the zero-amplitude floor and the triangle floor's limit
# A = 0, at V_b across each one's window; then the table of what each run measured
# against the flux model (bench/assumption-table.py).
#   nice bench/assumption-window.sh [GRANCLOCK] [OUT]     (DURATION=100000 by default)
set -euo pipefail
granclock=${1:-build/granclock}
out=${2:-out/assumptions}
duration=${DURATION:-100000}
mkdir -p "$out"

runs() {
    for vb in 0.40 0.45 0.50 0.55 0.60 0.72; do echo "zero-amplitude $vb"; done
    for vb in 0.56 0.64 0.72 0.80; do echo "triangle $vb --set drive.amplitude=0"; done
}

one_run() {
    local kind=$1 vb=$2
    shift 2
    local file="$out/$kind-vb$vb.h5"
    [ -f "$file" ] && return 0
    "$granclock" run scenes/window-psi19.toml --quiet --out "$file" --set drive.kind="$kind" \
        --set drive.vb="$vb" --set output.duration="$duration" \
        --set output.profile_interval=10 "$@"
}
export -f one_run
export granclock out duration
runs | xargs -P 2 -L 1 bash -c 'one_run "$@"' one_run
bench/assumption-table.py "$granclock" "$out"/zero-amplitude-*.h5 "$out"/triangle-*.h5 |
    tee "$out/table.md"
