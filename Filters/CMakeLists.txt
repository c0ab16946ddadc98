set(classes
  vtkFiberFieldPair
  vtkFiberJointHistogram
  vtkFiberMacrocellGrid
  vtkFiberPolygonSet
  vtkFiberRangeDistance
  vtkFiberSignedDistanceField
  vtkFiberSurfaceExtract
  vtkFiberTestVolume)

# Plain C++ cores (no VTK object model) that the VTK classes wrap and the tests drive directly.
set(sources
  FiberBlockTiling.cxx
  FiberDefaultPolygon.cxx
  FiberFieldArrays.cxx
  FiberMacrocellGrid.cxx
  FiberMacrocellSpeed.cxx
  FiberTestFunctions.cxx)
set(headers
  FiberBlockTiling.h
  FiberCLI.h
  FiberDefaultPolygon.h
  FiberFieldArrays.h
  FiberMacrocellGrid.h
  FiberRangeGeometry.h
  FiberRenderSettings.h
  FiberThreads.h
  FiberTestFunctions.h)

# Each preset's default polygons live in Data/<Preset>.fsp and are compiled in, so the
# source and the main job work without the Data folder at run time.
set(private_headers)
foreach (preset IN ITEMS Prism Revolution SpherePlane MolecularOrbital MarschnerLobb Turbulence)
  vtk_encode_string(
    INPUT         "${PROJECT_SOURCE_DIR}/Data/${preset}.fsp"
    NAME          "FiberPolygons${preset}"
    HEADER_OUTPUT encoded_header
    SOURCE_OUTPUT encoded_source)
  list(APPEND sources "${encoded_source}")
  list(APPEND private_headers "${encoded_header}")
endforeach ()

vtk_module_add_module(FiberSurfaces::Filters
  CLASSES ${classes}
  SOURCES ${sources}
  HEADERS ${headers}
  PRIVATE_HEADERS ${private_headers})
