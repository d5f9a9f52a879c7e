#!/usr/bin/env bash
# make embedded: the child's computer built for the boards it is meant for, tested under
# emulation, one table row per target:
#  - aarch64 Linux (g++-aarch64-linux-gnu, NEON kernel): the tests of the core, the
#    configuration (yaml-cpp) and the robots under qemu-aarch64 (the robots' on fixtures the
#    host's simulator wrote: frames, configuration, calibration, a recorded docking), and
#    mdock-detect on a synthetic corpus (mdock synth, every pixel format, the best and the
#    portable kernel) compared with the host's output, byte for byte but the kernel's name;
#  - Cortex-M7 bare metal (arm-none-eabi, newlib-nano, no exceptions or RTTI): the firmware
#    mdock_child_m7.elf under qemu-system-arm -M mps2-an500 -icount shift=0 on the same corpus
#    as raw RGB565 and YUYV frames, streaming, against `mdock features --raw ... --json` on the
#    host (every key but time_us); its link check must refuse two deliberately bad images;
#    flash, RAM and stack from the image and the run; instructions per pixel from SysTick.
# Emulation proves correctness and instruction counts, not cycles or speed on silicon.
set -euo pipefail
cd "$(dirname "$0")/.."
host=${1:-build}
jobs=${JOBS:-$(nproc)}
build=${EMBEDDED_BUILD_DIR:-build-aarch64}
# As the toolchain's emulator: its own C and C++ libraries first, then Debian's arm64 ones.
qemu=(qemu-aarch64 -L /usr/aarch64-linux-gnu
  -E LD_LIBRARY_PATH=/usr/aarch64-linux-gnu/lib:/usr/lib/aarch64-linux-gnu)

# The robot tests' fixtures, from the host's simulator (tests/robot/fixtures.hpp): the
# aarch64 build has no simulator (OpenCV for arm64 conflicts with the host's).
fixtures=$(realpath -m "$build")/robot-fixtures
writer="$host/tests/robot/write_robot_fixtures"
[ -x "$writer" ] || { echo "make embedded: no $writer (the host build's tests)" >&2; exit 1; }
"$writer" "$fixtures"
cmake -S . -B "$build" -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/aarch64-linux-gnu.cmake \
  -DCMAKE_BUILD_TYPE=Release -DMDOCK_BUILD_TOOLS=OFF -DMDOCK_BUILD_ROBOT=OFF \
  -DMDOCK_BUILD_CONFIG=ON -DMDOCK_ROBOT_TEST_FIXTURES="$fixtures" \
  -DMDOCK_BUILD_BENCH=OFF -DMDOCK_GTEST_FROM_SOURCE=/usr/src/googletest >/dev/null
cmake --build "$build" -j "$jobs"

# 1. The tests of the core, the configuration and the robots under qemu.
log="$build/embedded-ctest.log"
status=0
(cd "$build" && ctest --output-on-failure -j "$jobs") >"$log" 2>&1 || status=$?
summary=$(grep -E "tests passed, [0-9]+ tests failed out of [0-9]+" "$log" | tail -1)
failed=$(sed -E 's/.* ([0-9]+) tests failed out of ([0-9]+).*/\1/' <<<"$summary")
total=$(sed -E 's/.* ([0-9]+) tests failed out of ([0-9]+).*/\2/' <<<"$summary")
# Each part's share of them (the tests of tests/config and tests/robot; the core's the rest).
count() { (cd "$build/tests/$1" && ctest -N) | sed -nE 's/^Total Tests: ([0-9]+)$/\1/p'; }
config_tests=$(count config)
robot_tests=$(count robot)
[ "$config_tests" -gt 0 ] && [ "$robot_tests" -gt 0 ] ||
  { echo "make embedded: no config or robot tests in $build" >&2; exit 1; }

# 2. The same detections as the host's, frame by frame.
corpus="$build/corpus"
rm -rf "$corpus"
# The accuracy test's corpus (tests/synth/detector_accuracy_test.cpp), losslessly.
"$host/apps/mdock/mdock" synth --out "$corpus" --positives 320 --negatives 40 --decoys 60 \
  --max-border-tilt 20 --seed 2024 --format ppm >/dev/null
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


