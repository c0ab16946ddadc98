find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the range-space math: no OpenGL, no render window.
add_executable(FiberFiltersTests
  Cxx/TestFiberFieldPair.cxx
  Cxx/TestFiberJointHistogram.cxx
  Cxx/TestFiberMacrocellGrid.cxx
  Cxx/TestFiberPolygonSet.cxx
  Cxx/TestFiberRangeGeometry.cxx
  Cxx/TestFiberReferenceTracer.cxx
  Cxx/TestFiberSignedDistanceField.cxx
  Cxx/TestFiberTestVolume.cxx)
target_link_libraries(FiberFiltersTests PRIVATE
  FiberSurfaces::Filters
  VTK::CommonCore
  VTK::CommonDataModel
  GTest::gtest_main)
target_include_directories(FiberFiltersTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Cxx")
gtest_discover_tests(FiberFiltersTests
  TEST_PREFIX "Filters."
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 300)

add_subdirectory(Rendering)

if (FIBERSURFACES_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif ()
add_subdirectory(Python)
