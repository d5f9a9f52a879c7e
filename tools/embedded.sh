#!/usr/bin/env bash
# make embedded: the child's computer built for the boards it is meant for, tested under
# emulation. Today: aarch64 Linux (g++-aarch64-linux-gnu, NEON kernel): the core's tests
# under qemu-aarch64, and mdock-detect on a synthetic corpus (mdock synth, every pixel
# format, the best and the portable kernel) compared with the host's output, byte for byte
# but the kernel's name. Prints one table row per target. Emulation proves correctness,
# not speed: no timing is reported from it.
set -euo pipefail
cd "$(dirname "$0")/.."
host=${1:-build}
jobs=${JOBS:-$(nproc)}
build=${EMBEDDED_BUILD_DIR:-build-aarch64}
qemu=(qemu-aarch64 -L /usr/aarch64-linux-gnu)

cmake -S . -B "$build" -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/aarch64-linux-gnu.cmake \
  -DCMAKE_BUILD_TYPE=Release -DMDOCK_BUILD_TOOLS=OFF -DMDOCK_BUILD_ROBOT=OFF \
  -DMDOCK_BUILD_BENCH=OFF -DMDOCK_GTEST_FROM_SOURCE=/usr/src/googletest >/dev/null
cmake --build "$build" -j "$jobs"

# 1. The core's tests under qemu.
log="$build/embedded-ctest.log"
status=0
(cd "$build" && ctest --output-on-failure -j "$jobs") >"$log" 2>&1 || status=$?
summary=$(grep -E "tests passed, [0-9]+ tests failed out of [0-9]+" "$log" | tail -1)
failed=$(sed -E 's/.* ([0-9]+) tests failed out of ([0-9]+).*/\1/' <<<"$summary")
total=$(sed -E 's/.* ([0-9]+) tests failed out of ([0-9]+).*/\2/' <<<"$summary")

# 2. The same detections as the host's, frame by frame.
corpus="$build/corpus"
rm -rf "$corpus"
"$host/apps/mdock/mdock" synth --out "$corpus" --positives 60 --negatives 10 --decoys 10 \
  --seed 12 --format ppm >/dev/null
frames=("$corpus"/*.ppm)
equal=0
compared=0
mismatch=""
strip() { sed 's/"simd":"[a-z0-9]*",//'; }  # the kernel's name differs, nothing else may
for format in rgb888 bgr888 rgb565 yuyv; do
  for kernel in "" --portable; do
    "$host/apps/detect/mdock-detect" --as "$format" $kernel "${frames[@]}" | strip >"$corpus/host.jsonl"
    "${qemu[@]}" "$build/apps/detect/mdock-detect" --as "$format" $kernel "${frames[@]}" |
      strip >"$corpus/target.jsonl"
    same=$(paste -d '\n' "$corpus/host.jsonl" "$corpus/target.jsonl" |
      awk 'NR % 2 == 1 {a = $0} NR % 2 == 0 && a == $0 {n++} END {print n + 0}')
    equal=$((equal + same))
    compared=$((compared + ${#frames[@]}))
    [ "$same" -eq "${#frames[@]}" ] || mismatch+=" $format${kernel:+ portable}"
  done
done
found=$("$host/apps/detect/mdock-detect" "${frames[@]}" | grep -c '"found":true' || true)

text=$(aarch64-linux-gnu-size -A "$build/src/libmdock_core.a" |
  awk '$1 == ".text" {s += $2} END {print s + 0}')
kernels=$(cd "$build" && "${qemu[@]}" tests/vision/mask_classify_test \
  --gtest_filter='MaskClassify.ThisMachineHasKernels' 2>/dev/null |
  sed -n 's/^testing kernel //p' | paste -sd, -)

printf '\n%-26s %-13s %-24s %-18s %s\n' "target" "tests passed" "detections = host's" \
  "core .text (B)" "kernels tested bit for bit"
printf '%-26s %-13s %-24s %-18s %s\n' "aarch64 Linux (qemu-user)" "$((total - failed))/$total" \
  "$equal/$compared ($found found)" "$text" "$kernels"
printf '(%d frames x 4 formats x best and portable kernel; the host: %s)\n' "${#frames[@]}" \
  "$("$host/apps/detect/mdock-detect" "${frames[0]}" | sed -E 's/.*"simd":"([a-z0-9]*)".*/\1/')"
if [ "$status" -ne 0 ]; then
  grep -E "^\s+[0-9]+ - .*\(Failed\)" "$log" || true
  echo "make embedded: aarch64 tests failed (log: $log)" >&2
  exit 1
fi
if [ -n "$mismatch" ]; then
  echo "make embedded: aarch64 detections differ from the host's for:$mismatch" >&2
  exit 1
fi
