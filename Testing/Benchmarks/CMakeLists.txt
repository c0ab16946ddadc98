# Benchmark programs: they print markdown tables (see BENCHMARKS.md) and assert nothing on time.

add_executable(FiberFiltersBenchmark FiberFiltersBenchmark.cxx)
target_link_libraries(FiberFiltersBenchmark PRIVATE
  FiberSurfaces::Filters
  VTK::CommonCore
  VTK::CommonDataModel)

# Smoke test only: small sizes, checks that the program runs to the end and prints its tables.
# PASS_REGULAR_EXPRESSION makes ctest ignore the exit code, so the regex also requires the
# final line, which the program prints only on the path that returns 0.
add_test(NAME Benchmarks.FiltersQuick COMMAND FiberFiltersBenchmark --quick)
set_tests_properties(Benchmarks.FiltersQuick PROPERTIES
  PASS_REGULAR_EXPRESSION "\\| polygons \\| vertices \\| resolution \\|.*\\| volume \\| n \\| macrocells \\|.*FiberFiltersBenchmark: done"
  TIMEOUT 120
  LABELS "benchmark")

# Renderer benchmark: frame time against error (DESIGN.md section 5), macrocell size,
# volume size and polygon-edit latency. Needs a display, like the rendering tests.
fibersurfaces_add_rendering_program(FiberRenderBenchmark FiberRenderBenchmark.cxx)
add_test(NAME Benchmarks.RenderQuick COMMAND FiberRenderBenchmark --quick)
set_tests_properties(Benchmarks.RenderQuick PROPERTIES
  PASS_REGULAR_EXPRESSION "\\| mode \\| segment.*\\| data \\| mode \\| macrocell \\(voxels\\).*\\| volume \\| voxels.*\\| filter \\| distances.*FiberRenderBenchmark: done"
  TIMEOUT 300
  RUN_SERIAL TRUE
  LABELS "benchmark;rendering")
