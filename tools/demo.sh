#!/usr/bin/env bash
# make demo: extract the features from the bundled example frames and draw the overlays.
set -euo pipefail
build_dir=${1:-build}
out=out/demo
mkdir -p "$out"
mdock="$build_dir/apps/mdock/mdock"
echo "== mdock features data/examples (overlays in $out/)"
"$mdock" features --overlay "$out" data/examples
echo
echo "== mdock precision (Table 1 of the paper)"
"$mdock" precision
