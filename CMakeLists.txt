cmake_minimum_required(VERSION 3.13)
# C is enabled because ParaView's exported MPI/HDF5 targets probe the C compiler.
project(FiberSurfaces VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(FIBERSURFACES_BUILD_TESTING "Build the FiberSurfaces tests" ON)
option(FIBERSURFACES_BUILD_BENCHMARKS "Build the FiberSurfaces benchmark programs" ON)
option(FIBERSURFACES_BUILD_PANEL
  "Build the Qt polygon editor panel into the plugin (needs ParaView's Qt GUI)" ON)
option(FIBERSURFACES_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
set(FIBERSURFACES_SANITIZE "" CACHE STRING
  "Sanitizers for the non-GL code and tests, e.g. 'address,undefined' (empty: none)")

# ParaView's exported VTK::Python target names Python3::Module even when no Python component
# is requested, so find Python first (Debian's /usr/bin/python3, the one ParaView was built with).
if (NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python used by ParaView")
endif ()
find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter Development.Module Development.Embed)

# A bare find_package(ParaView) pulls in optional I/O dependencies (HDF5, NetCDF, GDAL)
# whose dev files are not needed here: name only the components we use.
find_package(ParaView 5.11 REQUIRED
  COMPONENTS
    RemotingViews
    VTKExtensionsMisc
    VTKExtensionsFiltersRendering
  # The polygon editor panel (Plugin/Panel) needs ParaView's Qt components.
  OPTIONAL_COMPONENTS
    pqComponents
    pqCore
    pqWidgets
)
# VTK is found once, here, with every module the modules, programs and tests below use
# (ParaView's named components bring only what they need themselves). GUISupportQt is the
# Qt panel's and exists only when ParaView has its Qt GUI.
find_package(VTK REQUIRED
  PATHS "${ParaView_DIR}/vtk"
  COMPONENTS
    ChartsCore
    cli11
    CommonCore
    CommonDataModel
    CommonExecutionModel
    FiltersSources
    IOImage
    ImagingCore
    InteractionStyle
    nlohmannjson
    RenderingContext2D
    RenderingContextOpenGL2
    RenderingCore
    RenderingFreeType
    RenderingOpenGL2
    RenderingUI
    RenderingVolumeOpenGL2
    TestingRendering
    ViewsContext2D
  OPTIONAL_COMPONENTS
    GUISupportQt)
set(FIBERSURFACES_WITH_PANEL OFF)
if (FIBERSURFACES_BUILD_PANEL AND PARAVIEW_USE_QT AND TARGET ParaView::pqComponents AND TARGET VTK::GUISupportQt)
  set(FIBERSURFACES_WITH_PANEL ON)
  # ParaView's Qt targets list the whole I/O stack as link-dependent libraries (for
  # rpath-link), down to VTK's xdmf/hdf5/netcdf wrappers, whose link interfaces name
  # hdf5::hdf5(_hl), NetCDF::NetCDF, LibXml2::LibXml2 and Boost::boost. Nothing here compiles or
  # links against those (the shared libraries that need them find them at run time), so
  # empty stand-ins satisfy CMake without requiring their development packages.
  foreach (_fibersurfaces_io_target IN ITEMS hdf5::hdf5 hdf5::hdf5_hl NetCDF::NetCDF LibXml2::LibXml2 Boost::boost)
    if (NOT TARGET ${_fibersurfaces_io_target})
      add_library(${_fibersurfaces_io_target} INTERFACE IMPORTED)
    endif ()
  endforeach ()
elseif (FIBERSURFACES_BUILD_PANEL)
  message(STATUS "FiberSurfaces: ParaView has no Qt GUI components; building without the editor panel.")
endif ()

if (FIBERSURFACES_SANITIZE)
  add_compile_options(-fsanitize=${FIBERSURFACES_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${FIBERSURFACES_SANITIZE})
endif ()

# Shared modules: the plugin, the tests and the main job load one copy of each.
set(BUILD_SHARED_LIBS ON)
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Plugins land in build/lib/paraview-5.11/plugins/FiberSurfaces/ (DESIGN.md section 3).
set(CMAKE_INSTALL_LIBDIR "lib")

# ParaView's plugin machinery adds the folder that holds paraview.plugin as a subdirectory,
# so that file lives in Plugin/ rather than next to this CMakeLists.txt.
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  fibersurfaces_plugins
  ENABLE_BY_DEFAULT ON)

paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "lib"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS             ${fibersurfaces_plugins}
  AUTOLOAD            ${fibersurfaces_plugins})

if (FIBERSURFACES_BUILD_TESTING)
  include(CTest)
  enable_testing()
  add_subdirectory(Testing)
endif ()

add_subdirectory(Programs)

if (FIBERSURFACES_BUILD_FUZZERS AND NOT FIBERSURFACES_BUILD_TESTING)
  add_subdirectory(Testing/Fuzz) # the libFuzzer targets alone (Testing adds it otherwise)
endif ()