# 3. The Cortex-M7 firmware.
m7=${EMBEDDED_M7_BUILD_DIR:-build-m7}
cmake -S . -B "$m7" -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-none-eabi-cortex-m7.cmake \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$m7" -j "$jobs" | grep -E "firmware_link_check" || true
elf="$PWD/$m7/firmware/m7/mdock_child_m7.elf"
[ -f "$elf" ] || { echo "make embedded: the firmware did not build" >&2; exit 1; }
# The link check on two deliberately bad images: each must be refused.
cmake --build "$m7" -j "$jobs" --target link_check_bad_heap link_check_bad_throw >/dev/null
refused=0
python3 tools/firmware_link_check.py "$m7/firmware/m7/link_check_bad_heap.elf" --root ProcessRow \
  2>/dev/null || refused=$((refused + 1))
python3 tools/firmware_link_check.py "$m7/firmware/m7/link_check_bad_throw.elf" 2>/dev/null ||
  refused=$((refused + 1))
qemu_m7=(qemu-system-arm -M mps2-an500 -nographic -monitor none -serial none
  -semihosting-config enable=on,target=native -icount shift=0 -kernel "$elf")
m7_equal=0
m7_close=0
m7_compared=0
m7_mismatch=""
vga_instructions=0
vga_detector=0
qvga_detector=0
vga_pixels=0
stack_bytes=0
heap_bytes=0
for format in rgb565 yuyv; do
  raw="$corpus/raw_$format"
  mkdir -p "$raw"
  "$host/apps/detect/mdock-detect" --as "$format" --save-raw "$raw" "${frames[@]}" >/dev/null
  # The corpus has three frame sizes; one run of each (the firmware's --raw is one size).
  for size in $(cd "$raw" && for f in *.raw; do stat -c %s "$f"; done | sort -u); do
    case $size in 614400) wh=640x480 ;; 153600) wh=320x240 ;; 960000) wh=800x600 ;; *) continue ;; esac
    names=$(cd "$raw" && for f in *.raw; do
      if [ "$(stat -c %s "$f")" = "$size" ]; then echo "$f"; fi
    done | paste -sd ' ')
    (cd "$raw" && "$OLDPWD/$host/apps/mdock/mdock" features --config "$OLDPWD/config/child-m7.yaml" \
      --raw "$format:$wh" $names --json) \
      >"$raw/host_$wh.jsonl"
    (cd "$raw" && "${qemu_m7[@]}" -append "--raw $format:$wh $names --json") \
      2>"$raw/m7_$wh.err" >"$raw/m7_$wh.jsonl" || {
      cat "$raw/m7_$wh.err" >&2
      echo "make embedded: the firmware failed on $format:$wh" >&2
      exit 1
    }
    # Every key but time_us (each machine's own); kh_corrected goes through atan and tan,
    # where newlib's libm and glibc's may differ in the last bit.
    result=$(python3 tools/compare_jsonl.py "$raw/host_$wh.jsonl" "$raw/m7_$wh.jsonl" \
      --ignore time_us --close kh_corrected=1e-12) || m7_mismatch+=" $format:$wh"
    read -r e c d t < <(sed -E 's/equal=([0-9]+) close=([0-9]+) differ=([0-9]+) of ([0-9]+).*/\1 \2 \3 \4/' <<<"$result")
    m7_equal=$((m7_equal + e))
    m7_close=$((m7_close + c))
    m7_compared=$((m7_compared + t))
    [ "$d" -eq 0 ] || echo "$result" >&2
    summary=$(grep "summary" "$raw/m7_$wh.err")
    value() { sed -E "s/.* $1=([0-9]+).*/\1/" <<<"$summary"; }
    [ "$(value stack_bytes)" -gt "$stack_bytes" ] && stack_bytes=$(value stack_bytes)
    [ "$(value heap_bytes)" -gt "$heap_bytes" ] && heap_bytes=$(value heap_bytes)
    if [ "$format:$wh" = "rgb565:640x480" ]; then
      vga_instructions=$(value instructions)
      vga_pixels=$(value pixels)
      vga_detector=$(value detector_bytes)
    fi
    [ "$format:$wh" = "rgb565:320x240" ] && qvga_detector=$(value detector_bytes)
  done
  [ "$format" = rgb565 ] || rm -f "$raw"/*.raw  # a quarter of a GB; RGB565's serve below
done
# The child's whole computer: the VGA RGB565 frames, 15 a second, through the child robot
# (task machine, control laws) fed the streaming detector's detections, against
# mdock-detect --child on the host (whole frames): the same states and transitions at the
# same frames, wheel commands within 1e-9.
raw="$corpus/raw_rgb565"
names=$(cd "$raw" && for f in *.raw; do
  if [ "$(stat -c %s "$f")" = 614400 ]; then echo "$f"; fi
done | paste -sd ' ')
(cd "$raw" && "$OLDPWD/$host/apps/detect/mdock-detect" --child --raw rgb565:640x480 $names) \
  >"$raw/host_child.jsonl"
(cd "$raw" && "${qemu_m7[@]}" -append "--raw rgb565:640x480 $names --child") \
  >"$raw/m7_child.jsonl" 2>"$raw/m7_child.err" || { cat "$raw/m7_child.err" >&2; exit 1; }
child_result=$(python3 tools/compare_jsonl.py "$raw/host_child.jsonl" "$raw/m7_child.jsonl" \
  --close v_mps=1e-9 --close omega_radps=1e-9) || m7_mismatch+=" --child"
read -r ce cc cd ct < <(sed -E 's/equal=([0-9]+) close=([0-9]+) differ=([0-9]+) of ([0-9]+).*/\1 \2 \3 \4/' <<<"$child_result")
[ "$cd" -eq 0 ] || echo "$child_result" >&2
transitions=$(grep -vc '"transition":""' "$raw/host_child.jsonl" || true)

