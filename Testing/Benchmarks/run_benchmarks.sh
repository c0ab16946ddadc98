#!/usr/bin/env bash
# Runs the renderer benchmark and draws its plots (BENCHMARKS.md, "Renderer").
#
#   Testing/Benchmarks/run_benchmarks.sh [--quick|--full] [--out DIR] [-- extra benchmark options]
#
# Builds build/ if needed (configure + FiberRenderBenchmark only), runs FiberRenderBenchmark
# under Xvfb with the STDThread SMP backend, keeps its markdown tables (DIR/render-MODE.md)
# and JSON lines (DIR/render-MODE.jsonl), and draws the PNG plots into DIR/plots-MODE/ with
# /usr/bin/python3 (python3-matplotlib). DIR defaults to build/benchmarks.
# --quick takes well under 5 minutes on the 2-core reference machine; --full (the default)
# about an hour.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
mode=full
out="$root/build/benchmarks"
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) mode=quick ;;
    --full) mode=full ;;
    --out) out="$2"; shift ;;
    --) shift; extra=("$@"); break ;;
    *) echo "usage: $0 [--quick|--full] [--out DIR] [-- benchmark options]" >&2; exit 2 ;;
  esac
  shift
done

if [ ! -f "$root/build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3
fi
cmake --build "$root/build" -j2 --target FiberRenderBenchmark

mkdir -p "$out"
args=(--json "$out/render-$mode.jsonl")
[ "$mode" = quick ] && args+=(--quick)
echo "== FiberRenderBenchmark ${args[*]} ${extra[*]:-} (tables: $out/render-$mode.md)"
VTK_SMP_BACKEND_IN_USE=STDThread xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
  "$root/build/bin/FiberRenderBenchmark" "${args[@]}" "${extra[@]}" | tee "$out/render-$mode.md"
/usr/bin/python3 "$root/Testing/Benchmarks/check_benchmark_json.py" "$out/render-$mode.jsonl" || \
  echo "(incomplete records: a run restricted with --section/--dataset lacks some methods)"
/usr/bin/python3 "$root/Testing/Benchmarks/fiber_benchmark_plots.py" "$out/render-$mode.jsonl" "$out/plots-$mode"
