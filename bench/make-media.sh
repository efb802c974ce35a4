#!/usr/bin/env bash
# Makes every picture and the movie in media/ from its command, as the README and docs
# show them (there they write to out/; here to media/). A picture whose run is missing
# gets its run made first, from the command that made it; the slow ones are named and
# skipped unless asked for.
#   nice bench/make-media.sh [GRANCLOCK] [--slow]
# --slow also runs what takes more than a few minutes: the 150 000-unit Fig. 2 run, the
# 300 000-unit window runs, the Fig. 5 sweep (over an hour) and the accuracy benches.
# The ctest entry media_matches_program checks the quick ones against media/.
set -euo pipefail
granclock=${1:-build/granclock}
slow=false
[ "${2:-}" = --slow ] && slow=true

# Makes RUN with the rest of the arguments (a granclock command) when it is missing.
ensure_run() {
    local run=$1
    shift
    [ -f "$run" ] && return 0
    echo "make-media: making $run" >&2
    "$granclock" "$@" --quiet --out "$run"
}

# Runs a slow command only with --slow, and says what it skipped.
slow() {
    if $slow; then "$@"; else echo "make-media: skipped (--slow): $*" >&2; fi
}

# The sample run: its still at t = 16 000 and its movie come with the run itself.
rm -f out/osc-psi19-vb0.50.h5
"$granclock" run scenes/osc-psi19-vb0.50.toml --quiet --movie media/osc-psi19-vb0.50.mp4 \
    --set stills.folder=media --out out/osc-psi19-vb0.50.h5 --yes
"$granclock" plot out/osc-psi19-vb0.50.h5 --counts media/osc-psi19-vb0.50-counts.png \
    --orbit media/osc-psi19-vb0.50-orbit.png
"$granclock" plot --model scenes/model-psi19.toml --D 142 --flow media/model-fig3-D142.png
ensure_run out/fig1-snapshots-vb0.45.h5 run scenes/fig1-snapshots-vb0.45.toml
"$granclock" render out/fig1-snapshots-vb0.45.h5 --strip 5 --out media/fig1-strip.png
ensure_run out/psi3-vb0.37.h5 run scenes/fig4-psi3-vb0.60.toml --set drive.vb=0.37 \
    --set output.duration=250000 --set output.count_interval=10
"$granclock" plot out/psi3-vb0.37.h5 --counts media/psi3-vb0.37-counts.png
ensure_run out/assumptions/zero-amplitude-vb0.50.h5 run scenes/window-psi19.toml \
    --set output.duration=100000 --set output.profile_interval=10
"$granclock" assumptions out/assumptions/zero-amplitude-vb0.50.h5 \
    --plot media/assumptions-psi19-vb0.50-profiles.png >/dev/null
ensure_run out/window/zero-amplitude-A0-vb0.50.h5 run scenes/window-psi19.toml
"$granclock" flux out/window/zero-amplitude-A0-vb0.50.h5 --plot media/flux-psi19-vb0.50.png \
    >/dev/null

fig2=out/paper-figures/long/fig2a2-vb0.72-zero-amplitude-vb-over-sqrt2.h5
[ -f "$fig2" ] || slow bench/paper-figures.sh "$granclock" zero-amplitude-vb-over-sqrt2
[ -f "$fig2" ] && "$granclock" plot "$fig2" --counts media/fig2a2-vb0.72-over-sqrt2-counts.png \
    --from 100000 --to 160000
triangle=out/window/long/triangle-A1-vb0.64.h5
[ -f "$triangle" ] || slow bench/window-scan.sh
[ -f "$triangle" ] && "$granclock" plot "$triangle" --counts \
    media/window-triangle-A1-vb0.64-counts.png --from 100000 --to 200000
sinusoid=out/window/sinusoidal-A1-vb0.85.h5
[ -f "$sinusoid" ] && "$granclock" plot "$sinusoid" --counts \
    media/window-sinusoidal-A1-vb0.85-counts.png
sweep=out/fig5-coarse/results.h5
[ -f "$sweep" ] || slow "$granclock" sweep scenes/fig5-phase-diagram-coarse.toml --jobs 2
if [ -f "$sweep" ]; then
    for figure in media/fig5-phase-diagram.png media/fig5-phase-diagram.pdf; do
        "$granclock" plot "$sweep" --phase-diagram "$figure"
    done
fi
slow build/bench/accuracy/sim_accuracy scenes/osc-psi19-vb0.50.toml --figures media
slow bench/media-accuracy.sh build