# A recorded docking (mdock simulate --record-frames: the child's frames, inputs, outputs
# and configuration) replayed through the firmware's child robot: the same states and
# transitions at the same steps, wheel commands within 1e-9.
# The child runs the board's detector (config/child-m7.yaml's: what the streaming detector
# runs), in the default world.
replay_out="$corpus/docking"
rm -rf "$replay_out"
mkdir -p "$replay_out"
cp config/calibration.yaml "$replay_out/"
{ cat config/world.yaml; sed -n '/^detector:/,$p' config/child-m7.yaml; } >"$replay_out/world.yaml"
"$host/apps/mdock/mdock" simulate --config "$replay_out/world.yaml" --out "$replay_out" \
  --record-frames --seed 3 >/dev/null
(cd "$replay_out" && "${qemu_m7[@]}" -append "--replay replay") >"$replay_out/m7_outputs.txt" \
  2>"$replay_out/m7.err" || { cat "$replay_out/m7.err" >&2; exit 1; }
replay_result=$(python3 tools/compare_replay.py "$replay_out/replay/outputs.txt" \
  "$replay_out/m7_outputs.txt") || m7_mismatch+=" --replay"
read -r r_steps r_transitions r_same < <(sed -E 's/steps=([0-9]+) transitions=([0-9]+) same=([0-9]+).*/\1 \2 \3/' <<<"$replay_result")
grep -q "steps=$r_same " <<<"$replay_result" || echo "$replay_result" >&2
rm -rf "$replay_out/replay/frames"  # 250 MB of raw frames

# Bad input to the firmware: one line on stderr and exit code 2 from qemu, each.
bad_ok=0
bad_dir="$corpus/bad"
mkdir -p "$bad_dir"
head -c 1000 "$corpus/raw_rgb565/frame_0000.raw" >"$bad_dir/short.raw"
cp "$corpus/raw_rgb565/frame_0000.raw" "$bad_dir/vga.raw"
for args in "--raw rgb565:640x480 missing.raw" "--raw rgb565:640x480 short.raw" \
  "--raw rgb565:320x240 vga.raw" "--raw rgb566:640x480 vga.raw" "--raw rgb565:640x480" \
  "--replay missing"; do
  rc=0
  (cd "$bad_dir" && "${qemu_m7[@]}" -append "$args") >/dev/null 2>"$bad_dir/err" || rc=$?
  if [ "$rc" -eq 2 ] && [ "$(wc -l <"$bad_dir/err")" -eq 1 ]; then
    bad_ok=$((bad_ok + 1))
  else
    echo "make embedded: firmware given '$args': exit $rc, stderr:" >&2
    cat "$bad_dir/err" >&2
  fi
done

sizes=$(arm-none-eabi-size -A "$elf")
section() { awk -v s="$1" '$1 == s {print $2 + 0}' <<<"$sizes"; }
flash=$(($(section .text) + $(section .ARM.exidx) + $(section .data)))
static_ram=$(($(section .data) + $(section .bss)))
static_stack=$(python3 tools/stack_budget.py "$elf" --ci-dir "$m7" --root FirmwareMain \
  --interrupt SysTickHandler 2>/dev/null | sed -E 's/.*worst_stack_bytes=([0-9]+).*/\1/')
# The detector's own worst stack (its per-frame functions, with an interrupt on top).
detector_stack=$(python3 tools/stack_budget.py "$elf" --ci-dir "$m7" \
  --root mdock::vision::StreamingDetector::CommitRow --root mdock::vision::StreamingDetector::EndFrame \
  --interrupt SysTickHandler 2>/dev/null | sed -E 's/.*worst_stack_bytes=([0-9]+).*/\1/' | sort -n | tail -1)
