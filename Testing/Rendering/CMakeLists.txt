# Rendering tests: real OpenGL (Xvfb + llvmpipe under ctest), regression images with
# baselines in Testing/Baselines, and depth-accuracy tests against closed forms and the
# CPU reference tracer.
add_executable(FiberRenderingTests
  TestFiberSurfaceAccuracy.cxx
  TestFiberSurfaceRendering.cxx)
target_link_libraries(FiberRenderingTests PRIVATE
  FiberSurfaces::Filters
  FiberSurfaces::Mapper
  VTK::FiltersSources
  VTK::IOImage
  VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2
  VTK::TestingRendering
  GTest::gtest_main)
target_include_directories(FiberRenderingTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
target_compile_definitions(FiberRenderingTests PRIVATE
  "FIBERSURFACES_BASELINE_DIR=\"${PROJECT_SOURCE_DIR}/Testing/Baselines\""
  "FIBERSURFACES_TEMPORARY_DIR=\"${CMAKE_BINARY_DIR}/Testing/Temporary\"")
vtk_module_autoinit(TARGETS FiberRenderingTests
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
gtest_discover_tests(FiberRenderingTests
  TEST_PREFIX "Rendering."
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
