# FiberPolygonEditorDemo: the polygon editor beside the fiber surfaces of a Fiber Test
# Volume, to try by hand (build/bin/FiberPolygonEditorDemo). CI builds it and runs its
# offscreen --smoke mode once (Editor.DemoSmoke).
set(_fibersurfaces_editor_demo_modules
  VTK::ChartsCore
  VTK::CommonCore
  VTK::IOImage
  VTK::InteractionStyle
  VTK::RenderingContext2D
  VTK::RenderingContextOpenGL2
  VTK::RenderingCore
  VTK::RenderingFreeType
  VTK::RenderingOpenGL2
  VTK::RenderingUI
  VTK::RenderingVolumeOpenGL2
  VTK::ViewsContext2D)
add_executable(FiberPolygonEditorDemo FiberPolygonEditorDemo.cxx)
target_link_libraries(FiberPolygonEditorDemo PRIVATE
  FiberSurfaces::Editor
  FiberSurfaces::Filters
  FiberSurfaces::Mapper
  ${_fibersurfaces_editor_demo_modules})
vtk_module_autoinit(TARGETS FiberPolygonEditorDemo
  MODULES ${_fibersurfaces_editor_demo_modules})

if (FIBERSURFACES_BUILD_TESTING)
  add_test(NAME Editor.DemoSmoke
    COMMAND FiberPolygonEditorDemo --preset Revolution --dims 24 --bins 64
      --smoke "${CMAKE_CURRENT_BINARY_DIR}/EditorDemo")
  set_tests_properties(Editor.DemoSmoke PROPERTIES
    TIMEOUT 120
    RUN_SERIAL TRUE
    LABELS "editor;rendering")
endif ()
