#!/usr/bin/env bash
# make demo: one coordinated docking from a start facing away from the mother (the paper's
# experiment I), with its summary, plots and video under out/demo/; then the vision alone
# on the bundled example frames, and the precision analysis.
set -euo pipefail
build_dir=${1:-build}
out=out/demo
mkdir -p "$out"
mdock="$build_dir/apps/mdock/mdock"
echo "== mdock simulate: coordinated docking, experiment I's start (plots and video in $out/docking/)"
"$mdock" simulate --config config/world.yaml --child=-1.6,0.6,160 --seed 1 \
  --out "$out/docking" --video "$out/docking/docking.mp4"
echo
echo "== mdock features data/examples (overlays in $out/features/)"
"$mdock" features --overlay "$out/features" data/examples
echo
echo "== mdock precision (the default world and its calibration)"
"$mdock" precision --config config/world.yaml --calibration config/calibration.yaml
