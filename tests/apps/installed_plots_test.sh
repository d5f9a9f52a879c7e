#!/usr/bin/env bash
# An installed mdock (cmake --install) plots with the scripts installed beside it, not with
# those of the source tree it was built from: here the installed plot_run.py is replaced by
# one that fails, and the warning must name it.
# Usage: installed_plots_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build_dir=$1
source_dir=$2
prefix=$(mktemp -d /tmp/mdock_install.XXXXXX)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build_dir" --prefix "$prefix" >/dev/null
script="$prefix/share/mdock/tools/plot_run.py"
[ -f "$script" ] || { echo "FAIL: $script was not installed"; exit 1; }
for s in plot_team.py plot_experiment.py; do
  [ -f "$prefix/share/mdock/tools/$s" ] || { echo "FAIL: $s was not installed"; exit 1; }
done
printf 'import sys\nsys.exit(3)\n' >"$script"
rc=0
"$prefix/bin/mdock" simulate --config "$source_dir/config/world.yaml" --profile ideal \
  --out "$prefix/run" >/dev/null 2>"$prefix/err.txt" || rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: exit $rc (a failed plot must not fail the docking)"; cat "$prefix/err.txt"; exit 1; }
grep -q "warning: plotting failed ($script)" "$prefix/err.txt" ||
  { echo "FAIL: the installed script was not the one run:"; cat "$prefix/err.txt"; exit 1; }
[ -f "$prefix/run/trajectory.csv" ] || { echo "FAIL: no trajectory.csv"; exit 1; }
echo "ok: the installed mdock ran $script"
