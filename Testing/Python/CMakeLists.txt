# pvpython tests: the plugin as ParaView users load it.
set(_fibersurfaces_plugin
  "${CMAKE_BINARY_DIR}/lib/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/FiberSurfaces/FiberSurfaces.so")
add_test(NAME Python.PluginLoads
  COMMAND ParaView::pvpython --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginLoads.py" "${_fibersurfaces_plugin}")
set_tests_properties(Python.PluginLoads PROPERTIES
  PASS_REGULAR_EXPRESSION "TestPluginLoads: ok"
  TIMEOUT 120
  LABELS "python")

# The "Fiber Surface" representation: baseline image, defaults, bad input, state round trip.
add_test(NAME Python.FiberSurfaceRepresentation
  COMMAND ParaView::pvpython --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberSurfaceRepresentation.py" "${_fibersurfaces_plugin}"
    "${PROJECT_SOURCE_DIR}/Testing/Baselines/FiberRepresentationRevolution.png"
    "${CMAKE_CURRENT_BINARY_DIR}/FiberSurfaceRepresentation")
set_tests_properties(Python.FiberSurfaceRepresentation PROPERTIES
  PASS_REGULAR_EXPRESSION "TestFiberSurfaceRepresentation: ok"
  TIMEOUT 180
  LABELS "python")

# Bad and awkward input to the representation: messages and what is drawn, case by case.
add_test(NAME Python.FiberSurfaceBadInput
  COMMAND ParaView::pvpython --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberSurfaceBadInput.py" "${_fibersurfaces_plugin}"
    "${CMAKE_CURRENT_BINARY_DIR}/FiberSurfaceBadInput")
set_tests_properties(Python.FiberSurfaceBadInput PROPERTIES
  PASS_REGULAR_EXPRESSION "TestFiberSurfaceBadInput: ok"
  TIMEOUT 300
  LABELS "python")
