# libFuzzer targets (clang only): configure a separate build with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DFIBERSURFACES_BUILD_FUZZERS=ON
foreach (target IN ITEMS FuzzPolygonDistanceField FuzzFieldPair)
  add_executable(${target} ${target}.cxx)
  target_link_libraries(${target} PRIVATE FiberSurfaces::Filters VTK::CommonCore VTK::CommonDataModel)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach ()
