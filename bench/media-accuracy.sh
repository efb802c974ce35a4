#!/bin/sh
# The renderer's and the encoder's error against their cost, the tables and figures of
# docs/accuracy.md ("The renderer and the encoder"):
#   out/media-accuracy/anti-aliasing.md, media/accuracy-anti-aliasing.png
#       a frame of the default scene at 1..16 samples against a 64-sample reference
#       (render_bench --accuracy)
#   out/media-accuracy/encoders.md, media/accuracy-encoders.png
#       the default scene's live movie re-encoded at each codec, preset and CRF
#       (bench_movie --quality)
# Builds the two benchmarks first; the rest takes about 5 minutes on 2 busy cores.
#   bench/media-accuracy.sh [BUILD_DIR] [FRAMES]
set -eu
build=${1:-build}
frames=${2:-40}
out=out/media-accuracy
mkdir -p "$out"
cmake --build "$build" --target render_bench bench_movie
"$build/bench/render/render_bench" --accuracy "$out/anti-aliasing.md" \
    --figure media/accuracy-anti-aliasing.png
# SVT_LOG=1: SVT-AV1 prints only its errors, not its settings banner at every encoder.
SVT_LOG=1 "$build/bench/video/bench_movie" --quality "$out/encoders.md" \
    media/accuracy-encoders.png "$frames"
cat "$out/anti-aliasing.md" "$out/encoders.md"
