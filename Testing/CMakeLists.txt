find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the range-space math: no OpenGL, no render window.
add_executable(FiberFiltersTests
  Cxx/TestFiberBlockTiling.cxx
  Cxx/TestFiberCLI.cxx
  Cxx/TestFiberFieldArrays.cxx
  Cxx/TestFiberCompositeFilters.cxx
  Cxx/TestFiberDefaultPolygon.cxx
  Cxx/TestFiberFieldPair.cxx
  Cxx/TestFiberJointHistogram.cxx
  Cxx/TestFiberMacrocellGrid.cxx
  Cxx/TestFiberPolygonSet.cxx
  Cxx/TestFiberRangeDistance.cxx
  Cxx/TestFiberRangeGeometry.cxx
  Cxx/TestFiberRayCaster.cxx
  Cxx/TestFiberReferenceTracer.cxx
  Cxx/TestFiberRenderSettings.cxx
  Cxx/TestFiberSignedDistanceField.cxx
  Cxx/TestFiberSurfaceExtract.cxx
  Cxx/TestFiberTestVolume.cxx
  Cxx/TestFiberThreads.cxx)
target_link_libraries(FiberFiltersTests PRIVATE
  FiberSurfaces::Filters
  FiberSurfaces::Caster
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::FiltersGeneral
  VTK::ImagingCore
  GTest::gtest_main)
target_include_directories(FiberFiltersTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Cxx")
target_compile_definitions(FiberFiltersTests PRIVATE
  "FIBERSURFACES_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
gtest_discover_tests(FiberFiltersTests
  TEST_PREFIX "Filters."
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 300)

# A program that renders through Rendering/FiberRenderHelpers.h: the rendering tests, the
# editor tests and the renderer benchmark share this set-up (include paths, baseline/temporary
# folders, the OpenGL object factories). MODULES names further VTK modules to link and to
# initialise (one vtk_module_autoinit for all: a second call redefines its macros).
function (fibersurfaces_add_rendering_program name)
  cmake_parse_arguments(PARSE_ARGV 1 _fibersurfaces_program "" "" "MODULES")
  add_executable(${name} ${_fibersurfaces_program_UNPARSED_ARGUMENTS})
  target_include_directories(${name} PRIVATE
    "${PROJECT_SOURCE_DIR}/Testing/Rendering"
    "${PROJECT_SOURCE_DIR}/Testing/Cxx")
  target_compile_definitions(${name} PRIVATE
    "FIBERSURFACES_BASELINE_DIR=\"${PROJECT_SOURCE_DIR}/Testing/Baselines\""
    "FIBERSURFACES_TEMPORARY_DIR=\"${CMAKE_BINARY_DIR}/Testing/Temporary\"")
  target_link_libraries(${name} PRIVATE
    FiberSurfaces::Filters
    FiberSurfaces::Caster
    FiberSurfaces::Mapper
    VTK::FiltersSources
    VTK::IOImage
    VTK::RenderingOpenGL2
    VTK::RenderingVolumeOpenGL2
    VTK::TestingRendering
    ${_fibersurfaces_program_MODULES})
  vtk_module_autoinit(TARGETS ${name}
    MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 ${_fibersurfaces_program_MODULES})
endfunction ()

add_subdirectory(Fuzz)
add_subdirectory(Rendering)
add_subdirectory(Editor)

if (FIBERSURFACES_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif ()
add_subdirectory(Python)
if (FIBERSURFACES_WITH_PANEL)
  add_subdirectory(GUI)
endif ()
