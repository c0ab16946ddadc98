# The control polygon editor (Editor/): synthetic mouse and key events through a
# vtkContextView, a regression image of the chart, and edits reaching the mapper. OpenGL
# (Xvfb + llvmpipe under ctest). The 2D context device and the FreeType text renderer are
# object factory overrides, hence the modules to initialise.
fibersurfaces_add_rendering_program(FiberEditorTests
  TestFiberPolygonEditor.cxx
  MODULES
    FiberSurfaces::Editor
    VTK::ChartsCore
    VTK::InteractionStyle
    VTK::RenderingContext2D
    VTK::RenderingContextOpenGL2
    VTK::RenderingFreeType
    VTK::ViewsContext2D)
target_link_libraries(FiberEditorTests PRIVATE GTest::gtest_main)
gtest_discover_tests(FiberEditorTests
  TEST_PREFIX "Editor."
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
