# The control polygon editor (its VTK part): a joint histogram chart and an item that
# draws and edits the polygons in data units. It lives on VTK's 2D context API only (no Qt, no
# ParaView): the Qt panel (Plugin/Panel) embeds the same items in a vtkContextView.
vtk_module_add_module(FiberSurfaces::Editor
  CLASSES
    vtkFiberHistogramChart
    vtkFiberHistogramChartImage
    vtkFiberPolygonEditorItem)
