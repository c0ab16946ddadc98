# Rendering tests: real OpenGL (Xvfb + llvmpipe under ctest), regression images with
# baselines in Testing/Baselines, and depth-accuracy tests against closed forms and the
# CPU reference tracer.
fibersurfaces_add_rendering_program(FiberRenderingTests
  TestFiberSurfaceAccuracy.cxx
  TestFiberSurfaceBackends.cxx
  TestFiberSurfaceBlockMapper.cxx
  TestFiberSurfaceDepthCoverage.cxx
  TestFiberSurfaceHardCases.cxx
  TestFiberSurfaceInteractive.cxx
  TestFiberSurfaceRendering.cxx)
target_link_libraries(FiberRenderingTests PRIVATE GTest::gtest_main)
# Every rendering test runs on both backends of the mapper (FiberRenderHelpers.h reads
# FIBERSURFACES_TEST_BACKEND): the GLSL in VTK's ray caster, and the C++ ray caster.
foreach (_backend IN ITEMS GPU CPU)
  string(TOLOWER "${_backend}" _backend_lower)
  gtest_discover_tests(FiberRenderingTests
    TEST_PREFIX "Rendering.${_backend}."
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE ENVIRONMENT "FIBERSURFACES_TEST_BACKEND=${_backend_lower}")
endforeach ()
