#!/usr/bin/env bash
# Wall time of harris-vp per simulated stereo frame, default mode, whole process,
# and (where perf works) where the time goes.
#
#   bench/bench_vp.sh [FRAMES] [-- extra harris-vp options]
#
# Default: 20 frames of Debian's opencv-doc pair left01.jpg / right01.jpg when it is
# installed, else of the built-in scene. Reads the binary from $BUILD_DIR (./build).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD_DIR:-$here/build}
frames=${1:-20}
shift || true
[ "${1:-}" = "--" ] && shift
vp=$build/bin/harris-vp
[ -x "$vp" ] || { echo "bench_vp: $vp not built (run scripts/setup.sh)" >&2; exit 2; }
data=/usr/share/doc/opencv-doc/examples/data
inputs=()
if [ -f "$data/left01.jpg" ] && [ -f "$data/right01.jpg" ]; then
  inputs=(--left "$data/left01.jpg" --right "$data/right01.jpg")
  what="opencv-doc left01/right01"
else
  what="built-in scene"
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export SC_COPYRIGHT_MESSAGE=DISABLE
start=$(date +%s.%N)
"$vp" --quiet --frames "$frames" --out "$out/run" "${inputs[@]}" "$@"
end=$(date +%s.%N)
python3 - "$start" "$end" "$frames" "$what" "$out/run/report.json" <<'PY'
import json, sys
start, end, frames, what, report = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3]), sys.argv[4], sys.argv[5]
r = json.load(open(report))
whole = end - start
print(f"harris-vp, {frames} stereo frames of {what}, {r['arch']} BRs at {r['clock_mhz']} MHz")
print(f"  whole process      {whole:8.3f} s  = {1000*whole/frames:8.2f} ms per stereo frame (target <= 18.57)")
print(f"  inside the program {r['wall_seconds']:8.3f} s")
print(f"  simulated          {r['total_ms']:8.3f} ms of processing per stereo frame, {r['total_cycles']:.0f} clocks")
PY
if command -v perf >/dev/null 2>&1 && perf stat -e task-clock true >/dev/null 2>&1; then
  perf record -q -o "$out/perf.data" "$vp" --quiet --frames "$frames" --out "$out/run2" "${inputs[@]}" "$@" >/dev/null 2>&1 || true
  echo "where the time goes (perf, self time):"
  perf report -i "$out/perf.data" --stdio --no-children --sort dso,symbol 2>/dev/null | grep -E '^ +[0-9]' | sed -E 's/ +-? +-? *$//' | cut -c1-140 | head -15
else
  echo "(install linux-perf to see where the time goes)"
fi
