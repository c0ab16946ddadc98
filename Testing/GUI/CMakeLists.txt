# GUI test of the polygon editor panel: the real ParaView client plays a QtTesting
# XML script under Xvfb. Only with the panel built and the paraview executable present.
find_program(FIBERSURFACES_PARAVIEW_EXECUTABLE paraview)
if (NOT FIBERSURFACES_PARAVIEW_EXECUTABLE)
  message(STATUS "FiberSurfaces: no paraview executable; GUI.FiberPolygonPanel is not added.")
  return ()
endif ()

set(FIBERSURFACES_BASELINE_DIR "${PROJECT_SOURCE_DIR}/Testing/Baselines")
configure_file(FiberPolygonPanel.xml.in "${CMAKE_CURRENT_BINARY_DIR}/FiberPolygonPanel.xml" @ONLY)
configure_file(FiberHistogramView.xml.in "${CMAKE_CURRENT_BINARY_DIR}/FiberHistogramView.xml" @ONLY)
set(_fibersurfaces_gui_output "${CMAKE_BINARY_DIR}/Testing/Temporary/GUI")
file(MAKE_DIRECTORY "${_fibersurfaces_gui_output}")

# --dr: no user settings (the layout, hence the chart's size, is the default one).
# --test-threshold: vtkImageDifference's thresholded error. The default box the chart shows is
# the representation's (published as FiberDefaultPolygon): the chart of the old panel default
# (the middle 40 % of both ranges) scores 21 against the baseline. Played without the first
# drag, the chart scores 69 against its baseline and the render view 505. A rerun scores 0.
add_test(NAME GUI.FiberPolygonPanel
  COMMAND "${FIBERSURFACES_PARAVIEW_EXECUTABLE}" --dr
    "--plugin-search-paths=${CMAKE_BINARY_DIR}/lib/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/FiberSurfaces"
    --plugins=FiberSurfaces
    "--script=${CMAKE_CURRENT_SOURCE_DIR}/FiberPolygonPanelSetup.py"
    "--test-script=${CMAKE_CURRENT_BINARY_DIR}/FiberPolygonPanel.xml"
    "--test-directory=${_fibersurfaces_gui_output}"
    --test-threshold=5
    --exit)
# ParaView 5.11 exits with 0 after a failed comparison ("The following event FAILED !!! Yet
# will continue"), so the output decides.
set_tests_properties(GUI.FiberPolygonPanel PROPERTIES
  TIMEOUT 120
  ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread"
  FAIL_REGULAR_EXPRESSION "event FAILED;Failed Image Test;ImageNotFound;Success = +false;Segmentation fault"
  PASS_REGULAR_EXPRESSION "Success = +true")

# The Fiber Histogram View beside the render view, linked both ways with the display and the
# properties panel. --test-threshold 2: the view's chart before and after the panel's drag of
# one vertex scores 5.4, after the view's own drag 52, the render view before and after the
# view's drag 176; a rerun scores 0.
add_test(NAME GUI.FiberHistogramView
  COMMAND "${FIBERSURFACES_PARAVIEW_EXECUTABLE}" --dr
    "--plugin-search-paths=${CMAKE_BINARY_DIR}/lib/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/FiberSurfaces"
    --plugins=FiberSurfaces
    "--script=${CMAKE_CURRENT_SOURCE_DIR}/FiberHistogramViewSetup.py"
    "--test-script=${CMAKE_CURRENT_BINARY_DIR}/FiberHistogramView.xml"
    "--test-directory=${_fibersurfaces_gui_output}"
    --test-threshold=2
    --exit)
set_tests_properties(GUI.FiberHistogramView PROPERTIES
  TIMEOUT 120
  ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread"
  FAIL_REGULAR_EXPRESSION "event FAILED;Failed Image Test;ImageNotFound;Success = +false;Segmentation fault"
  PASS_REGULAR_EXPRESSION "Success = +true")

