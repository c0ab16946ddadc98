# Benchmark programs: they print markdown tables (see BENCHMARKS.md) and assert nothing on time.
# FiberBenchmarkHarness.h (timing, statistics, memory) needs vtkTimerLog and vtksys.
set(_fibersurfaces_benchmark_harness VTK::CommonSystem VTK::vtksys)

add_executable(FiberFiltersBenchmark FiberFiltersBenchmark.cxx)
target_link_libraries(FiberFiltersBenchmark PRIVATE
  FiberSurfaces::Filters
  VTK::CommonCore
  VTK::CommonDataModel
  ${_fibersurfaces_benchmark_harness})

# Smoke test only: small sizes, checks that the program runs to the end and prints its tables.
# PASS_REGULAR_EXPRESSION makes ctest ignore the exit code, so the regex also requires the
# final line, which the program prints only on the path that returns 0.
add_test(NAME Benchmarks.FiltersQuick COMMAND FiberFiltersBenchmark --quick)
set_tests_properties(Benchmarks.FiltersQuick PROPERTIES
  PASS_REGULAR_EXPRESSION "\\| polygons \\| vertices \\| resolution \\|.*\\| volume \\| n \\| macrocells \\|.*FiberFiltersBenchmark: done"
  TIMEOUT 120
  LABELS "benchmark")

# Renderer benchmark: this mapper against VTK's stock ray caster with a 2D transfer function,
# frame time against error (DESIGN.md section 5), edit latency and volume scaling; markdown
# tables on stdout, JSON lines with --json. Needs a display, like the rendering tests. The
# real data sets are read from ../shared/data next to the project (never committed); their
# rows are skipped with a message when the files are absent.
fibersurfaces_add_rendering_program(FiberRenderBenchmark FiberRenderBenchmark.cxx)
target_link_libraries(FiberRenderBenchmark PRIVATE
  VTK::IOXML
  VTK::nlohmannjson
  ${_fibersurfaces_benchmark_harness})
target_compile_definitions(FiberRenderBenchmark PRIVATE
  "FIBERSURFACES_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\""
  "FIBERSURFACES_SHARED_DATA_DIR=\"${PROJECT_SOURCE_DIR}/../shared/data\"")

# Smoke test: runs the quick mode with --json and checks that the program ends normally,
# prints its tables, and writes well-formed records (required keys and types, both methods
# and the edit rows present).
add_test(NAME Benchmarks.RenderQuick
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_benchmark_json.py"
    --run "$<TARGET_FILE:FiberRenderBenchmark>"
    --json "${CMAKE_CURRENT_BINARY_DIR}/FiberRenderBenchmarkQuick.jsonl")
set_tests_properties(Benchmarks.RenderQuick PROPERTIES
  TIMEOUT 300
  RUN_SERIAL TRUE
  LABELS "benchmark;rendering")

# CPU ray caster benchmark (FiberRayCaster): frame time, ns per sample and thread scaling,
# interleaved with the GLSL mapper on the same scenes, and the agreement of the two frames.
# Needs a display for its GLSL part (--no-gpu: CPU only).
fibersurfaces_add_rendering_program(FiberCasterBenchmark FiberCasterBenchmark.cxx)
target_link_libraries(FiberCasterBenchmark PRIVATE ${_fibersurfaces_benchmark_harness})
add_test(NAME Benchmarks.CasterQuick COMMAND FiberCasterBenchmark --quick)
set_tests_properties(Benchmarks.CasterQuick PROPERTIES
  PASS_REGULAR_EXPRESSION "\\| scene \\| steps \\| GLSL ms \\|.*\\| scene \\| GLSL only px \\|.*FiberCasterBenchmark: done"
  TIMEOUT 300
  RUN_SERIAL TRUE
  LABELS "benchmark;rendering")

