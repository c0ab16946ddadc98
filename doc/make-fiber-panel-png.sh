#!/usr/bin/env bash
# Regenerates doc/fiber-panel.png: the ParaView client under Xvfb plays the GUI test
# GUI.FiberPolygonPanel's events (the configured XML in the build folder), closes the pipeline
# browser, widens the properties dock so the whole panel shows, scrolls to the panel, and
# the screen is cropped from Xvfb's frame buffer file (-fbdir, XWD format) by doc/xwd2png.py.
# Each pqcompareview prints an ImageError line: one more than the test's, on the view against
# the test's last view baseline (it passes: a failure would open ParaView's message window over
# the view), tells this script that every event before it has been played.
# usage: doc/make-fiber-panel-png.sh [BUILD_DIR]   (default build/)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
work="$(mktemp -d)"
trap 'kill "${pv_pid:-}" "${x_pid:-}" 2>/dev/null || true; rm -rf "$work"' EXIT
test_xml="$build/Testing/GUI/FiberPolygonPanel.xml"
[ -f "$test_xml" ] || { echo "no $test_xml: configure and build first" >&2; exit 1; }
main='pqClientMainWindow'
viewport='pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport'
# QMainWindow applies a separator move on a timer: let it run before the release.
# The test's events up to its open-polyline view (later ones colour the view, widen the dock
# and extract a mesh), without its layout checks: this window is larger than the test's.
sed -n '1,/FiberPolygonPanel-view-open.png/p' "$test_xml" | grep -v '<pqcheck' > "$work/doc.xml"
cat >> "$work/doc.xml" <<XML
  <pqevent object="$main/pipelineBrowserDock/qt_dockwidget_closebutton" command="activate" arguments="" />
  <pqevent object="$main" command="mousePress" arguments="1,1,0,294,700" />
  <pqevent object="$main" command="process_events" arguments="300" />
  <pqevent object="$main" command="mouseMove" arguments="1,1,0,350,700" />
  <pqevent object="$main" command="process_events" arguments="300" />
  <pqevent object="$main" command="mouseRelease" arguments="1,0,0,350,700" />
  <pqevent object="$main" command="process_events" arguments="2000" />
  <pqevent object="$main/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport" command="mouseWheel" arguments="-960,0,0,100,300" />
  <pqevent object="$main" command="process_events" arguments="2000" />
  <pqcompareview object="$viewport" baseline="$root/Testing/Baselines/FiberPolygonPanel-view-open.png" width="400" height="400" />
  <pqevent object="$main" command="process_events" arguments="30000" />
</pqevents>
XML
mkdir -p "$work/fb" "$work/out"
display=":$((90 + RANDOM % 100))"
Xvfb "$display" -screen 0 1280x1024x24 -noreset -fbdir "$work/fb" >/dev/null 2>&1 &
x_pid=$!
sleep 1
DISPLAY="$display" VTK_SMP_BACKEND_IN_USE=STDThread paraview -geometry 1280x1024+0+0 --dr \
  "--plugin-search-paths=$build/lib/paraview-5.11/plugins/FiberSurfaces" --plugins=FiberSurfaces \
  "--script=$root/Testing/GUI/FiberPolygonPanelSetup.py" "--test-script=$work/doc.xml" \
  "--test-directory=$work/out" --exit >"$work/paraview.log" 2>&1 &
pv_pid=$!
compares=$(grep -c '<pqcompareview' "$work/doc.xml")
ready() { [ "$(grep -c 'name="ImageError"' "$work/paraview.log" || true)" -ge "$compares" ]; }
for _ in $(seq 240); do
  ready && break
  sleep 1
done
ready || { echo "ParaView did not get through the events" >&2; tail "$work/paraview.log" >&2; exit 1; }
if grep -q "event FAILED" "$work/paraview.log"; then
  echo "a comparison failed (is the build the one GUI.FiberPolygonPanel passes with?)" >&2
  exit 1
fi
sleep 2
python3 "$root/doc/xwd2png.py" "$work/fb/Xvfb_screen0" "$root/doc/fiber-panel.png" ${FIBER_PANEL_CROP:-0 0 1280 1024}
echo "wrote $root/doc/fiber-panel.png"
