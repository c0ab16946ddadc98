paraview_add_plugin(FiberSurfaces
  VERSION "${PROJECT_VERSION}"
  MODULES
    FiberSurfaces::Filters
    FiberSurfaces::Mapper
    FiberSurfaces::Representation
    FiberSurfaces::Editor
  MODULE_FILES
    "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
    "${PROJECT_SOURCE_DIR}/Mapper/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Editor/vtk.module"
  # The pvpython helper: importable as `fibersurfaces` once the plugin is loaded (the module
  # name follows the path, hence its place beside this file).
  PYTHON_MODULES
    fibersurfaces.py
  SERVER_MANAGER_XML
    FiberSurfaces.xml
    FiberSurfaceRepresentation.xml)
