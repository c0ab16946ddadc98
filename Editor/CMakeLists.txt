# The control polygon editor (issue #5, VTK part): a joint histogram chart and an item that
# draws and edits the polygons in data units. It lives on VTK's 2D context API only, so a
# Qt property widget can embed the same vtkContextView later.
vtk_module_add_module(FiberSurfaces::Editor
  CLASSES
    vtkFiberHistogramChart
    vtkFiberPolygonEditorItem)
