paraview_add_plugin(FiberSurfaces
  VERSION "${PROJECT_VERSION}"
  MODULES
    FiberSurfaces::Filters
    FiberSurfaces::Mapper
  MODULE_FILES
    "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
    "${PROJECT_SOURCE_DIR}/Mapper/vtk.module"
  SERVER_MANAGER_XML
    FiberSurfaces.xml)
