#!/bin/sh
# The paper's figure runs under every drive: Fig. 2 (a1) to (a4), Psi = 19 at
# V_b = 0.64, 0.72, 0.80 and 0.88, and Fig. 4, Psi = 3 at V_b = 0.60, each from its scene
# in scenes/ with counts only, 150 000 time units (seed 1), then `granclock analyze` on
# every run. Run files go to out/paper-figures/, the table to
# out/paper-figures/table.txt. Runs already there are kept, so the script can be
# stopped and started again.
#   nice bench/paper-figures.sh [build/granclock] [DRIVE...]
# DRIVE is one of the names below (default: all of them). zero-amplitude-vb-over-sqrt2
# runs each scene at V_b / sqrt(2): the paper's V_b read in units of sqrt(2 g r1)
# instead of sqrt(4 g r1).
set -eu
granclock=${1:-./build/granclock}
[ $# -gt 0 ] && shift
out=out/paper-figures
mkdir -p "$out"

# The drive's keys for each name.
drive_keys() {
    case $1 in
    zero-amplitude) echo "--set drive.kind=zero-amplitude" ;;
    saw-tooth-A1) echo "--set drive.kind=saw-tooth --set drive.amplitude=1" ;;
    sinusoidal-A1) echo "--set drive.kind=sinusoidal --set drive.amplitude=1" ;;
    triangle-A1) echo "--set drive.kind=triangle --set drive.amplitude=1" ;;
    triangle-A0.1) echo "--set drive.kind=triangle --set drive.amplitude=0.1" ;;
    triangle-A0) echo "--set drive.kind=triangle --set drive.amplitude=0" ;;
    zero-amplitude-vb-over-sqrt2)
        vb=$(echo "$2" | sed 's/.*-vb//')
        echo "--set drive.kind=zero-amplitude --set drive.vb=$(awk "BEGIN { print $vb / sqrt(2) }")" ;;
    *) echo "paper-figures: unknown drive $1" >&2; exit 2 ;;
    esac
}

# run SCENE DRIVE DURATION FOLDER
run() {
    keys=$(drive_keys "$2" "$1")
    file="$4/$1-$2.h5"
    [ -f "$file" ] && return
    # shellcheck disable=SC2086 # keys: the drive's --set words
    "$granclock" run "scenes/$1.toml" $keys --set output.duration="$3" \
        --set output.count_interval=10 --out "$file" >"$file.log" 2>&1
}

drives=${*:-zero-amplitude saw-tooth-A1 sinusoidal-A1 triangle-A1 triangle-A0.1 triangle-A0 \
    zero-amplitude-vb-over-sqrt2}
for drive in $drives; do
    for scene in fig2a1-vb0.64 fig2a2-vb0.72 fig2a3-vb0.80 fig2a4-vb0.88 fig4-psi3-vb0.60; do
        run "$scene" "$drive" 150000 "$out"
    done
done
# The runs that oscillate too slowly for 15 periods in 150 000, over 300 000.
mkdir -p "$out/long"
if [ $# -eq 0 ]; then
    run fig2a1-vb0.64 triangle-A1 300000 "$out/long"
    run fig2a1-vb0.64 triangle-A0 300000 "$out/long"
    run fig2a2-vb0.72 zero-amplitude-vb-over-sqrt2 300000 "$out/long"
    run fig2a2-vb0.72 sinusoidal-A1 300000 "$out/long"
    run fig2a3-vb0.80 sinusoidal-A1 300000 "$out/long"
fi

for file in "$out"/*.h5 "$out"/long/*.h5; do
    printf '%s\t' "$(basename "$file" .h5)"
    "$granclock" analyze "$file"
done >"$out/table.txt"
# The README's table: a row for each figure, a column for each drive.
pattern='(?P<row>fig[^-]+(-psi3)?-vb[0-9.]+)-(?P<col>.+)\.h5'
columns=zero-amplitude,saw-tooth-A1,sinusoidal-A1,triangle-A1,triangle-A0.1,triangle-A0
columns=$columns,zero-amplitude-vb-over-sqrt2
for dir in "$out" "$out/long"; do
    python3 bench/state-table.py "$granclock" "$pattern" --columns "$columns" "$dir"/*.h5 \
        >"$dir/table.md"
done
echo "wrote $out/table.txt, $out/table.md and $out/long/table.md"
