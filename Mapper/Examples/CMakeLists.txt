# The main job program: FiberSurfacesRender (build/bin). For now it renders the joint
# histogram of a test volume with its default control polygons into a PNG; the GPU surface
# mode (FiberSurfaces::Mapper) will be added beside it.

set(_fibersurfaces_render_vtk_modules
  CommonCore
  CommonDataModel
  CommonExecutionModel
  ChartsCore
  # vtkFiberJointHistogram wraps vtkExtractHistogram2D (VTK::FiltersImaging), which
  # Filters/vtk.module does not list, so libFiberSurfacesFilters has an unresolved
  # vtkExtractHistogram2D::New. Linking it here keeps this program loadable; drop it once
  # the Filters module names VTK::FiltersImaging itself.
  FiltersImaging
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
  ViewsContext2D)

# The top-level find_package(ParaView) finds VTK with only what ParaView's named components
# need; ask ParaView's VTK for the rendering/chart modules (and their external dependencies).
find_package(VTK REQUIRED
  PATHS "${ParaView_DIR}/vtk"
  COMPONENTS ${_fibersurfaces_render_vtk_modules})

set(_fibersurfaces_render_vtk_targets)
foreach (_module IN LISTS _fibersurfaces_render_vtk_modules)
  list(APPEND _fibersurfaces_render_vtk_targets "VTK::${_module}")
endforeach ()

add_executable(FiberSurfacesRender FiberSurfacesRender.cxx)
target_link_libraries(FiberSurfacesRender PRIVATE
  FiberSurfaces::Filters
  ${_fibersurfaces_render_vtk_targets})
# Registers the object factory overrides (OpenGL render window, context device, FreeType
# text renderer, interactor style) that a plain executable would otherwise lack.
vtk_module_autoinit(
  TARGETS FiberSurfacesRender
  MODULES ${_fibersurfaces_render_vtk_targets})

if (FIBERSURFACES_BUILD_TESTING)
  # Regression image of the histogram mode: Prism, f = (x, y), 32^3 samples in 32 bins (one
  # sample column per bin: a uniform square) with its arrow head polygon. The program itself
  # compares the PNG with the baseline (vtkTesting) and fails above the threshold. Run under
  # a display (xvfb-run -a ctest ...).
  add_test(NAME Main.HistogramImage
    COMMAND FiberSurfacesRender
      --histogram
      --preset Prism
      --dims 32
      --bins 32
      --size 400x400
      --output "${CMAKE_CURRENT_BINARY_DIR}/MainHistogramPrism.png"
      --compare "${PROJECT_SOURCE_DIR}/Testing/Baselines/MainHistogramPrism.png"
      --threshold 0.05)
  set_tests_properties(Main.HistogramImage PROPERTIES
    TIMEOUT 120
    LABELS "main;rendering")
endif ()
