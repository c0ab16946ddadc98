#!/usr/bin/env bash
# Before/after frame times of two builds of the fiber mapper library, measured in one run
# with their frames interleaved: R rounds, each running FiberRenderBenchmark's frame section
# once against library folder A and once against B (A B A B ...), F timed frames each after
# a warm-up frame. Prints, per data set and mode, the median over the rounds of each side's
# per-round median, and the ratio B / A.
#
#   Testing/Benchmarks/compare_frame_times.sh A_LIBDIR B_LIBDIR [--rounds R] [--frames F] [-- benchmark options]
#
# A library folder is one that holds libFiberSurfacesMapper.so (for this build:
# build/lib/paraview-5.11/plugins/FiberSurfaces); copy a build's bin/ and lib/ aside before a
# change to keep its "before". The benchmark program is this build's; it runs against either
# library through LD_LIBRARY_PATH (its RUNPATH yields to it), so it must only use mapper API
# that both libraries have (it runs with --still-only: interactive frames need the newer
# API). Records go to build/benchmarks/compare-{a,b}.jsonl.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
[ $# -ge 2 ] || { echo "usage: $0 A_LIBDIR B_LIBDIR [--rounds R] [--frames F] [-- benchmark options]" >&2; exit 2; }
a="$(cd "$1" && pwd)"; b="$(cd "$2" && pwd)"; shift 2
rounds=3; frames=3; extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds="$2"; shift ;;
    --frames) frames="$2"; shift ;;
    --) shift; extra=("$@"); break ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
out="$root/build/benchmarks"
mkdir -p "$out"
: > "$out/compare-a.jsonl"; : > "$out/compare-b.jsonl"
for r in $(seq "$rounds"); do
  for side in a b; do
    dir=$a; [ $side = b ] && dir=$b
    echo "== round $r, $side ($dir)"
    LD_LIBRARY_PATH="$dir" VTK_SMP_BACKEND_IN_USE=STDThread xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
      "$root/build/bin/FiberRenderBenchmark" --section frame --still-only --image 400 --frames "$frames" \
      --json "$out/compare-$side-round.jsonl" "${extra[@]}" | grep '^|' | grep -v -- '---' || true
    cat "$out/compare-$side-round.jsonl" >> "$out/compare-$side.jsonl"
  done
done
rm -f "$out/compare-a-round.jsonl" "$out/compare-b-round.jsonl"
/usr/bin/python3 - "$out/compare-a.jsonl" "$out/compare-b.jsonl" <<'PY'
import json, statistics, sys
def load(path):
    runs = {}
    for line in open(path):
        r = json.loads(line)
        mode = "guaranteed" if r["guaranteed"] else "fixed"
        if r.get("interactive"):
            mode += ", interactive"
        key = (r["dataset"], "x".join(map(str, r["dims"])), mode)
        runs.setdefault(key, []).append(r["ms_median"])
        renderer = r["gl_renderer"]
    return runs, renderer
a, ra = load(sys.argv[1]); b, rb = load(sys.argv[2])
print(f"\nrenderer: {ra} / {rb}\n")
print("| data | volume | mode | A ms (median of rounds) | B ms | B / A | rounds |")
print("|---|---|---|---|---|---|---|")
for key in a:
    if key in b:
        ma, mb = statistics.median(a[key]), statistics.median(b[key])
        print(f"| {key[0]} | {key[1]} | {key[2]} | {ma:.1f} | {mb:.1f} | {mb / ma:.3f} | {min(len(a[key]), len(b[key]))} |")
PY
