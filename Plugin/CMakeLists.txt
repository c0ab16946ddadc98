paraview_add_plugin(FiberSurfaces
  VERSION "${PROJECT_VERSION}"
  MODULES
    FiberSurfaces::Filters
    FiberSurfaces::Mapper
    FiberSurfaces::Representation
  MODULE_FILES
    "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
    "${PROJECT_SOURCE_DIR}/Mapper/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  SERVER_MANAGER_XML
    FiberSurfaces.xml
    FiberSurfaceRepresentation.xml)