# Extraction against ray casting on one scene (Revolution, the vase): extraction, the
# enclosed volume, re-extraction after an edit, and the CPU caster's set-up, frame and edit.
add_executable(FiberExtractBenchmark FiberExtractBenchmark.cxx)
target_include_directories(FiberExtractBenchmark PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
target_link_libraries(FiberExtractBenchmark PRIVATE
  FiberSurfaces::Filters
  FiberSurfaces::Caster
  VTK::CommonCore
  VTK::CommonDataModel
  ${_fibersurfaces_benchmark_harness})
add_test(NAME Benchmarks.ExtractQuick COMMAND FiberExtractBenchmark --quick --repetitions 1)
set_tests_properties(Benchmarks.ExtractQuick PROPERTIES
  PASS_REGULAR_EXPRESSION "\\| volume \\| triangles \\| extract ms \\|.*\\| 64\\^3 \\| [1-9][0-9]* \\|.*vertex distance rms.*FiberExtractBenchmark: done"
  TIMEOUT 120
  LABELS "benchmark")

# What a polygon drag costs in a ParaView view, still against interactive frames (the panel's
# frames while the mouse moves): pvpython, the Isabel pair of ../shared/data when present.
add_test(NAME Benchmarks.DragQuick
  COMMAND ParaView::pvpython --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/fiber_drag_benchmark.py"
    "${CMAKE_BINARY_DIR}/lib/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/FiberSurfaces/FiberSurfaces.so"
    2)
set_tests_properties(Benchmarks.DragQuick PROPERTIES
  PASS_REGULAR_EXPRESSION "\\| still frame \\+ edit ms \\|.*1024x1024 \\| 2 \\|.*fiber_drag_benchmark: done"
  TIMEOUT 240
  RUN_SERIAL TRUE
  LABELS "benchmark;python")

# Issue 22's ParaView views (a surface filling the view), still and interactive frames:
# pvpython, the Isabel view when ../shared/data is present. Smoke test at 256^2, one frame.
add_test(NAME Benchmarks.ViewQuick
  COMMAND ParaView::pvpython --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/fiber_view_benchmark.py"
    "${CMAKE_BINARY_DIR}/lib/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/FiberSurfaces/FiberSurfaces.so"
    1 256)
set_tests_properties(Benchmarks.ViewQuick PROPERTIES
  PASS_REGULAR_EXPRESSION "\\| Revolution 128\\^3, its polygon \\| 256x256 \\| [1-9][0-9]* \\| [0-9]+ \\| [0-9]+ \\| [0-9]+ \\| [0-9.]+ \\| [0-9]+ \\| [0-9.]+ \\| [0-9]+ \\| [1-8].*fiber_view_benchmark: done"
  TIMEOUT 240
  RUN_SERIAL TRUE
  LABELS "benchmark;python")

# Issue 21: how far N MPI ranks' images are from one process's, for fiber surfaces beside
# ParaView's own translucent Surface and Volume of the same data (IceT blends in 8 bits).
# Smoke test: 2 ranks, the built-in volume only; the full table adds 3 ranks and the Isabel pair.
find_program(FIBERSURFACES_MPIEXEC NAMES mpiexec mpirun)
if (FIBERSURFACES_MPIEXEC)
  add_test(NAME Benchmarks.RanksAgreementQuick
    COMMAND ParaView::pvpython --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/fiber_ranks_agreement.py"
      "${CMAKE_BINARY_DIR}/lib/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/FiberSurfaces/FiberSurfaces.so"
      "${CMAKE_CURRENT_BINARY_DIR}/RanksAgreement" - "${FIBERSURFACES_MPIEXEC}" 2)
  set_tests_properties(Benchmarks.RanksAgreementQuick PROPERTIES
    PASS_REGULAR_EXPRESSION "\\| Fiber Surface: translucent vase[^|]*\\| 2 \\| on \\| [1-9][0-9]* \\|.*\\| Volume of f1[^|]*\\| 2 \\| on \\|.*fiber_ranks_agreement: done"
    TIMEOUT 240
    RUN_SERIAL TRUE
    LABELS "benchmark;python;mpi")
endif ()
