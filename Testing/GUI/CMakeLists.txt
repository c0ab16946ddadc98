# GUI test of the polygon editor panel (issue #5): the real ParaView client plays a QtTesting
# XML script under Xvfb. Only with the panel built and the paraview executable present.
find_program(FIBERSURFACES_PARAVIEW_EXECUTABLE paraview)
if (NOT FIBERSURFACES_PARAVIEW_EXECUTABLE)
  message(STATUS "FiberSurfaces: no paraview executable; GUI.FiberPolygonPanel is not added.")
  return ()
endif ()

set(FIBERSURFACES_BASELINE_DIR "${PROJECT_SOURCE_DIR}/Testing/Baselines")
configure_file(FiberPolygonPanel.xml.in "${CMAKE_CURRENT_BINARY_DIR}/FiberPolygonPanel.xml" @ONLY)
set(_fibersurfaces_gui_output "${CMAKE_BINARY_DIR}/Testing/Temporary/GUI")
file(MAKE_DIRECTORY "${_fibersurfaces_gui_output}")

# --dr: no user settings (the layout, hence the chart's size, is the default one).
# --test-threshold: vtkImageDifference's thresholded error. Played without the drag, the chart
# scores 97 against its baseline and the render view 2164. After Add and the triangle's drag,
# against the images before: chart 103, view 195; after unchecking Closed, against the closed
# triangle: chart 35, view 11. A rerun scores 0.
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
