# The Qt polygon editor panel: a property-group widget for the Fiber Surface
# representation's polygon properties. Only when ParaView has its Qt GUI; without it the
# plugin is the same minus the panel (the properties get ParaView's default widgets).
set(_fibersurfaces_panel_sources)
set(_fibersurfaces_panel_interfaces)
if (FIBERSURFACES_WITH_PANEL)
  paraview_plugin_add_property_widget(
    KIND        GROUP_WIDGET
    TYPE        "fiber_polygon_editor"
    CLASS_NAME  pqFiberPolygonEditorWidget
    INTERFACES  _fibersurfaces_panel_interfaces
    SOURCES     _fibersurfaces_panel_sources)
  # The Fiber Histogram View: the same chart in a view of the layout.
  paraview_plugin_add_proxy(
    NAME        FiberHistogramViews
    INTERFACES  _fibersurfaces_view_interfaces
    SOURCES     _fibersurfaces_view_sources
    PROXY_TYPE  pqFiberHistogramView
      XML_GROUP views
      XML_NAME  FiberHistogramView)
  list(APPEND _fibersurfaces_panel_interfaces ${_fibersurfaces_view_interfaces})
  list(APPEND _fibersurfaces_panel_sources
    ${_fibersurfaces_view_sources}
    Panel/pqFiberHistogramView.cxx
    Panel/pqFiberHistogramView.h
    Panel/pqFiberJointHistogramFetcher.cxx
    Panel/pqFiberJointHistogramFetcher.h
    Panel/pqFiberPolygonChart.cxx
    Panel/pqFiberPolygonChart.h
    Panel/pqFiberPolygonEditorWidget.cxx
    Panel/pqFiberPolygonEditorWidget.h
    Panel/pqFiberSurfaceColorRange.cxx
    Panel/pqFiberSurfaceColorRange.h)
endif ()

paraview_add_plugin(FiberSurfaces
  VERSION "${PROJECT_VERSION}"
  MODULES
    FiberSurfaces::Filters
    FiberSurfaces::Caster
    FiberSurfaces::Mapper
    FiberSurfaces::Representation
    FiberSurfaces::Editor
  MODULE_FILES
    "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
    "${PROJECT_SOURCE_DIR}/Caster/vtk.module"
    "${PROJECT_SOURCE_DIR}/Mapper/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
    "${PROJECT_SOURCE_DIR}/Editor/vtk.module"
  # The pvpython helper: importable as `fibersurfaces` once the plugin is loaded (the module
  # name follows the path, hence its place beside this file).
  PYTHON_MODULES
    fibersurfaces.py
  SERVER_MANAGER_XML
    FiberSurfaces.xml
    FiberSurfaceRepresentation.xml
  UI_INTERFACES
    ${_fibersurfaces_panel_interfaces}
  SOURCES
    ${_fibersurfaces_panel_sources})

if (FIBERSURFACES_WITH_PANEL)
  target_include_directories(FiberSurfaces PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Panel")
  target_link_libraries(FiberSurfaces
    PRIVATE
      FiberSurfaces::Editor
      FiberSurfaces::Filters
      FiberSurfaces::Mapper
      FiberSurfaces::Representation
      ParaView::pqComponents
      ParaView::pqCore
      ParaView::RemotingServerManager
      VTK::GUISupportQt
      VTK::RenderingContextOpenGL2
      VTK::RenderingOpenGL2
      VTK::ViewsContext2D)
endif ()