ipp=$(awk -v i="$vga_instructions" -v p="$vga_pixels" 'BEGIN {printf "%.1f", p ? i / p : 0}')

printf '\n%-26s %-24s %-24s %-18s %s\n' "target" "tests core+config+robot" \
  "detections = host's" "core .text (B)" "kernels tested bit for bit"
printf '%-26s %-24s %-24s %-18s %s\n' "aarch64 Linux (qemu-user)" "$((total - failed))/$total" \
  "$equal/$compared ($found found)" "$text" "$kernels"
printf '(tests: the core %d, the configuration %d, the robots %d on the host simulator'"'"'s\n' \
  "$((total - config_tests - robot_tests))" "$config_tests" "$robot_tests"
printf ' frames, configuration, calibration and recorded docking; detections: %d frames x 4\n' \
  "${#frames[@]}"
printf ' formats x best and portable kernel; the host: %s)\n' \
  "$("$host/apps/detect/mdock-detect" "${frames[0]}" | sed -E 's/.*"simd":"([a-z0-9]*)".*/\1/')"
printf '\n%-28s %-12s %-10s %-15s %-14s %-15s %-10s %-10s %-13s %-13s %-16s %s\n' "target" \
  "link checks" "bad input" "frames = host" "child = host" "replay = host" "flash (B)" \
  "static RAM" "detector VGA" "detector QVGA" "stack (B)" "instructions/pixel"
printf '%-28s %-12s %-10s %-15s %-14s %-15s %-10s %-10s %-13s %-13s %-16s %s\n' "Cortex-M7 (qemu mps2-an500)" \
  "$refused/2 bad" "$bad_ok/6" "$((m7_equal + m7_close))/$m7_compared" "$((ce + cc))/$ct ($transitions tr)" \
  "$r_same/$r_steps ($r_transitions tr)" \
  "$flash" "$static_ram" \
  "$((vga_detector + detector_stack))" "$((qvga_detector + detector_stack))" \
  "$stack_bytes ($static_stack)" "$ipp (VGA RGB565)"
printf '(the firmware streams each frame row by row, no frame buffer, RGB565 and YUYV at every frame\n'
printf ' size of the corpus, against mdock features --config config/child-m7.yaml --raw on the host,\n'
printf ' every key but time_us; %d of them kh_corrected within 1e-12 (newlib and glibc libm). Child:\n' "$m7_close"
printf ' the VGA frames as a 15 Hz sequence through the child robot, against mdock-detect --child:\n'
printf ' states and transitions (tr) equal at every frame, wheel commands within 1e-9. Replay: a\n'
printf ' docking recorded by mdock simulate --record-frames --seed 3 (the board detector of\n'
printf ' config/child-m7.yaml), replayed through the child\n'
printf ' robot on the board (frames streamed), against the recording, as for child. Link\n'
printf ' checks: deliberately bad images refused. Static RAM: .data + .bss of the firmware (its\n'
printf ' command-line buffer included). Detector: its state and row band + its worst stack (%d B,\n' "$detector_stack"
printf ' static). Stack: the whole firmware'"'"'s, painted high-water mark (static worst path). Flash:\n'
printf ' the whole child (detector, task machine, control laws). Instructions: SysTick ticks x 40\n'
printf ' under -icount shift=0 around the detector, over the corpus'"'"'s VGA RGB565 frames;\n'
printf ' not cycles on silicon)\n'

rm -rf "$corpus"/raw_* "$bad_dir"  # the raw copies of the corpus

if [ "$status" -ne 0 ]; then
  grep -E "^\s+[0-9]+ - .*\(Failed\)" "$log" || true
  echo "make embedded: aarch64 tests failed (log: $log)" >&2
  exit 1
fi
if [ -n "$mismatch" ]; then
  echo "make embedded: aarch64 detections differ from the host's for:$mismatch" >&2
  exit 1
fi
if [ "$refused" -ne 2 ]; then
  echo "make embedded: the firmware link check accepted a deliberately bad image" >&2
  exit 1
fi
if [ "$bad_ok" -ne 6 ]; then
  echo "make embedded: the firmware did not refuse bad input with one line and exit 2" >&2
  exit 1
fi
if [ -n "$m7_mismatch" ]; then
  echo "make embedded: the firmware's detections differ from the host's for:$m7_mismatch" >&2
  exit 1
fi
