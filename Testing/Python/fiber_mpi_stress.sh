#!/usr/bin/env bash
# Stress script (not part of CI): N consecutive two-rank pvbatch runs of the parallel test,
# each with a time limit, to show that none hangs (a spike representation deadlocked in 5 of
# 10 runs in RedistributeDataForOrderedCompositing). Needs a build and a display:
#   xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" Testing/Python/fiber_mpi_stress.sh [N]
set -u
cd "$(dirname "$0")/../.."
runs="${1:-20}"
plugin="$PWD/build/lib/paraview-5.11/plugins/FiberSurfaces/FiberSurfaces.so"
out="$PWD/build/Testing/Python/FiberSurfaceMPIStress"
mkdir -p "$out"
pvbatch --force-offscreen-rendering Testing/Python/TestFiberSurfaceParallel.py "$plugin" "$out" reference \
  > "$out/reference.log" 2>&1 || { echo "serial reference failed"; exit 1; }
ok=0; hung=0; failed=0
for i in $(seq 1 "$runs"); do
  start=$(date +%s)
  timeout 180 mpirun --allow-run-as-root --oversubscribe -np 2 pvbatch --force-offscreen-rendering \
    Testing/Python/TestFiberSurfaceParallel.py "$plugin" "$out" compare > "$out/run$i.log" 2>&1
  rc=$?
  seconds=$(( $(date +%s) - start ))
  if [ $rc -eq 124 ]; then
    hung=$((hung + 1)); verdict="HUNG"
  elif grep -q "TestFiberSurfaceParallel: ok" "$out/run$i.log"; then
    ok=$((ok + 1)); verdict="ok"
  else
    failed=$((failed + 1)); verdict="FAILED (rc $rc)"
  fi
  echo "run $i: $verdict in ${seconds} s"
done
echo "fiber_mpi_stress: $runs runs, $ok ok, $hung hung, $failed failed"
[ $ok -eq "$runs" ]
