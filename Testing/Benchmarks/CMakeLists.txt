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
