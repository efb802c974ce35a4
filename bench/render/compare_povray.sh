#!/usr/bin/env bash
# The 3840x2160 anti-aliased still of 400 spheres by granclock's renderer and by
# POV-Ray (Debian's povray, not needed otherwise), timed side by side.
# Usage: bench/render/compare_povray.sh BUILD_DIR OUT_DIR
set -euo pipefail
build=${1:-build}
out=${2:-media/bench}
mkdir -p "$out"
"$build/bench/render/render_bench" --still "$out/still_osmesa.png" --pov "$out/still.pov"
start=$(date +%s.%N)
povray +I"$out/still.pov" +O"$out/still_povray.png" +W3840 +H2160 +A0.3 +R3 +FN -D -V \
  >/dev/null 2>"$out/povray.log"
end=$(date +%s.%N)
awk -v s="$start" -v e="$end" 'BEGIN { printf "povray_3840x2160_antialias0.3_n400_seconds: %.3f\n", e - s }'
