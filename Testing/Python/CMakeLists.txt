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

# Colour and depth describe the same pixels in a ParaView view, still and interactive renders,
# and the orientation-axes renderer's cleared block (the reported colour without depth).
add_test(NAME Python.FiberSurfaceDepthCoverage
  COMMAND ParaView::pvpython --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberSurfaceDepthCoverage.py" "${_fibersurfaces_plugin}")
set_tests_properties(Python.FiberSurfaceDepthCoverage PROPERTIES
  PASS_REGULAR_EXPRESSION "TestFiberSurfaceDepthCoverage: ok"
  TIMEOUT 300
  LABELS "python")

# Properties hold what is drawn: the arrays chosen with nothing chosen (representation and
# histogram filter alike), no placeholder names before the first update, the same array twice,
# and the one default polygon (published, returned by the helper, drawn).
add_test(NAME Python.FiberSurfaceDefaults
  COMMAND ParaView::pvpython --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberSurfaceDefaults.py" "${_fibersurfaces_plugin}"
    "${CMAKE_CURRENT_BINARY_DIR}/FiberSurfaceDefaults")
set_tests_properties(Python.FiberSurfaceDefaults PROPERTIES
  PASS_REGULAR_EXPRESSION "TestFiberSurfaceDefaults: ok"
  TIMEOUT 180
  LABELS "python")

# Progress with a text for each pass over the data while a volume is set up (first frame,
# B-spline switch), as ParaView's progress bar receives it; both backends.
foreach (_backend IN ITEMS GPU CPU)
  add_test(NAME Python.${_backend}.FiberSurfaceProgress
    COMMAND ParaView::pvpython --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberSurfaceProgress.py" "${_fibersurfaces_plugin}")
  set_tests_properties(Python.${_backend}.FiberSurfaceProgress PROPERTIES
    PASS_REGULAR_EXPRESSION "TestFiberSurfaceProgress: ok"
    ENVIRONMENT "FIBERSURFACES_TEST_BACKEND=${_backend}"
    TIMEOUT 180
    LABELS "python")
endforeach ()

# The helpers that make polygons from the joint histogram and save it with the editor's chart.
add_test(NAME Python.FiberSurfaceHelpers
  COMMAND ParaView::pvpython --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberSurfaceHelpers.py" "${_fibersurfaces_plugin}"
    "${PROJECT_SOURCE_DIR}/Testing/Baselines/FiberSaveHistogram.png"
    "${CMAKE_CURRENT_BINARY_DIR}/FiberSurfaceHelpers")
set_tests_properties(Python.FiberSurfaceHelpers PROPERTIES
  PASS_REGULAR_EXPRESSION "TestFiberSurfaceHelpers: ok"
  TIMEOUT 180
  LABELS "python")

# ParaView's display controls: Opacity scales the polygons' alpha, Color By a point array
# colours the surfaces through the display's lookup table, Solid Color returns; both backends.
add_test(NAME Python.FiberSurfaceDisplay
  COMMAND ParaView::pvpython --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberSurfaceDisplay.py" "${_fibersurfaces_plugin}"
    "${CMAKE_CURRENT_BINARY_DIR}/FiberSurfaceDisplay")
set_tests_properties(Python.FiberSurfaceDisplay PROPERTIES
  PASS_REGULAR_EXPRESSION "TestFiberSurfaceDisplay: ok"
  TIMEOUT 240
  LABELS "python")

# Composite inputs: multiblock and partitioned data of image blocks drawn block by block, global
# ranges and default polygon, skipped blocks named once, the filters over blocks.
add_test(NAME Python.FiberSurfaceComposite
  COMMAND ParaView::pvpython --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberSurfaceComposite.py" "${_fibersurfaces_plugin}"
    "${CMAKE_CURRENT_BINARY_DIR}/FiberSurfaceComposite")
set_tests_properties(Python.FiberSurfaceComposite PROPERTIES
  PASS_REGULAR_EXPRESSION "TestFiberSurfaceComposite: ok"
  TIMEOUT 240
  LABELS "python")

# Blocks of one volume (Extract Subset pieces sharing planes, 2 to 4 along each axis, and the
# Isabel pair of ../shared/data when it is there) draw exactly what the whole volume draws.
add_test(NAME Python.FiberSurfaceBlocks
  COMMAND ParaView::pvpython --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberSurfaceBlocks.py" "${_fibersurfaces_plugin}"
    "${CMAKE_CURRENT_BINARY_DIR}/FiberSurfaceBlocks" "${PROJECT_SOURCE_DIR}/../shared/data")
set_tests_properties(Python.FiberSurfaceBlocks PROPERTIES
  PASS_REGULAR_EXPRESSION "TestFiberSurfaceBlocks: ok"
  TIMEOUT 300
  LABELS "python")

# The view's FXAA reaches opaque fiber surfaces as it reaches a stock Surface, on both backends.
add_test(NAME Python.FiberSurfaceFXAA
  COMMAND ParaView::pvpython --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberSurfaceFXAA.py" "${_fibersurfaces_plugin}"
    "${CMAKE_CURRENT_BINARY_DIR}/FiberSurfaceFXAA")
set_tests_properties(Python.FiberSurfaceFXAA PROPERTIES
  PASS_REGULAR_EXPRESSION "TestFiberSurfaceFXAA: ok"
  TIMEOUT 240
  LABELS "python")

# The Fiber Range Distance filter: Contour and Threshold of its arrays give the fiber surface
# and the region inside.
add_test(NAME Python.FiberRangeDistance
  COMMAND ParaView::pvpython --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberRangeDistance.py" "${_fibersurfaces_plugin}"
    "${CMAKE_CURRENT_BINARY_DIR}/FiberRangeDistance")
set_tests_properties(Python.FiberRangeDistance PROPERTIES
  PASS_REGULAR_EXPRESSION "TestFiberRangeDistance: ok"
  TIMEOUT 240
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

# pvbatch on 2 and 3 MPI ranks against one process (the serial images are the fixture): no
# seams at the piece borders (the issue 21 scenes, and the Isabel pair of ../shared/data when
# it is there), the default polygon from the whole dataset's histogram. And client-server:
# the test starts pvserver on a free localhost port and connects to it. Both on each backend
# of the mapper (FiberBackend, from FIBERSURFACES_TEST_BACKEND).
find_program(FIBERSURFACES_MPIEXEC NAMES mpiexec mpirun)
# The filters on 2 ranks against one process: the same mesh and measures.
set(_fibersurfaces_filters_parallel_dir "${CMAKE_CURRENT_BINARY_DIR}/FiberFiltersParallel")
add_test(NAME Python.FiberFiltersParallelSerialReference
  COMMAND ParaView::pvbatch --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberFiltersParallel.py" "${_fibersurfaces_plugin}"
    "${_fibersurfaces_filters_parallel_dir}" reference)
set_tests_properties(Python.FiberFiltersParallelSerialReference PROPERTIES
  PASS_REGULAR_EXPRESSION "TestFiberFiltersParallel: ok"
  FIXTURES_SETUP FiberFiltersParallelSerial
  TIMEOUT 180
  LABELS "python;mpi")
if (FIBERSURFACES_MPIEXEC)
  add_test(NAME Python.FiberFiltersParallelTwoRanks
    COMMAND "${FIBERSURFACES_MPIEXEC}" --allow-run-as-root --oversubscribe -np 2
      $<TARGET_FILE:ParaView::pvbatch> --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberFiltersParallel.py" "${_fibersurfaces_plugin}"
      "${_fibersurfaces_filters_parallel_dir}" compare)
  set_tests_properties(Python.FiberFiltersParallelTwoRanks PROPERTIES
    PASS_REGULAR_EXPRESSION "TestFiberFiltersParallel: ok"
    FIXTURES_REQUIRED FiberFiltersParallelSerial
    TIMEOUT 180
    LABELS "python;mpi")
endif ()
foreach (_backend IN ITEMS GPU CPU)
  string(TOLOWER "${_backend}" _backend_lower)
  set(_fibersurfaces_parallel_dir "${CMAKE_CURRENT_BINARY_DIR}/FiberSurfaceParallel${_backend}")
  add_test(NAME Python.${_backend}.FiberSurfaceParallelSerialReference
    COMMAND ParaView::pvbatch --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberSurfaceParallel.py" "${_fibersurfaces_plugin}"
      "${_fibersurfaces_parallel_dir}" reference - "${PROJECT_SOURCE_DIR}/../shared/data")
  set_tests_properties(Python.${_backend}.FiberSurfaceParallelSerialReference PROPERTIES
    PASS_REGULAR_EXPRESSION "TestFiberSurfaceParallel: ok"
    FIXTURES_SETUP FiberSurfaceParallelSerial${_backend}
    ENVIRONMENT "FIBERSURFACES_TEST_BACKEND=${_backend_lower}"
    TIMEOUT 180
    LABELS "python;mpi")
  if (FIBERSURFACES_MPIEXEC)
    # --allow-run-as-root and --oversubscribe are Open MPI's: CI runs as root on 2 cores.
    # 2 and 3 ranks (issue 21: the same image however the volume is cut, FXAA off and on).
    foreach (_ranks IN ITEMS 2 3)
      if (_ranks EQUAL 2)
        set(_ranks_name TwoRanks)
      else ()
        set(_ranks_name ThreeRanks)
      endif ()
      add_test(NAME Python.${_backend}.FiberSurfaceParallel${_ranks_name}
        COMMAND "${FIBERSURFACES_MPIEXEC}" --allow-run-as-root --oversubscribe -np ${_ranks}
          -x FIBERSURFACES_TEST_BACKEND
          $<TARGET_FILE:ParaView::pvbatch> --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberSurfaceParallel.py" "${_fibersurfaces_plugin}"
          "${_fibersurfaces_parallel_dir}" compare
          "${PROJECT_SOURCE_DIR}/Testing/Baselines/FiberRepresentationRevolution.png"
          "${PROJECT_SOURCE_DIR}/../shared/data")
      set_tests_properties(Python.${_backend}.FiberSurfaceParallel${_ranks_name} PROPERTIES
        PASS_REGULAR_EXPRESSION "TestFiberSurfaceParallel: ok"
        FIXTURES_REQUIRED FiberSurfaceParallelSerial${_backend}
        ENVIRONMENT "FIBERSURFACES_TEST_BACKEND=${_backend_lower}"
        TIMEOUT 240
        RESOURCE_LOCK FiberSurfacesMPI # one MPI run at a time on 2 cores
        LABELS "python;mpi")
    endforeach ()
  endif ()
  add_test(NAME Python.${_backend}.FiberSurfaceClientServer
    COMMAND ParaView::pvpython
      "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberSurfaceClientServer.py" $<TARGET_FILE:ParaView::pvserver>
      "${_fibersurfaces_plugin}"
      "${PROJECT_SOURCE_DIR}/Testing/Baselines/FiberRepresentationRevolution.png"
      "${CMAKE_CURRENT_BINARY_DIR}/FiberSurfaceClientServer${_backend}")
  set_tests_properties(Python.${_backend}.FiberSurfaceClientServer PROPERTIES
    PASS_REGULAR_EXPRESSION "TestFiberSurfaceClientServer: ok"
    FIXTURES_SETUP FiberSurfaceClientServer${_backend}
    ENVIRONMENT "FIBERSURFACES_TEST_BACKEND=${_backend_lower}"
    TIMEOUT 240
    LABELS "python;client-server")
  if (FIBERSURFACES_MPIEXEC)
    # The same against a server on 2 MPI ranks: pieces drawn as one volume (issue 21).
    add_test(NAME Python.${_backend}.FiberSurfaceClientServerTwoRanks
      COMMAND ParaView::pvpython
        "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberSurfaceClientServer.py" $<TARGET_FILE:ParaView::pvserver>
        "${_fibersurfaces_plugin}"
        "${PROJECT_SOURCE_DIR}/Testing/Baselines/FiberRepresentationRevolution.png"
        "${CMAKE_CURRENT_BINARY_DIR}/FiberSurfaceClientServerTwoRanks${_backend}"
        "${FIBERSURFACES_MPIEXEC}" 2
        "${CMAKE_CURRENT_BINARY_DIR}/FiberSurfaceClientServer${_backend}/FiberClientServer.png")
    set_tests_properties(Python.${_backend}.FiberSurfaceClientServerTwoRanks PROPERTIES
      PASS_REGULAR_EXPRESSION "TestFiberSurfaceClientServer: ok"
      FIXTURES_REQUIRED FiberSurfaceClientServer${_backend}
      ENVIRONMENT "FIBERSURFACES_TEST_BACKEND=${_backend_lower}"
      TIMEOUT 240
      LABELS "python;client-server;mpi")
  endif ()
endforeach ()

# The FiberBackend property: its values, both backends drawing the same image in a view,
# and interactive renders on the CPU backend.
add_test(NAME Python.FiberSurfaceBackend
  COMMAND ParaView::pvpython --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberSurfaceBackend.py" "${_fibersurfaces_plugin}"
    "${CMAKE_CURRENT_BINARY_DIR}/FiberSurfaceBackend")
set_tests_properties(Python.FiberSurfaceBackend PROPERTIES
  PASS_REGULAR_EXPRESSION "TestFiberSurfaceBackend: ok"
  TIMEOUT 180
  LABELS "python")

# Python Trace of the fiber properties replays to the same image.
add_test(NAME Python.FiberSurfaceTrace
  COMMAND ParaView::pvpython --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestFiberSurfaceTrace.py" "${_fibersurfaces_plugin}"
    "${CMAKE_CURRENT_BINARY_DIR}/FiberSurfaceTrace")
set_tests_properties(Python.FiberSurfaceTrace PROPERTIES
  PASS_REGULAR_EXPRESSION "TestFiberSurfaceTrace: ok"
  TIMEOUT 180
  LABELS "python")

# Loading through PV_PLUGIN_PATH (no LoadPlugin call).
add_test(NAME Python.PluginFromPVPluginPath
  COMMAND ParaView::pvpython --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginFromPath.py")
get_filename_component(_fibersurfaces_plugin_dir "${_fibersurfaces_plugin}" DIRECTORY)
set_tests_properties(Python.PluginFromPVPluginPath PROPERTIES
  ENVIRONMENT "PV_PLUGIN_PATH=${_fibersurfaces_plugin_dir}"
  PASS_REGULAR_EXPRESSION "TestPluginFromPath: ok"
  TIMEOUT 120
  LABELS "python")
