#!/usr/bin/env bash
# The ctest entry paraview_opens_the_exports: a short run of the CI scene, exported as
# XDMF, opened by ParaView's readers (tests/export/check_paraview.py) under Xvfb.
#   check_paraview.sh GRANCLOCK SOURCE_DIR
set -euo pipefail
granclock=$1
source_dir=$2
scratch=$(mktemp -d "${TMPDIR:-/tmp}/granclock-paraview-XXXXXX")
xvfb_pid=
trap '[ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null; rm -rf "$scratch"' EXIT
"$granclock" run "$source_dir/scenes/ci-small.toml" --quiet --out "$scratch/ci.h5" >/dev/null
"$granclock" export "$scratch/ci.h5" --xdmf "$scratch/ci.xdmf" >/dev/null

# Xvfb picks a free display itself and writes its number once it accepts connections
# (-displayfd): xvfb-run -a guesses a number and does not wait for the server. Even so,
# under the full suite the server was twice gone when pvpython first drew ("bad X server
# connection"), after the readers had passed; so a check is tried up to three times, each
# with a server of its own. A failed assertion fails all three.
check_under_xvfb() {
    rm -f "$scratch/display"
    Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$scratch/display" 2>/dev/null &
    xvfb_pid=$!
    for _ in $(seq 100); do
        [ -s "$scratch/display" ] && break
        kill -0 "$xvfb_pid" 2>/dev/null || return 1
        sleep 0.1
    done
    [ -s "$scratch/display" ] || return 1
    local status=0
    DISPLAY=":$(head -n 1 "$scratch/display")" \
        pvpython "$source_dir/tests/export/check_paraview.py" "$scratch/ci.h5" "$scratch/ci.xdmf" ||
        status=$?
    kill "$xvfb_pid" 2>/dev/null
    wait "$xvfb_pid" 2>/dev/null || true
    xvfb_pid=
    return "$status"
}

for attempt in 1 2 3; do
    check_under_xvfb && exit 0
    echo "check_paraview.sh: attempt $attempt failed" >&2
done
exit 1
