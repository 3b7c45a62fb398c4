#!/usr/bin/env bash
# Wall time of harris-vp per simulated stereo frame in the steady state, and its
# start-up on its own, for both firmware modes and two kinds of input.
#
#   bench/bench_vp.sh [--runs R] [--short S] [--long L] [--perf] [-- extra harris-vp options]
#
# Each case runs harris-vp (whole process, --quiet, pictures saved) for S and for L
# stereo frames, in R rounds that each run every case once (interleaved). The steady state per frame is
# (wall(L) - wall(S)) / (L - S) of one pair of runs, so that loading, bring-up and the
# first capture are counted apart; start-up is wall(S) - S x steady. Each figure is the
# median of the R runs (the fastest beside it); the CPU time (user + system, all threads,
# the PNG writer's and the picture readers' included) beside the wall time. The two modes'
# ratio is the median of the rounds' own ratios, with its quartiles and a 95 % interval of
# the median (from 6 rounds on), which decides the goal (overlap within 10 %) only when the
# interval lies on one side of 1.10. Defaults: R 5, S 2, L 102 (with L 22 a
# round is the difference of a 0.07 s and a 0.2 s run, and the machine's drift moved the
# two modes' ratio from 0.95 to 1.3 a minute apart).
#
# Inputs: Debian's opencv-doc stereo pairs. "repeated" shows left01/right01 at every
# frame; "sequence" cycles through the 13 distinct pairs there are (left01..left14 and
# right01..right14; number 10 does not exist), so each frame is a new picture. Without
# opencv-doc the built-in scene is the only case. Modes: fw.pipeline=sequential (the
# default, Table II's reference) and fw.pipeline=overlap. --perf adds a profile of the
# default case (where linux-perf works). Reads the binary from $BUILD_DIR (./build).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD_DIR:-$here/build}
runs=5 short=2 long=102 perf=0
while [ $# -gt 0 ]; do
  case $1 in
    --runs) runs=$2; shift 2 ;;
    --short) short=$2; shift 2 ;;
    --long) long=$2; shift 2 ;;
    --perf) perf=1; shift ;;
    --) shift; break ;;
    *) echo "bench_vp: unknown option $1 (see the comment at the top of $0)" >&2; exit 2 ;;
  esac
done
for v in "$runs" "$short" "$long"; do
  [[ $v =~ ^[0-9]+$ ]] && [ "$v" -ge 1 ] || { echo "bench_vp: $v is not a whole number >= 1" >&2; exit 2; }
done
[ "$long" -gt "$short" ] || { echo "bench_vp: --long ($long) must exceed --short ($short)" >&2; exit 2; }
vp=$build/bin/harris-vp
[ -x "$vp" ] || { echo "bench_vp: $vp not built (run scripts/setup.sh)" >&2; exit 2; }
data=/usr/share/doc/opencv-doc/examples/data
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export SC_COPYRIGHT_MESSAGE=DISABLE

# The cases: a name and its inputs.
declare -A inputs
names=()
if [ -f "$data/left01.jpg" ] && [ -f "$data/right01.jpg" ]; then
  names+=(repeated)
  inputs[repeated]="--left $data/left01.jpg --right $data/right01.jpg"
  pairs=()
  for n in 01 02 03 04 05 06 07 08 09 10 11 12 13 14; do
    [ -f "$data/left$n.jpg" ] && [ -f "$data/right$n.jpg" ] && pairs+=("$n")
  done
  mkdir -p "$out/seq/left" "$out/seq/right"
  for ((i = 0; i < long; ++i)); do
    n=${pairs[i % ${#pairs[@]}]}
    ln -s "$data/left$n.jpg" "$(printf "%s/seq/left/shot_%03d.jpg" "$out" "$i")"
    ln -s "$data/right$n.jpg" "$(printf "%s/seq/right/shot_%03d.jpg" "$out" "$i")"
  done
  names+=(sequence)
  inputs[sequence]="--left $out/seq/left/shot_%03d.jpg --right $out/seq/right/shot_%03d.jpg"
  echo "inputs: repeated = opencv-doc left01/right01; sequence = the ${#pairs[@]} distinct pairs (${pairs[*]}), cycled"
else
  names+=(scene)
  inputs[scene]=""
  echo "inputs: the built-in scene (install opencv-doc for the picture cases)"
fi

run() {  # "wall cpu": seconds of one whole harris-vp process, wall and CPU (user + system, all threads)
  python3 - "$vp" --quiet --force --out "$out/run" "$@" <<'TIME'
import os, subprocess, sys, time
t = time.perf_counter()
p = subprocess.Popen(sys.argv[1:], stdout=subprocess.DEVNULL)
_, status, ru = os.wait4(p.pid, 0)
wall = time.perf_counter() - t
if os.waitstatus_to_exitcode(status) != 0:
    sys.exit(f"bench_vp: harris-vp {' '.join(sys.argv[2:])} failed")
print(wall, ru.ru_utime + ru.ru_stime)
TIME
}

results=$out/results.txt
: >"$results"
# Interleaved: each round runs every case once, so that the machine's drift (tens of per cent
# within minutes on a shared host) falls on all cases alike and their ratios hold. The modes
# take turns at going first (sequential first in even rounds, overlap in odd ones), so that a
# drift within a round, or whatever the run before leaves in the host's caches, does not
# always fall on the same mode.
for ((r = 0; r < runs; ++r)); do
  order="sequential overlap"
  [ $((r % 2)) = 1 ] && order="overlap sequential"
  for name in "${names[@]}"; do
    for mode in $order; do
      # shellcheck disable=SC2086  # the inputs are words
      ts=$(run --frames "$short" --set fw.pipeline=$mode ${inputs[$name]} "$@")
      # shellcheck disable=SC2086
      tl=$(run --frames "$long" --set fw.pipeline=$mode ${inputs[$name]} "$@")
      echo "$mode $name $ts $tl" >>"$results"
      if [ "$r" = 0 ]; then
        sim=$(python3 -c "import json; s = json.load(open('$out/run/report.json'))['system']; print(f\"{s['fps']:.2f} fps simulated, {s['frames_dropped']} dropped\")")
        echo "$mode $name sim $sim" >>"$results"
      fi
    done
  done
done

python3 "$here/bench/bench_vp_summary.py" "$results" "$short" "$long" "$runs"

if [ "$perf" = 1 ]; then
  if command -v perf >/dev/null 2>&1 && perf stat -e task-clock true >/dev/null 2>&1; then
    # shellcheck disable=SC2086
    perf record -q -o "$out/perf.data" "$vp" --quiet --force --frames "$long" --out "$out/run2" ${inputs[${names[0]}]} "$@" >/dev/null 2>&1 || true
    echo "where the time goes (perf, self time, ${names[0]}, sequential):"
    perf report -i "$out/perf.data" --stdio --no-children --sort dso,symbol 2>/dev/null | grep -E '^ +[0-9]' | sed -E 's/ +-? +-? *$//' | cut -c1-140 | head -15
  else
    echo "(install linux-perf to see where the time goes)"
  fi
fi
