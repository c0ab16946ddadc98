# The main job program: FiberSurfacesRender (build/bin). It renders a test volume's fiber
# surfaces with the GPU mapper into a PNG (default), or with --histogram the joint
# histogram with the control polygons.

set(_fibersurfaces_render_vtk_modules
  CommonCore
  CommonDataModel
  CommonExecutionModel
  ChartsCore
  IOImage
  ImagingCore
  InteractionStyle
  RenderingContext2D
  RenderingContextOpenGL2
  RenderingCore
  RenderingFreeType
  RenderingOpenGL2
  RenderingUI
  TestingRendering
  RenderingVolumeOpenGL2
  ViewsContext2D)

# VTK (with these modules) is found once, in the top-level CMakeLists.txt.
set(_fibersurfaces_render_vtk_targets)
foreach (_module IN LISTS _fibersurfaces_render_vtk_modules)
  list(APPEND _fibersurfaces_render_vtk_targets "VTK::${_module}")
endforeach ()

add_executable(FiberSurfacesRender FiberSurfacesRender.cxx)
target_link_libraries(FiberSurfacesRender PRIVATE
  FiberSurfaces::Filters
  FiberSurfaces::Mapper
  ${_fibersurfaces_render_vtk_targets})
# With Xlib the program checks that an X display is reachable before VTK (which would
# crash) tries to open one.
find_package(X11 QUIET)
if (X11_FOUND)
  target_link_libraries(FiberSurfacesRender PRIVATE X11::X11)
  target_compile_definitions(FiberSurfacesRender PRIVATE FIBERSURFACES_RENDER_HAVE_X11)
endif ()
# Registers the object factory overrides (OpenGL render window, context device, FreeType
# text renderer, interactor style) that a plain executable would otherwise lack.
vtk_module_autoinit(
  TARGETS FiberSurfacesRender
  MODULES ${_fibersurfaces_render_vtk_targets})

if (FIBERSURFACES_BUILD_TESTING)
  # Regression image of the histogram mode: Prism, f = (x, y), 32^3 samples in 32 bins (one
  # sample column per bin: a uniform square over [-1, 1]^2) with its arrow head polygon. The
  # program itself compares the PNG with the baseline (vtkTesting / vtkImageDifference, which
  # forgives 2-pixel shifts) and exits non-zero above the threshold. Run under a display
  # (xvfb-run -a ctest ...).
  #
  # Threshold 10 (vtkTesting's "ImageError"), measured with Xvfb + llvmpipe at 400x400:
  # reruns 0; legend font size +-1 pt 1.8-3.5; line width 1..6 px 0; one polygon vertex moved
  # by 0.05 data units 1.3-10; moved by 0.1 data units (any vertex, either axis) 25-77;
  # histogram drawn half a bin off (the bin-centre/corner mix-up) 740.
  set(_fibersurfaces_histogram_image_threshold 10)
  add_test(NAME Main.HistogramImage
    COMMAND FiberSurfacesRender
      --histogram
      --preset Prism
      --dims 32
      --bins 32
      --size 400x400
      --output "${CMAKE_CURRENT_BINARY_DIR}/MainHistogramPrism.png"
      --compare "${PROJECT_SOURCE_DIR}/Testing/Baselines/MainHistogramPrism.png"
      --threshold ${_fibersurfaces_histogram_image_threshold})
  set_tests_properties(Main.HistogramImage PROPERTIES
    TIMEOUT 120
    LABELS "main;rendering")

  # The main job's default (surface) mode, small: it must run, refuse nothing, and draw
  # what the inspected baseline shows (the mapper's own regression images are in
  # Testing/Rendering; this checks the program's scene set-up and exit status).
  add_test(NAME Main.SurfaceImage
    COMMAND FiberSurfacesRender
      --preset Sphere-Plane
      --dims 32
      --size 240x240
      --output "${CMAKE_CURRENT_BINARY_DIR}/MainSurfaceSpherePlane.png"
      --compare "${PROJECT_SOURCE_DIR}/Testing/Baselines/MainSurfaceSpherePlane.png"
      --threshold 15)
  set_tests_properties(Main.SurfaceImage PROPERTIES
    TIMEOUT 120
    LABELS "main;rendering")
endif ()
