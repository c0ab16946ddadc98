# Rendering tests: real OpenGL (Xvfb + llvmpipe under ctest), regression images with
# baselines in Testing/Baselines, and depth-accuracy tests against closed forms and the
# CPU reference tracer.
fibersurfaces_add_rendering_program(FiberRenderingTests
  TestFiberSurfaceAccuracy.cxx
  TestFiberSurfaceDepthCoverage.cxx
  TestFiberSurfaceHardCases.cxx
  TestFiberSurfaceInteractive.cxx
  TestFiberSurfaceRendering.cxx)
target_link_libraries(FiberRenderingTests PRIVATE GTest::gtest_main)
gtest_discover_tests(FiberRenderingTests
  TEST_PREFIX "Rendering."
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
