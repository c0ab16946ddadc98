# The differential fuzzer of the CPU caster (plain C++, any compiler): its quick seed range is
# a GoogleTest in CI; FiberCasterFuzz runs long ranges, a child process per seed.
if (FIBERSURFACES_BUILD_TESTING)
  add_executable(FiberFuzzTests TestFiberCasterFuzz.cxx)
  add_executable(FiberCasterFuzz FiberCasterFuzz.cxx)
  foreach (target IN ITEMS FiberFuzzTests FiberCasterFuzz)
    target_include_directories(${target} PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
    target_link_libraries(${target} PRIVATE
      FiberSurfaces::Filters FiberSurfaces::Caster VTK::CommonCore VTK::CommonDataModel)
  endforeach ()
  target_link_libraries(FiberFuzzTests PRIVATE GTest::gtest_main)
  gtest_discover_tests(FiberFuzzTests
    TEST_PREFIX "Fuzz."
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 300)
endif ()

# libFuzzer targets (clang only): configure a separate build with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DFIBERSURFACES_BUILD_FUZZERS=ON
if (FIBERSURFACES_BUILD_FUZZERS)
  foreach (target IN ITEMS FuzzPolygonDistanceField FuzzFieldPair)
    add_executable(${target} ${target}.cxx)
    target_link_libraries(${target} PRIVATE FiberSurfaces::Filters VTK::CommonCore VTK::CommonDataModel)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach ()
endif ()
