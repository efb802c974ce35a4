#!/usr/bin/env bash
# The ctest entry paraview_opens_the_exports: a short run of the CI scene, exported as
# XDMF, opened by ParaView's readers (tests/export/check_paraview.py) under Xvfb.
#   check_paraview.sh GRANCLOCK SOURCE_DIR
set -euo pipefail
granclock=$1
source_dir=$2
scratch=$(mktemp -d "${TMPDIR:-/tmp}/granclock-paraview-XXXXXX")
trap 'rm -rf "$scratch"' EXIT
"$granclock" run "$source_dir/scenes/ci-small.toml" --quiet --out "$scratch/ci.h5" >/dev/null
"$granclock" export "$scratch/ci.h5" --xdmf "$scratch/ci.xdmf" >/dev/null
xvfb-run -a pvpython "$source_dir/tests/export/check_paraview.py" "$scratch/ci.h5" "$scratch/ci.xdmf"
